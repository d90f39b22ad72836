#include "src/system/structure_outputs.hpp"

namespace floatdyn {

StructureOutput structure_output(const CoupledSystem& system, double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                 const Eigen::VectorXd& a) {
  const StructureAssembly& s = system.structure();
  StructureOutput out;
  const Matrix3 R = rotation_matrix<double>(Vector3(q.segment<3>(3)));
  const Vector6 load = s.clamp_load(t, q, v, a);  // world
  out.clamp_load << R.transpose() * load.head<3>(), R.transpose() * load.tail<3>();
  for (int i = 0; i < s.structure().nodes(); ++i) {
    const int o = s.node_coordinate(i);
    const Vector3 p = s.structure().node(i).position;
    const Vector3 x = o < 0 ? Vector3(q.head<3>() + R * p) : Vector3(q.segment<3>(o));
    const Vector3 d = R.transpose() * (x - q.head<3>()) - p;
    out.deflection.insert(out.deflection.end(), d.data(), d.data() + 3);
  }
  Eigen::VectorXd qs, vs, as;
  s.structure_state(q, v, a, qs, vs, as);
  for (int e = 0; e < s.structure().elements(); ++e) {
    const BeamResultants r = s.structure().resultants(e, qs, vs);
    out.section_forces.insert(out.section_forces.end(), r.force.data(), r.force.data() + 3);
    out.section_forces.insert(out.section_forces.end(), r.moment.data(), r.moment.data() + 3);
  }
  return out;
}

}  // namespace floatdyn
