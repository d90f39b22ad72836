#include "src/analysis/spectral_summary.hpp"

#include <cmath>

namespace floatdyn {
namespace {

// Over the bins first..last (first < last).
SpectralSummary summarise_bins(const PowerSpectrum& p, std::size_t first, std::size_t last) {
  SpectralSummary s;
  const std::vector<double>& f = p.frequency;
  const std::vector<double>& S = p.density;
  for (std::size_t i = first; i < last; ++i) {
    const double df = f[i + 1] - f[i];
    s.m0 += 0.5 * (S[i] + S[i + 1]) * df;
    s.m1 += 0.5 * (f[i] * S[i] + f[i + 1] * S[i + 1]) * df;
  }
  s.significant = 4.0 * std::sqrt(s.m0);
  s.mean_period = s.m1 > 0.0 ? s.m0 / s.m1 : 0.0;
  std::size_t k = first == 0 ? 1 : first;  // the zero-frequency bin is a mean, not a peak
  for (std::size_t i = k; i <= last; ++i)
    if (S[i] > S[k]) k = i;
  double fp = f[k];
  // The parabola through the bin and its neighbours, where the bin is a local maximum (at a band's edge the
  // largest bin inside the band may not be, and the parabola's vertex would lie outside).
  if (k > 0 && k + 1 < S.size() && S[k - 1] <= S[k] && S[k + 1] <= S[k]) {
    const double a = S[k - 1], b = S[k], c = S[k + 1], denominator = a - 2.0 * b + c;
    if (denominator != 0.0) fp += 0.5 * (a - c) / denominator * (f[k + 1] - f[k]);
  }
  s.peak_frequency = fp;
  s.peak_period = fp > 0.0 ? 1.0 / fp : 0.0;
  s.peak_density = S[k];
  s.peak_bin = k;
  return s;
}

}  // namespace

SpectralSummary summarise(const PowerSpectrum& p) {
  if (p.frequency.size() < 2) return {};
  return summarise_bins(p, 0, p.frequency.size() - 1);
}

SpectralSummary summarise(const PowerSpectrum& p, double f1, double f2) {
  std::size_t first = 0;
  while (first < p.frequency.size() && p.frequency[first] < f1) ++first;
  std::size_t end = first;
  while (end < p.frequency.size() && p.frequency[end] <= f2) ++end;
  if (end < first + 2) return {};
  return summarise_bins(p, first, end - 1);
}

}  // namespace floatdyn
