// The power of each damping source at an output instant (W), for energy budgets of decays and sea states
// (simulation.output.power): the power of a load on the platform is Q . q', the generalised force times the
// generalised velocity (Q holds E^T times the moment, so Q . q' = F . r' + M . omega); negative when the load
// takes energy out of the platform's motion.
//   platform drag            Morison drag on the members and the heave plates' faces (relative velocity, so in
//                            waves it can also feed the motion)
//   platform radiation       -q' . B q', the linear radiation damping (hydro.radiation), plus F_r . q' of the
//                            potential-flow radiation memory (platform.potential_flow: its states or convolution;
//                            not of one sign at every instant, the memory gives back some of what it took)
//   platform linear damping  -q' . C q', the model's linear damping plus Rayleigh damping
// and per dynamic line DynamicLine::power: by the body on the line at the fairlead, Morison loads on the nodes,
// axial damping (always <= 0), and the seabed (penalty and friction).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "models/mooring/dynamic_line.hpp"
#include "models/common/vec.hpp"
#include "src/system/model_builder.hpp"

namespace floatdyn {

struct PlatformPower {
  double drag = 0.0, radiation = 0.0, linear_damping = 0.0;  // W
};

// built from the model description `damping_model` (the one with Rayleigh damping added, as the run uses it).
PlatformPower platform_power(const BuiltModel& built, const ModelDescription& damping_model, double t,
                             const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& a);

// One LinePower per dynamic line, from the lines' last evaluation (line_outputs refreshes it at t).
std::vector<LinePower> dynamic_line_powers(BuiltModel& built, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                           const Eigen::VectorXd& a);

}  // namespace floatdyn
