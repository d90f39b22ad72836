#include "src/analysis/band_pass.hpp"

#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>

#include "models/common/fft.hpp"

namespace floatdyn {

namespace {

constexpr double taper_periods = 3.0;   // the end taper, in periods of f_n
constexpr double untrusted_periods = 5.0;  // from the end: the taper and the ringing it leaves in the band

double gain(double f, const BandPass& band) {
  if (!(f > 0.0)) return 0.0;
  const double w = band.half_octaves;
  const double octaves = std::abs(std::log2(f / band.centre));
  if (octaves <= w) return 1.0;
  if (octaves >= 2.0 * w) return 0.0;
  return 0.5 * (1.0 + std::cos(std::numbers::pi * (octaves - w) / w));
}

double uniform_step(const std::vector<double>& t) {
  const double dt = (t.back() - t.front()) / static_cast<double>(t.size() - 1);
  if (!(dt > 0.0)) throw std::invalid_argument("band pass: expected increasing times");
  for (size_t i = 1; i < t.size(); ++i)
    if (std::abs(t[i] - t[i - 1] - dt) > 1e-6 * dt) throw std::invalid_argument("band pass: expected uniform times");
  return dt;
}

}  // namespace

FilteredRecord band_pass_record(const std::vector<double>& t, const std::vector<double>& y, const BandPass& band) {
  if (t.size() != y.size() || t.size() < 8) throw std::invalid_argument("band pass: expected t and y of equal length, at least 8");
  if (!(band.half_octaves > 0.0) || !(band.centre > 0.0))
    throw std::invalid_argument("band pass: expected a positive centre frequency and width");
  const double dt = uniform_step(t);
  const size_t n = t.size();
  if (!(band.centre * std::exp2(2.0 * band.half_octaves) < 0.5 / dt))
    throw std::invalid_argument("band pass: the band reaches the Nyquist frequency of the record");

  // The last taper_periods periods tapered to zero: w(t) = (1 + cos(pi (t - t_taper) / L)) / 2 over
  // [t_end - L, t_end], L = taper_periods / f_n.
  const double taper_length = taper_periods / band.centre;
  const double taper_start = t.back() - taper_length;
  std::vector<double> z(y);
  for (size_t i = 0; i < n; ++i)
    if (t[i] > taper_start) z[i] *= 0.5 * (1.0 + std::cos(std::numbers::pi * (t[i] - taper_start) / taper_length));

  size_t m = 1;
  while (m < 4 * n) m *= 2;
  std::vector<std::complex<double>> x(m, 0.0);
  for (size_t i = 0; i < n; ++i) x[i] = z[i];
  for (size_t i = 1; i < n; ++i) x[m - i] = z[i];  // even about the first sample
  fft_radix2(x);
  const double df = 1.0 / (static_cast<double>(m) * dt);
  for (size_t k = 0; k < m; ++k) {
    const size_t j = k <= m / 2 ? k : m - k;  // |frequency| index
    x[k] *= gain(static_cast<double>(j) * df, band);
  }
  fft_radix2(x, true);

  FilteredRecord out;
  out.y.resize(n);
  for (size_t i = 0; i < n; ++i) out.y[i] = x[i].real() / static_cast<double>(m);
  out.trusted_until = t.back() - untrusted_periods / band.centre;
  out.low = band.centre * std::exp2(-band.half_octaves);
  out.high = band.centre * std::exp2(band.half_octaves);
  return out;
}

}  // namespace floatdyn
