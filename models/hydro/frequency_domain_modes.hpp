// Rigid-body modes of a floating body with frequency-dependent potential-flow coefficients (issue 14):
//     [K - w^2 (M + A(w))] phi = 0,
// M the rigid-body mass (kg, kg m, kg m^2) and K the total restoring stiffness (hydrostatics, gravity,
// mooring) about the BEM reference point, A(w) linear between the table's frequencies (and A(0) / the
// first row below it, A_inf / the last row above it). Each mode is found by the fixed point
//     w_{n+1}^2 = the eigenvalue of (M + A(w_n))^{-1} K whose mode is dominated by the DOF,
// started from A_inf and iterated to |w_{n+1} - w_n| <= 1e-10 w_n; dominated by DOF d: the largest share
// phi_i ((M + A) phi)_i of the kinetic energy. The linear radiation damping ratio of the mode is
//     zeta = phi^T B(w) phi / (2 w phi^T (M + A(w)) phi).
#pragma once

#include "models/common/vec.hpp"
#include "models/hydro/radiation_coefficients.hpp"

namespace floatdyn {

struct FrequencyDomainMode {
  int dof = 0;               // the dominant DOF, 0-5
  double omega = 0.0;        // rad/s (0 if the DOF has no positive stiffness in its mode)
  double period = 0.0;       // s
  double damping_ratio = 0.0;
  Vector6 shape = Vector6::Zero();  // dominant component 1
};

// A(w) or B(w) of the table at w (rad/s), linear between rows; clamped to the end rows outside, except
// that added_mass_at uses A(0) / A_inf there when the table has them.
Matrix6 added_mass_at(const RadiationCoefficients& c, double omega);
Matrix6 damping_at(const RadiationCoefficients& c, double omega);

// The mode dominated by dof; std::runtime_error if the iteration does not settle in 200 steps or no
// eigenvalue is positive for that DOF.
FrequencyDomainMode frequency_domain_mode(const Matrix6& M, const Matrix6& K, const RadiationCoefficients& c, int dof);

}  // namespace floatdyn
