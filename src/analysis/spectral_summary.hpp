// Figures of a one-sided power spectral density S(f) (units of x squared per Hz): spectral moments
// m_n = integral f^n S df (trapezoid over the bins), significant height Hm0 = 4 sqrt(m0), mean period
// Tm01 = m0 / m1 and the peak (largest bin, refined by the parabola through it and its neighbours).
// Over a band [f1, f2] the same figures take only the bins inside it (the trapezoids between them) and the
// largest bin inside it, so that a resonance below the wave peak (the paper's pitch peak at 0.26 Hz in its
// Fig. 10) can be read off.
#pragma once

#include "models/waves/welch_psd.hpp"

namespace floatdyn {

struct SpectralSummary {
  double m0 = 0.0;              // (unit)^2, the variance
  double m1 = 0.0;              // (unit)^2 Hz
  double significant = 0.0;     // 4 sqrt(m0), unit
  double mean_period = 0.0;     // Tm01, s
  double peak_frequency = 0.0;  // Hz
  double peak_period = 0.0;     // s
  double peak_density = 0.0;    // (unit)^2/Hz, the largest bin's S
  std::size_t peak_bin = 0;     // its index in the spectrum
};

// The whole spectrum, but for the zero-frequency bin in the peak search.
SpectralSummary summarise(const PowerSpectrum& spectrum);
// The bins with f1 <= f <= f2 (0 <= f1 < f2); a band with fewer than two bins gives zeros.
SpectralSummary summarise(const PowerSpectrum& spectrum, double f1, double f2);

}  // namespace floatdyn
