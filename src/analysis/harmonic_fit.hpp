// Least-squares harmonic fit of a steady periodic response:
//
//     x(t) ~ c_0 + sum_{n=1}^{N} A_n cos(n w t + phi_n)
//
// over the samples with t >= t_start (use a whole number of periods after the transient). Amplitudes and
// phases of the harmonics of a wave-driven response; the RAO phase of a response relative to the wave
// elevation eta = a cos(w t + phi_eta) at the origin is phi_1 - phi_eta.
#pragma once

#include <vector>

namespace floatdyn {

struct HarmonicFit {
  double mean = 0.0;                 // c_0
  std::vector<double> amplitudes;    // A_1 .. A_N (units of x)
  std::vector<double> phases;        // phi_1 .. phi_N (rad, in (-pi, pi])
  double residual_rms = 0.0;         // rms of x - fit over the window
  int samples = 0;
};

HarmonicFit fit_harmonics(const std::vector<double>& t, const std::vector<double>& x, double omega,
                          double t_start, int harmonics = 1);

}  // namespace floatdyn
