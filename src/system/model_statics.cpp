#include "src/system/model_statics.hpp"

#include "src/system/prescribed_motion.hpp"

namespace floatdyn {

Vector6 prescribed_start_pose(const PrescribedMotionDescription& p) {
  Vector6 pose = Vector6::Zero();
  if (p.type == "harmonic")
    pose.head<3>() = PrescribedMotion::harmonic(Vector3::Zero(), p.amplitude, p.period, p.phase, p.ramp_time).at(0.0).position;
  if (p.type == "table") pose.head<3>() = PrescribedMotion::table(p.times, p.offsets).at(0.0).position;
  return pose;
}

Eigen::VectorXd model_equilibrium(const ModelDescription& model, BuiltModel& built) {
  if (model.simulation.prescribed.type == "none") return built.system->solve_equilibrium(Vector6::Zero());
  return built.system->solve_lines_equilibrium(prescribed_start_pose(model.simulation.prescribed));
}

}  // namespace floatdyn
