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
// The peaks are those on the side of the release (positive peaks of (x - x_eq) sign(x_0 - x_eq)). The release
// cycle, from the offset x_0 (an extremum when released from rest) to the first peak, is reported on its own
// (release_damping_ratio) and kept out of the averages and the fit: it starts from the static offset, where the
// lines and the flow are not yet in the state the later cycles are.
// Band-passed: the same analysis of the record filtered around the released mode's frequency (band_pass.hpp), so
// that a coupled mode of another period (roll in a sway decay, say) does not bias the peaks. The record is
// divided by the envelope of the raw fit before filtering and multiplied by it after (no kink at the release,
// a narrow line); the filtered peaks are those of the released mode's fundamental (a drag's odd harmonics are
// filtered out with the coupled modes). Peaks in the last five periods (the filter's end taper and its ringing)
// are left out, and there is no release cycle (the filtered offset is the envelope's by construction).
#pragma once

#include <vector>

namespace floatdyn {

struct DecayAnalysis {
  double period = 0.0;                 // s
  double damping_ratio = 0.0;          // -, mean log decrement over the first cycles after the release
  double linear_damping_ratio = 0.0;   // -, zeta_1 of the fit
  double quadratic_coefficient = 0.0;  // 1/(unit of x), c_2 of the fit
  double release_damping_ratio = 0.0;  // -, of the release cycle x_0 -> first peak (0 if it has none)
  std::vector<double> peak_times;      // s
  std::vector<double> peak_amplitudes; // |x_i - x_eq| on the release side
  std::vector<double> cycle_amplitudes;      // A_i = (x_i + x_{i+1}) / 2, per cycle after the release
  std::vector<double> cycle_damping_ratios;  // zeta_i of each of those cycles
  int cycles_used = 0;
};

// Throws std::invalid_argument when the record has fewer than two full cycles.
DecayAnalysis analyse_decay(const std::vector<double>& t, const std::vector<double>& x, double equilibrium,
                            int cycles = 3);

struct BandPassedDecay {
  DecayAnalysis analysis;
  double low = 0.0, high = 0.0;  // Hz, the flat pass band
};

// analyse_decay of the record band-passed over 2^(+-half_octaves) about the frequency of its first two cycles
// after the release, where the released mode dominates, refined once by the zero crossings of the record
// filtered about it (uniform times).
// Throws std::invalid_argument as analyse_decay and band_pass_record do, and for a record that starts at the
// equilibrium (x_0 = x_eq: no release offset to scale the envelope by).
BandPassedDecay analyse_decay_band_passed(const std::vector<double>& t, const std::vector<double>& x,
                                          double equilibrium, int cycles = 3, double half_octaves = 0.35);

}  // namespace floatdyn
