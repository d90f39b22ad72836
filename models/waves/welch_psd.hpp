// One-sided power spectral density of a uniformly sampled series by Welch's method: segments of L
// samples, 50 % overlap, Hann window w_n = sin^2(pi n / L) (periodic form), each segment's mean removed.
// For segment s with transform X_k = sum_n w_n x_n e^{-2 pi i k n / L},
//     P(f_k) = c_k |X_k|^2 / (fs sum_n w_n^2),  f_k = k fs / L,  k = 0..L/2,  fs = 1 / dt,
// c_k = 2 except 1 at k = 0 and at the Nyquist frequency (even L); averaged over the segments. Units:
// those of x squared per Hz; sum_k P_k fs / L is then the (window-weighted) variance. For a Gaussian
// series the relative standard error per bin is about sqrt((1 + 2 r^2) / K) = 1.03 / sqrt(K) with K
// segments, r = 0.167 being the Hann window's correlation at 50 % overlap (Welch 1967; Harris 1978,
// Table 1).
#pragma once

#include <cstddef>
#include <vector>

namespace floatdyn {

struct PowerSpectrum {
  std::vector<double> frequency;  // Hz
  std::vector<double> density;    // (unit of x)^2 / Hz
  std::size_t segments = 0;       // K
};

// std::invalid_argument for dt <= 0, L < 2 or a series shorter than L.
PowerSpectrum welch_psd(const std::vector<double>& x, double dt, std::size_t segment_length);

}  // namespace floatdyn
