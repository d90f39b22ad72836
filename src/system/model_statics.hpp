// The still-water static state that `statics` and `check` report: the coupled equilibrium of the platform
// and its lines; for a prescribed-motion deck (simulation.prescribed_motion) the platform does not move by
// itself, so it is held at its prescribed position at t = 0 and only the lines settle.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "src/io/model_description.hpp"
#include "src/system/line_outputs.hpp"
#include "src/system/model_builder.hpp"

namespace floatdyn {

// The platform's prescribed pose at t = 0 (zero rotation), or zero without a prescribed motion.
Vector6 prescribed_start_pose(const PrescribedMotionDescription& motion);

// The static state of `built` (built from `model` in still water). Throws std::runtime_error if Newton fails.
Eigen::VectorXd model_equilibrium(const ModelDescription& model, BuiltModel& built);

// What `floatdyn statics` reports (and the Python module's statics()).
struct StaticReport {
  Vector6 offset = Vector6::Zero();  // m, rad: the platform's static pose (prescribed: its pose at t = 0)
  std::vector<LineOutput> lines;     // tensions and seabed lengths at that state
  double residual_norm = 0.0;        // max |R| over the rows in equilibrium (the lines' alone if prescribed)
  std::vector<int> unrestrained;     // platform coordinates without restoring stiffness
  bool prescribed = false;           // simulation.prescribed_motion holds the platform
};

// Builds `model` in still water and solves its static state. Throws std::runtime_error if Newton fails.
StaticReport static_report(const ModelDescription& model);

}  // namespace floatdyn
