// The retardation (memory) kernel of radiation, and the infinite-frequency added mass it implies
// (Cummins 1962, Ogilvie 1964).
//
// In the time domain the radiation load of a motion x(t) is F(t) = -A_inf x''(t) - int_0^t K(t - s) x'(s) ds,
// with, per DOF pair,
//     K(t) = (2 / pi) int_0^inf B(w) cos(w t) dw                                 kg/s^2 (N/m/s ...)
//     A(w) = A_inf - (1 / w) int_0^inf K(t) sin(w t) dt                          (Ogilvie's relation)
// B is taken linear between the table's frequencies, linear from B(0) = 0 to the first, and 0 beyond the
// last (the table's end is where the BEM run stopped: for OC4 5 rad/s, where B_ii has fallen below 2 % of
// its peak). The cosine transform of that interpolant is exact, segment by segment:
//     int_{w0}^{w1} (b0 + s (w - w0)) cos(w t) dw = [B(w) sin(w t) / t + s cos(w t) / t^2]_{w0}^{w1},
// the cosine difference written as -2 sin((w1 + w0) t / 2) sin((w1 - w0) t / 2) so that it keeps its
// digits for small t; at t = 0 the trapezoid sum.
#pragma once

#include <vector>

namespace floatdyn {

// K(t) for B(w) sampled at omega (rad/s, strictly ascending, > 0); std::invalid_argument for fewer than
// two points, sizes that differ or omega not ascending. t may be any real (K is even).
double retardation_kernel(const std::vector<double>& omega, const std::vector<double>& damping, double t);

// K(k dt) for k = 0 .. count - 1.
std::vector<double> retardation_kernel_samples(const std::vector<double>& omega, const std::vector<double>& damping,
                                               double dt, int count);

// A_inf extrapolated from A(w) and B(w) by Ogilvie's relation: at every table frequency w >= omega_min,
// A(w) + (1/w) int_0^T K(t) sin(w t) dt (trapezoid, step dt, K as above), averaged over those frequencies
// (the low frequencies are left out because the truncation at T is amplified by 1/w there).
double extrapolated_infinite_frequency_added_mass(const std::vector<double>& omega, const std::vector<double>& added_mass,
                                                  const std::vector<double>& damping, double omega_min = 0.2,
                                                  double duration = 100.0, double dt = 0.1);

}  // namespace floatdyn
