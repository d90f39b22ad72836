#include "models/hydro/retardation_kernel.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace floatdyn {

namespace {

void check_table(const std::vector<double>& omega, const std::vector<double>& values) {
  if (omega.size() < 2 || values.size() != omega.size())
    throw std::invalid_argument("retardation kernel: expected at least two frequencies and as many values");
  if (!(omega.front() > 0.0)) throw std::invalid_argument("retardation kernel: expected frequencies > 0");
  for (std::size_t k = 1; k < omega.size(); ++k)
    if (!(omega[k] > omega[k - 1])) throw std::invalid_argument("retardation kernel: expected ascending frequencies");
}

// int_{w0}^{w1} B cos(w t) dw for B linear from b0 to b1.
double segment_transform(double w0, double w1, double b0, double b1, double t) {
  if (t == 0.0) return 0.5 * (b0 + b1) * (w1 - w0);
  const double slope = (b1 - b0) / (w1 - w0);
  const double sines = (b1 * std::sin(w1 * t) - b0 * std::sin(w0 * t)) / t;
  const double cosine_difference = -2.0 * std::sin(0.5 * (w1 + w0) * t) * std::sin(0.5 * (w1 - w0) * t);
  return sines + slope * cosine_difference / (t * t);
}

}  // namespace

double retardation_kernel(const std::vector<double>& omega, const std::vector<double>& damping, double t) {
  check_table(omega, damping);
  t = std::abs(t);
  // For t (w1 - w0) not small the cosines are taken once per table point and differenced; below, where
  // that difference would lose its digits, segment by segment in the product form.
  if (t * omega.back() < 1.0) {
    double sum = segment_transform(0.0, omega.front(), 0.0, damping.front(), t);
    for (std::size_t k = 1; k < omega.size(); ++k) sum += segment_transform(omega[k - 1], omega[k], damping[k - 1], damping[k], t);
    return 2.0 / std::numbers::pi * sum;
  }
  // [B sin(w t) / t + s cos(w t) / t^2] over each segment, s its slope; the first segment runs from (0, 0).
  double sum = 0.0;
  double w0 = 0.0, b0 = 0.0, sin0 = 0.0, cos0 = 1.0;
  for (std::size_t k = 0; k < omega.size(); ++k) {
    const double w1 = omega[k], b1 = damping[k];
    const double sin1 = std::sin(w1 * t), cos1 = std::cos(w1 * t);
    const double slope = (b1 - b0) / (w1 - w0);
    sum += (b1 * sin1 - b0 * sin0) / t + slope * (cos1 - cos0) / (t * t);
    w0 = w1;
    b0 = b1;
    sin0 = sin1;
    cos0 = cos1;
  }
  return 2.0 / std::numbers::pi * sum;
}

std::vector<double> retardation_kernel_samples(const std::vector<double>& omega, const std::vector<double>& damping,
                                               double dt, int count) {
  if (!(dt > 0.0) || count < 1) throw std::invalid_argument("retardation kernel: expected dt > 0 and count >= 1");
  std::vector<double> out(static_cast<std::size_t>(count));
  for (int k = 0; k < count; ++k) out[static_cast<std::size_t>(k)] = retardation_kernel(omega, damping, k * dt);
  return out;
}

double extrapolated_infinite_frequency_added_mass(const std::vector<double>& omega, const std::vector<double>& added_mass,
                                                  const std::vector<double>& damping, double omega_min, double duration,
                                                  double dt) {
  check_table(omega, added_mass);
  check_table(omega, damping);
  if (!(duration > dt) || !(dt > 0.0)) throw std::invalid_argument("A_inf extrapolation: expected 0 < dt < duration");
  const int count = static_cast<int>(std::round(duration / dt)) + 1;
  const std::vector<double> K = retardation_kernel_samples(omega, damping, dt, count);
  double sum = 0.0;
  int used = 0;
  for (std::size_t k = 0; k < omega.size(); ++k) {
    const double w = omega[k];
    if (w < omega_min) continue;
    double integral = 0.0;  // trapezoid of K(t) sin(w t); sin(0) = 0 at the first node
    for (int n = 1; n < count; ++n) integral += (n == count - 1 ? 0.5 : 1.0) * K[static_cast<std::size_t>(n)] * std::sin(w * n * dt);
    sum += added_mass[k] + integral * dt / w;
    ++used;
  }
  if (used == 0) throw std::invalid_argument("A_inf extrapolation: no table frequency at or above omega_min");
  return sum / used;
}

}  // namespace floatdyn
