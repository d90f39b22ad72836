#include "models/waves/wave_field.hpp"

#include <numbers>
#include <stdexcept>
#include <utility>

#include "models/waves/dispersion.hpp"

namespace floatdyn {
namespace {

void check(const WaveSettings& s) {
  if (!(s.depth > 0.0)) throw std::invalid_argument("WaveSettings: depth must be > 0 (infinite: deep water)");
  if (!(s.g > 0.0)) throw std::invalid_argument("WaveSettings: g must be > 0");
  if (!(s.rho > 0.0)) throw std::invalid_argument("WaveSettings: rho must be > 0");
  if (!(s.ramp_time >= 0.0)) throw std::invalid_argument("WaveSettings: ramp_time must be >= 0");
}

wave_detail::Term make_term(const WaveComponent& c, const WaveSettings& s) {
  const double cos_b = std::cos(c.heading);
  const double sin_b = std::sin(c.heading);
  const double a_omega = c.amplitude * c.omega;
  const double a_omega2 = a_omega * c.omega;
  const bool deep = std::isinf(s.depth);
  const double two_kh = 2.0 * c.wave_number * s.depth;
  const double e2kh = deep ? 0.0 : std::exp(-two_kh);
  const double one_minus_e2kh = deep ? 1.0 : -std::expm1(-two_kh);
  const double tanh_kh = one_minus_e2kh / (1.0 + e2kh);  // (1 - e^{-2kh}) / (1 + e^{-2kh})
  wave_detail::Term t{};
  t.k = c.wave_number;
  t.kx = c.wave_number * cos_b;
  t.ky = c.wave_number * sin_b;
  t.omega = c.omega;
  t.phase = c.phase;
  t.amplitude = c.amplitude;
  t.u_x = a_omega * cos_b;
  t.u_y = a_omega * sin_b;
  t.du_x = a_omega2 * cos_b;
  t.du_y = a_omega2 * sin_b;
  t.a_omega = a_omega;
  t.a_omega2 = a_omega2;
  t.rho_g_a_tanh = s.rho * s.g * c.amplitude * tanh_kh;
  t.e2kh = e2kh;
  t.inv_sinh = 1.0 / one_minus_e2kh;
  return t;
}

}  // namespace

WaveField::WaveField(WaveSettings settings, std::vector<WaveComponent> components)
    : settings_(settings), components_(std::move(components)) {
  check(settings_);
  terms_.reserve(components_.size());
  for (WaveComponent& c : components_) {
    if (!(c.wave_number > 0.0)) c.wave_number = wave_number(c.omega, settings_.depth, settings_.g);
    terms_.push_back(make_term(c, settings_));
  }
  if (settings_.series_kinematics && components_.size() >= WaveSettings::series_min_components)
    series_ = SeriesKinematics(components_, settings_.depth, settings_.rho, settings_.g);
}

WaveField WaveField::regular(const WaveSettings& s, double height, double period, double heading,
                             double phase) {
  if (!(period > 0.0)) throw std::invalid_argument("WaveField::regular: period must be > 0");
  const double omega = 2.0 * std::numbers::pi / period;
  return WaveField(s, {{0.5 * height, omega, wave_number(omega, s.depth, s.g), phase, heading}});
}

// r(t) = (1 - cos(pi t / T_r)) / 2 for 0 < t < T_r, dimensionless.
double WaveField::ramp(double t) const {
  const double tr = settings_.ramp_time;
  if (tr <= 0.0 || t >= tr) return 1.0;
  if (t <= 0.0) return 0.0;
  return 0.5 * (1.0 - std::cos(std::numbers::pi * t / tr));
}

// r'(t) = pi / (2 T_r) sin(pi t / T_r) for 0 < t < T_r, 1/s.
double WaveField::ramp_rate(double t) const {
  const double tr = settings_.ramp_time;
  if (tr <= 0.0 || t <= 0.0 || t >= tr) return 0.0;
  return 0.5 * std::numbers::pi / tr * std::sin(std::numbers::pi * t / tr);
}

}  // namespace floatdyn
