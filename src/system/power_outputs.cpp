#include "src/system/power_outputs.hpp"

namespace floatdyn {

PlatformPower platform_power(const BuiltModel& built, const ModelDescription& damping_model, double t,
                             const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& a) {
  const Vector6 qp = v.head<6>();
  const BodyMotion<double> m = BodyMotion<double>::from_coordinates(q.head<6>(), qp, a.head<6>());
  PlatformPower p;
  p.drag = built.hydrodynamics->components(t, m).drag.dot(qp);
  p.radiation = -qp.dot(damping_model.hydro.radiation.damping.cwiseProduct(qp));
  p.radiation += built.system->radiation_force(t, v).dot(qp);  // the potential-flow radiation memory
  p.linear_damping = -qp.dot(damping_model.linear_damping * qp);
  return p;
}

std::vector<LinePower> dynamic_line_powers(BuiltModel& built, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                           const Eigen::VectorXd& a) {
  std::vector<LinePower> out;
  const LineAssembly& lines = built.system->lines();
  for (int k = 0; k < lines.count(); ++k)
    out.push_back(lines.line(k).power(lines.evaluation(k), lines.part(v, k), built.system->fairlead_motion(k, q, v, a)));
  return out;
}

}  // namespace floatdyn
