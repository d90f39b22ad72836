// What a run writes of a flexible structure clamped to the platform (issue 13): the loads at the clamp (the tower
// base) and each node's deflection from the structure's rigid motion with the platform.
#pragma once

#include <vector>

#include "src/system/coupled_system.hpp"

namespace floatdyn {

struct StructureOutput {
  // The force and moment by the platform on the structure at the clamp, in the platform's axes (they turn with it):
  // [Fx fore-aft shear, Fy side-side shear, Fz axial (the weight it carries > 0), Mx side-side bending, My fore-aft
  // bending, Mz torsion] (N, N m), the moment about the clamp point. The clamped node's own share of mass (half its
  // elements') is on the structure's side.
  Vector6 clamp_load = Vector6::Zero();
  // Per node, R^T (x_i - x) - p_i: its displacement from where the undeformed structure moving with the platform
  // would put it, in the platform's axes (m); 3 per node in node order.
  std::vector<double> deflection;
  // Per element, its section forces at the midpoint in the midpoint section frame (models/structure/beam_element.hpp,
  // BeamResultants; elastic plus damping): axial force (tension > 0), shear along the section's axes 2 and 3 (N),
  // torsion, bending about axes 2 and 3 (N m); 6 per element in element order. With the section frame R_m,
  // R_m [N, V2, V3] is the force and R_m [T, M2, M3] the moment that the element's second-node side exerts on its
  // first-node side across the midpoint.
  std::vector<double> section_forces;
};

StructureOutput structure_output(const CoupledSystem& system, double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                 const Eigen::VectorXd& a);

}  // namespace floatdyn
