// The still-water static state that `statics` and `check` report: the coupled equilibrium of the platform
// and its lines; for a prescribed-motion deck (simulation.prescribed_motion) the platform does not move by
// itself, so it is held at its prescribed position at t = 0 and only the lines settle.
#pragma once

#include <Eigen/Core>

#include "src/io/model_description.hpp"
#include "src/system/model_builder.hpp"

namespace floatdyn {

// The platform's prescribed pose at t = 0 (zero rotation), or zero without a prescribed motion.
Vector6 prescribed_start_pose(const PrescribedMotionDescription& motion);

// The static state of `built` (built from `model` in still water). Throws std::runtime_error if Newton fails.
Eigen::VectorXd model_equilibrium(const ModelDescription& model, BuiltModel& built);

}  // namespace floatdyn
