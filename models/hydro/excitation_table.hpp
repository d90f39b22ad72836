// First-order wave excitation of one rigid body from a potential-flow (BEM) solution, as a WAMIT .3 file
// gives it once made dimensional: for each wave heading beta (direction of travel, from +x towards +y) and
// circular frequency w the complex amplitude X(w, beta) of the six loads (N for surge, sway, heave; N m for
// roll, pitch, yaw) per metre of wave amplitude, about the BEM reference point, in WAMIT's convention:
// a wave of complex elevation Re{A e^{i w t}} at the reference point loads the body with Re{A X e^{i w t}}.
//
// excitation_at interpolates X linearly in w and in beta (real and imaginary parts apart); a frequency or
// heading outside the table is std::invalid_argument (nothing is extrapolated).
#pragma once

#include <complex>
#include <vector>

#include <Eigen/Core>

namespace floatdyn {

using ComplexVector6 = Eigen::Matrix<std::complex<double>, 6, 1>;

struct ExcitationTable {
  std::vector<double> omega;    // rad/s, strictly ascending, > 0
  std::vector<double> heading;  // rad, strictly ascending
  // loads[h][k]: X(omega[k], heading[h]), N/m and N m/m
  std::vector<std::vector<ComplexVector6>> loads;
};

// X(w, beta) by bilinear interpolation; w in [omega.front(), omega.back()], beta in [heading.front(),
// heading.back()] (a table of one heading takes only that heading), else std::invalid_argument.
ComplexVector6 excitation_at(const ExcitationTable& table, double omega, double heading);

}  // namespace floatdyn
