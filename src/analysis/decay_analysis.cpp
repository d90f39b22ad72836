#include "src/analysis/decay_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "src/analysis/band_pass.hpp"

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

namespace {

// The analysis of y = (x - x_eq) sign(y_0), with zero crossings and peaks before t_last only.
DecayAnalysis analyse_offsets(const std::vector<double>& t, const std::vector<double>& y, int cycles, double t_last) {
  DecayAnalysis out;
  std::vector<double> crossings = upward_crossings(t, y);
  while (!crossings.empty() && crossings.back() > t_last) crossings.pop_back();
  if (crossings.size() < 3) throw std::invalid_argument("decay analysis: fewer than two full cycles in the record");
  out.period = (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);

  positive_peaks(t, y, out.peak_times, out.peak_amplitudes);
  while (!out.peak_times.empty() && out.peak_times.back() > t_last) {
    out.peak_times.pop_back();
    out.peak_amplitudes.pop_back();
  }
  const size_t n = out.peak_amplitudes.size();
  if (n < 2) throw std::invalid_argument("decay analysis: fewer than two positive peaks in the record");
  if (y[0] > out.peak_amplitudes[0] && out.peak_times[0] - t[0] < 1.5 * out.period)  // the first peak after it
    out.release_damping_ratio = ratio_from_decrement(std::log(y[0] / out.peak_amplitudes[0]));
  for (size_t i = 0; i + 1 < n; ++i) {
    out.cycle_amplitudes.push_back(0.5 * (out.peak_amplitudes[i] + out.peak_amplitudes[i + 1]));
    out.cycle_damping_ratios.push_back(ratio_from_decrement(std::log(out.peak_amplitudes[i] / out.peak_amplitudes[i + 1])));
  }
  const size_t used = std::min(static_cast<size_t>(std::max(cycles, 1)), n - 1);
  double sum = 0.0;
  for (size_t i = 0; i < used; ++i) sum += out.cycle_damping_ratios[i];
  out.damping_ratio = sum / static_cast<double>(used);
  out.cycles_used = static_cast<int>(used);

  // Least squares zeta_i = zeta_1 + c_2 A_i over all consecutive peak pairs.
  double sa = 0.0, sz = 0.0, saa = 0.0, saz = 0.0;
  for (size_t i = 0; i + 1 < n; ++i) {
    const double A = out.cycle_amplitudes[i], z = out.cycle_damping_ratios[i];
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

std::vector<double> release_side_offsets(const std::vector<double>& x, double equilibrium) {
  const double side = x[0] - equilibrium < 0.0 ? -1.0 : 1.0;
  std::vector<double> y(x.size());
  for (size_t i = 0; i < x.size(); ++i) y[i] = side * (x[i] - equilibrium);
  return y;
}

}  // namespace

DecayAnalysis analyse_decay(const std::vector<double>& t, const std::vector<double>& x, double equilibrium,
                            int cycles) {
  if (t.size() != x.size() || t.size() < 8) throw std::invalid_argument("decay analysis: expected t and x of equal length");
  return analyse_offsets(t, release_side_offsets(x, equilibrium), cycles, t.back());
}

namespace {

// The envelope of the raw fit, A' = -w (zeta_1 + c_2 A) A from A(t_0) = A_0 (m or rad):
//     A(t) = zeta_1 A_0 e^{-zeta_1 w s} / (zeta_1 + c_2 A_0 (1 - e^{-zeta_1 w s})),  s = t - t_0,
// and A_0 / (1 + c_2 A_0 w s) for zeta_1 = 0. Smooth, with two parameters fitted to every cycle, so a coupled mode
// that lifts one peak and lowers the next does not put its beat into it.
double fitted_envelope(const DecayAnalysis& fit, double a0, double s) {
  const double w = 2.0 * std::numbers::pi / fit.period;
  const double z1 = fit.linear_damping_ratio, c2 = fit.quadratic_coefficient;
  if (z1 <= 0.0) return a0 / (1.0 + c2 * a0 * w * s);
  const double e = std::exp(-z1 * w * s);
  return z1 * a0 * e / (z1 + c2 * a0 * (1.0 - e));
}

// The record band-passed with its decay taken out: y / E is filtered and multiplied back by E, E the fitted
// envelope. Divided by it, the released mode has a nearly constant amplitude: no kink at the release (the even
// extension of a decay is one, and the filter would round it and ring for as long as its response lasts) and a
// narrow line that the pass band holds whole; E is smooth, so the coupled modes stay at their frequencies and are
// removed. What comes back is E times the released mode's amplitude relative to E.
FilteredRecord flattened_band_pass(const std::vector<double>& t, const std::vector<double>& y, double centre,
                                   double half_octaves, const DecayAnalysis& fit) {
  std::vector<double> envelope(y.size()), flat(y.size());
  for (size_t i = 0; i < y.size(); ++i) {
    // Floored where a long record's exponential would underflow (the record is rounding there anyway).
    envelope[i] = std::max(fitted_envelope(fit, y[0], t[i] - t[0]), 1e-12 * y[0]);
    flat[i] = y[i] / envelope[i];
  }
  FilteredRecord f = band_pass_record(t, flat, BandPass{centre, half_octaves});
  for (size_t i = 0; i < y.size(); ++i) f.y[i] *= envelope[i];
  return f;
}

}  // namespace

BandPassedDecay analyse_decay_band_passed(const std::vector<double>& t, const std::vector<double>& x,
                                          double equilibrium, int cycles, double half_octaves) {
  const DecayAnalysis raw = analyse_decay(t, x, equilibrium, cycles);
  const std::vector<double> y = release_side_offsets(x, equilibrium);
  if (!(y[0] > 0.0)) throw std::invalid_argument("decay analysis: expected a release from an offset (x_0 != x_eq)");
  const std::vector<double> crossings = upward_crossings(t, y);
  // The centre: the frequency of the first two cycles, where the released mode dominates, refined once by the
  // mean zero-crossing frequency of the record filtered about it.
  double centre = 2.0 / (crossings[2] - crossings[0]);
  FilteredRecord f = flattened_band_pass(t, y, centre, half_octaves, raw);
  std::vector<double> filtered_crossings = upward_crossings(t, f.y);
  while (!filtered_crossings.empty() && filtered_crossings.back() > f.trusted_until) filtered_crossings.pop_back();
  if (filtered_crossings.size() >= 3) {
    centre = static_cast<double>(filtered_crossings.size() - 1) / (filtered_crossings.back() - filtered_crossings.front());
    f = flattened_band_pass(t, y, centre, half_octaves, raw);
  }
  BandPassedDecay out{analyse_offsets(t, f.y, cycles, f.trusted_until), f.low, f.high};
  out.analysis.release_damping_ratio = 0.0;  // the filtered offset at t_0 is E(t_0) by construction
  return out;
}

}  // namespace floatdyn
