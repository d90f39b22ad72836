// Figures of a one-sided power spectral density S(f) (units of x squared per Hz): spectral moments
// m_n = integral f^n S df (trapezoid over the bins), significant height Hm0 = 4 sqrt(m0), mean period
// Tm01 = m0 / m1 and the peak (largest bin, refined by the parabola through it and its neighbours).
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
};

SpectralSummary summarise(const PowerSpectrum& spectrum);

}  // namespace floatdyn
