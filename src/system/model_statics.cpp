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

StaticReport static_report(const ModelDescription& model) {
  BuiltModel built = build_model(model, SeaCondition::still_water);
  const Eigen::VectorXd state = model_equilibrium(model, built);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(state.size());
  StaticReport report;
  report.offset = state.head<body_dofs>();
  report.lines = line_outputs(built, 0.0, state, zero, zero);
  Eigen::VectorXd residual(state.size());
  built.system->residual(0.0, state, zero, zero, residual);
  // A prescribed platform is held where the motion puts it: only the lines' rows are in equilibrium.
  report.prescribed = model.simulation.prescribed.type != "none";
  const Eigen::VectorXd balanced =
      report.prescribed ? Eigen::VectorXd(residual.tail(residual.size() - body_dofs)) : residual;
  report.residual_norm = balanced.size() > 0 ? balanced.cwiseAbs().maxCoeff() : 0.0;  // none: catenaries alone
  report.unrestrained = built.system->unrestrained();
  return report;
}

}  // namespace floatdyn
