// Natural period and damping from a free-decay record x(t) about its equilibrium x_eq.
//
// Period: the mean interval between successive upward zero crossings of x - x_eq (linear interpolation).
// Damping, two estimates:
//   - logarithmic decrement over successive positive peaks x_i (parabolic interpolation of the samples):
//       delta_i = ln(x_i / x_{i+1}),  zeta_i = delta_i / sqrt(4 pi^2 + delta_i^2),
//     averaged over the first `cycles` cycles;
//   - the linear-plus-quadratic fit: with linear damping ratio zeta_1 and quadratic drag, the equivalent
//     damping ratio of a cycle grows linearly with its amplitude, zeta_i = zeta_1 + c_2 A_i, A_i = (x_i + x_{i+1})/2
//     (for F_d = b_2 |x'| x', c_2 = 4 b_2 / (3 pi m) in units of 1/length; Faltinsen 1990 / the usual "p-q"
//     decay analysis): least squares over all peaks, with both coefficients kept non-negative.
#pragma once

#include <vector>

namespace floatdyn {

struct DecayAnalysis {
  double period = 0.0;                 // s
  double damping_ratio = 0.0;          // -, mean log decrement over the first cycles
  double linear_damping_ratio = 0.0;   // -, zeta_1 of the fit
  double quadratic_coefficient = 0.0;  // 1/(unit of x), c_2 of the fit
  std::vector<double> peak_times;      // s
  std::vector<double> peak_amplitudes; // x_i - x_eq
  int cycles_used = 0;
};

// Throws std::invalid_argument when the record has fewer than two full cycles.
DecayAnalysis analyse_decay(const std::vector<double>& t, const std::vector<double>& x, double equilibrium,
                            int cycles = 3);

}  // namespace floatdyn
