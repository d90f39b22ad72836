#include "src/analysis/spectral_summary.hpp"

#include <cmath>

namespace floatdyn {

SpectralSummary summarise(const PowerSpectrum& p) {
  SpectralSummary s;
  const std::vector<double>& f = p.frequency;
  const std::vector<double>& S = p.density;
  for (size_t i = 0; i + 1 < f.size(); ++i) {
    const double df = f[i + 1] - f[i];
    s.m0 += 0.5 * (S[i] + S[i + 1]) * df;
    s.m1 += 0.5 * (f[i] * S[i] + f[i + 1] * S[i + 1]) * df;
  }
  s.significant = 4.0 * std::sqrt(s.m0);
  s.mean_period = s.m1 > 0.0 ? s.m0 / s.m1 : 0.0;
  size_t k = 1;
  for (size_t i = 1; i < S.size(); ++i)
    if (S[i] > S[k]) k = i;
  double fp = f.size() > k ? f[k] : 0.0;
  if (k > 0 && k + 1 < S.size()) {
    const double a = S[k - 1], b = S[k], c = S[k + 1], denominator = a - 2.0 * b + c;
    if (denominator != 0.0) fp += 0.5 * (a - c) / denominator * (f[k + 1] - f[k]);
  }
  s.peak_frequency = fp;
  s.peak_period = fp > 0.0 ? 1.0 / fp : 0.0;
  return s;
}

}  // namespace floatdyn
