// Wave components from a measured or prescribed surface-elevation record at the origin.
//
// The record (t_k, eta_k), k = 0..N-1, must be uniformly sampled: t_k = t_0 + k dt with
// dt = (t_{N-1} - t_0) / (N - 1), every sample within 1e-4 dt of that grid (what a printed time column
// with a few digits keeps). Its discrete Fourier transform X_j = sum_k (eta_k - mean) e^{-2 pi i j k / N}
// gives, for 0 < j <= N/2, the components of frequency f_j = j / (N dt) (Hz, w_j = 2 pi f_j) with
//     a_j = 2 |X_j| / N   (a_{N/2} = |X_{N/2}| / N for even N, the Nyquist term),
//     phase_j = w_j t_0 - arg X_j   (mod 2 pi),
// so that sum_j a_j cos(-w_j t_k + phase_j) = eta_k - mean exactly (to rounding) at every sample, and the
// field is periodic with the record length N dt. The record's mean is a water level, not a wave, and is
// left out. Components above f_max are left out (then the field is the low-passed record); f_max <= 0
// or infinite keeps them all. Wave numbers from w^2 = g k tanh(k h), every component along `heading`.
//
// The transform is models/common/fft.hpp (radix-2 or Bluestein, any N): O(N log N), where a direct DFT
// of a 3 h record sampled at 10 Hz (N = 108000) would take ~1e10 complex multiply-adds.
#pragma once

#include <cstddef>
#include <vector>

#include "models/waves/wave_field.hpp"

namespace floatdyn {

// Index of the first sample off the uniform grid (t.size() if every sample is on it), including
// non-increasing times. Needs t.size() >= 2.
std::size_t first_nonuniform_sample(const std::vector<double>& t);

// std::invalid_argument for fewer than two samples, t and eta of different lengths, a non-uniform or
// non-increasing time column, non-finite values, or depth / g out of range.
std::vector<WaveComponent> components_from_record(const std::vector<double>& t, const std::vector<double>& eta,
                                                  double depth, double g, double heading, double f_max);

}  // namespace floatdyn
