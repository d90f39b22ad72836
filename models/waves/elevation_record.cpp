#include "models/waves/elevation_record.hpp"

#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

#include "models/common/fft.hpp"
#include "models/waves/dispersion.hpp"

namespace floatdyn {

std::size_t first_nonuniform_sample(const std::vector<double>& t) {
  const std::size_t n = t.size();
  if (n < 2) throw std::invalid_argument("first_nonuniform_sample: needs at least two samples");
  const double dt = (t[n - 1] - t[0]) / static_cast<double>(n - 1);  // s
  if (!(dt > 0.0) || !std::isfinite(dt)) return 1;
  for (std::size_t k = 1; k < n; ++k) {
    const double ideal = t[0] + static_cast<double>(k) * dt;
    if (!(std::abs(t[k] - ideal) <= 1e-4 * dt) || !(t[k] > t[k - 1])) return k;
  }
  return n;
}

std::vector<WaveComponent> components_from_record(const std::vector<double>& t, const std::vector<double>& eta,
                                                  double depth, double g, double heading, double f_max) {
  const std::size_t n = t.size();
  if (n < 2) throw std::invalid_argument("components_from_record: needs at least two samples");
  if (eta.size() != n) throw std::invalid_argument("components_from_record: t and eta differ in length");
  if (!(g > 0.0)) throw std::invalid_argument("components_from_record: g must be > 0");
  if (!(depth > 0.0)) throw std::invalid_argument("components_from_record: depth must be > 0 (infinite: deep)");
  for (std::size_t k = 0; k < n; ++k)
    if (!std::isfinite(t[k]) || !std::isfinite(eta[k]))
      throw std::invalid_argument("components_from_record: sample " + std::to_string(k) + " is not finite");
  const std::size_t bad = first_nonuniform_sample(t);
  if (bad < n)
    throw std::invalid_argument("components_from_record: sample " + std::to_string(bad) + " (t = " +
                                std::to_string(t[bad]) + " s) is off the uniform time grid");
  const double dt = (t[n - 1] - t[0]) / static_cast<double>(n - 1);  // s
  const double period = static_cast<double>(n) * dt;                 // s, record length N dt

  double mean = 0.0;
  for (double e : eta) mean += e;
  mean /= static_cast<double>(n);
  std::vector<std::complex<double>> x(n);
  for (std::size_t k = 0; k < n; ++k) x[k] = eta[k] - mean;
  const std::vector<std::complex<double>> spectrum = dft(std::move(x));

  const bool keep_all = !(f_max > 0.0) || std::isinf(f_max);
  std::vector<WaveComponent> components;
  components.reserve(n / 2);
  for (std::size_t j = 1; j <= n / 2; ++j) {
    const double f = static_cast<double>(j) / period;  // Hz
    if (!keep_all && f > f_max) break;
    const bool nyquist = 2 * j == n;
    const double amplitude = (nyquist ? 1.0 : 2.0) * std::abs(spectrum[j]) / static_cast<double>(n);  // m
    const double omega = 2.0 * std::numbers::pi * f;
    // a cos(w (t - t_0) + arg X) = a cos(-w t + phase) with phase = w t_0 - arg X.
    double phase = std::fmod(omega * t[0] - std::arg(spectrum[j]), 2.0 * std::numbers::pi);
    if (phase < 0.0) phase += 2.0 * std::numbers::pi;
    components.push_back({amplitude, omega, wave_number(omega, depth, g), phase, heading});
  }
  return components;
}

}  // namespace floatdyn
