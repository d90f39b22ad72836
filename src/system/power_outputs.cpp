#include "src/system/power_outputs.hpp"

#include <stdexcept>
#include <string>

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
  for (int k = 0; k < lines.count(); ++k) {
    if (lines.beam(k))  // its evaluation has none of the truss line's per-node states that power() reads
      throw std::runtime_error("the power budget of beam line " + lines.name(k) + " is not written yet");
    out.push_back(lines.line(k).power(lines.evaluation(k), lines.part(v, k), built.system->fairlead_motion(k, q, v, a)));
  }
  return out;
}

}  // namespace floatdyn
