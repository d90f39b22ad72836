#include "src/analysis/decay_analysis.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace floatdyn {

namespace {

constexpr double two_pi = 2.0 * std::numbers::pi;

std::vector<double> upward_crossings(const std::vector<double>& t, const std::vector<double>& y) {
  std::vector<double> out;
  for (size_t i = 0; i + 1 < y.size(); ++i)
    if (y[i] < 0.0 && y[i + 1] >= 0.0) out.push_back(t[i] - y[i] * (t[i + 1] - t[i]) / (y[i + 1] - y[i]));
  return out;
}

// Positive local maxima, refined by the parabola through the three samples around each.
void positive_peaks(const std::vector<double>& t, const std::vector<double>& y, std::vector<double>& times,
                    std::vector<double>& values) {
  for (size_t i = 1; i + 1 < y.size(); ++i) {
    if (!(y[i] > 0.0 && y[i] > y[i - 1] && y[i] >= y[i + 1])) continue;
    const double a = y[i - 1], b = y[i], c = y[i + 1];
    const double denominator = a - 2.0 * b + c;
    const double shift = denominator != 0.0 ? 0.5 * (a - c) / denominator : 0.0;  // in samples, |shift| <= 1/2
    const double dt = 0.5 * (t[i + 1] - t[i - 1]);
    times.push_back(t[i] + shift * dt);
    values.push_back(b - 0.25 * (a - c) * shift);
  }
}

double ratio_from_decrement(double delta) { return delta / std::sqrt(two_pi * two_pi + delta * delta); }

}  // namespace

DecayAnalysis analyse_decay(const std::vector<double>& t, const std::vector<double>& x, double equilibrium,
                            int cycles) {
  if (t.size() != x.size() || t.size() < 8) throw std::invalid_argument("decay analysis: expected t and x of equal length");
  std::vector<double> y(x.size());
  for (size_t i = 0; i < x.size(); ++i) y[i] = x[i] - equilibrium;

  DecayAnalysis out;
  const std::vector<double> crossings = upward_crossings(t, y);
  if (crossings.size() < 3) throw std::invalid_argument("decay analysis: fewer than two full cycles in the record");
  out.period = (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);

  positive_peaks(t, y, out.peak_times, out.peak_amplitudes);
  const size_t n = out.peak_amplitudes.size();
  if (n < 2) throw std::invalid_argument("decay analysis: fewer than two positive peaks in the record");
  const size_t used = std::min(static_cast<size_t>(std::max(cycles, 1)), n - 1);
  double sum = 0.0;
  for (size_t i = 0; i < used; ++i) sum += ratio_from_decrement(std::log(out.peak_amplitudes[i] / out.peak_amplitudes[i + 1]));
  out.damping_ratio = sum / static_cast<double>(used);
  out.cycles_used = static_cast<int>(used);

  // Least squares zeta_i = zeta_1 + c_2 A_i over all consecutive peak pairs.
  double sa = 0.0, sz = 0.0, saa = 0.0, saz = 0.0;
  for (size_t i = 0; i + 1 < n; ++i) {
    const double A = 0.5 * (out.peak_amplitudes[i] + out.peak_amplitudes[i + 1]);
    const double z = ratio_from_decrement(std::log(out.peak_amplitudes[i] / out.peak_amplitudes[i + 1]));
    sa += A;
    sz += z;
    saa += A * A;
    saz += A * z;
  }
  // Both coefficients are physical only when non-negative (a damper and a drag): when the unconstrained
  // solution has one negative, the best fit with that one held at zero is taken (the two-parameter
  // non-negative least squares). Few cycles, or damping that is neither linear nor quadratic, can do it.
  const double m = static_cast<double>(n - 1);
  const double det = m * saa - sa * sa;
  out.linear_damping_ratio = sz / m;
  out.quadratic_coefficient = 0.0;
  if (n >= 3 && std::abs(det) > 1e-300) {
    const double c2 = (m * saz - sa * sz) / det;
    const double z1 = (sz - c2 * sa) / m;
    if (c2 >= 0.0 && z1 >= 0.0) {
      out.quadratic_coefficient = c2;
      out.linear_damping_ratio = z1;
    } else if (z1 < 0.0 && saz > 0.0) {
      out.quadratic_coefficient = saz / saa;
      out.linear_damping_ratio = 0.0;
    }
  }
  return out;
}

}  // namespace floatdyn
