// Linear (Airy) wave kinematics on constant depth, a sum of regular components, with optional Wheeler
// stretching and a start-up ramp (MODEL §3).
//
// Frame: z up, origin on the still-water level (SWL), seabed at z = -h. For component j
//
//     theta_j = k_j (x cos b_j + y sin b_j) - w_j t + phase_j
//     eta     = r(t) sum_j a_j cos(theta_j)                                            m
//     u_h     = r(t) sum_j w_j a_j cosh(k_j (z + h)) / sinh(k_j h) cos(theta_j)        m/s, along b_j
//     w       = r(t) sum_j w_j a_j sinh(k_j (z + h)) / sinh(k_j h) sin(theta_j)        m/s
//     p_d     = r(t) sum_j rho g a_j cosh(k_j (z + h)) / cosh(k_j h) cos(theta_j)      Pa
//
// The hyperbolic ratios are evaluated in exponential form, with E1 = e^{k z}, E2 = e^{-k (z + 2h)}:
//     cosh(k(z+h))/sinh(kh) = (E1 + E2) / (1 - e^{-2kh}),  sinh(k(z+h))/sinh(kh) = (E1 - E2) / (1 - e^{-2kh}),
//     cosh(k(z+h))/cosh(kh) = tanh(kh) cosh(k(z+h))/sinh(kh),
// which cannot overflow for any kh and tend to e^{kz} in deep water. (Near the seabed in very shallow
// water the sinh ratio loses relative accuracy, but its absolute error stays ~ machine epsilon times
// the cosh ratio, i.e. times the horizontal velocity.)
//
// Vertical profile: points above eta are dry (zero flow). With Wheeler stretching the profile is
// evaluated at z' = (z - eta) h / (h + eta) for -h <= z <= eta (z' = z - eta in deep water); without
// it, at z for z <= 0 and at z = 0 for 0 < z <= eta (constant extrapolation above the SWL). Points
// below the seabed get the seabed values. The acceleration is the local Airy du/dt evaluated at that
// profile height times r(t), plus r'(t) times the unramped velocity; the time derivative of z' itself (second order in
// the amplitude) is not included.
//
// Templated on the scalar T (double or Dual<N>): derivatives with respect to the position come from
// the dual numbers. Time is always a double.
#pragma once

#include <array>
#include <cmath>
#include <limits>
#include <type_traits>
#include <vector>

#include "models/common/dual.hpp"
#include "models/common/vec.hpp"
#include "models/waves/series_kinematics.hpp"

namespace floatdyn {

struct WaveComponent {  // eta_j = amplitude cos(k (x cos(heading) + y sin(heading)) - omega t + phase)
  double amplitude;     // m
  double omega;         // rad/s
  double wave_number;   // 1/m (from the dispersion relation; <= 0: the constructor computes it)
  double phase;         // rad
  double heading;       // rad, direction of travel from +x towards +y
};

struct WaveSettings {
  double depth = std::numeric_limits<double>::infinity();  // m, water depth h (> 0; infinite: deep)
  double g = 9.80665;                                       // m/s^2
  double rho = 1025.0;                                      // kg/m^3
  bool wheeler_stretching = true;
  double ramp_time = 0.0;  // s; amplitudes scaled by r(t) = (1 - cos(pi t / T_r)) / 2 for t < T_r
  // Sums of many components by lattice power series (series_kinematics.hpp, exact to ~1e-13 of each sum's
  // amplitude) instead of component by component; used from series_min_components components on.
  bool series_kinematics = true;
  static constexpr std::size_t series_min_components = 8;
};

template <class T>
struct FlowAt {          // undisturbed flow at a point
  Vec3<T> velocity;      // m/s
  Vec3<T> acceleration;  // m/s^2, local du/dt (linear theory), including the ramp's time derivative
  T dynamic_pressure;    // Pa, Airy dynamic pressure p_d (total pressure = -rho g z + p_d below eta)

  static FlowAt zero() { return {Vec3<T>::Zero(), Vec3<T>::Zero(), T(0.0)}; }
};

// The flow at a point together with what it was computed from.
template <class T>
struct FlowSample {
  FlowAt<T> flow;
  T eta;        // m, surface elevation above the point
  T profile_z;  // m, height at which the vertical profile was evaluated (z' or min(z, 0)), in [-h, 0]
  bool wet;     // z <= eta
};

namespace wave_detail {

// cos and sin of a phase theta_j, values only (the derivatives are rebuilt from theta, see below).
struct PhaseValue {
  double c;
  double s;
};

inline PhaseValue phase_value(double theta) { return {std::cos(theta), std::sin(theta)}; }
template <int N>
PhaseValue phase_value(const Dual<N>& theta) {
  return phase_value(theta.v);
}

// cos(theta) and sin(theta) as scalars of theta's type from their values: d cos = -sin d theta,
// d sin = cos d theta.
inline double cos_of(double /*theta*/, const PhaseValue& p) { return p.c; }
inline double sin_of(double /*theta*/, const PhaseValue& p) { return p.s; }
template <int N>
Dual<N> cos_of(const Dual<N>& theta, const PhaseValue& p) {
  return Dual<N>(p.c, theta.d * (-p.s));
}
template <int N>
Dual<N> sin_of(const Dual<N>& theta, const PhaseValue& p) {
  return Dual<N>(p.s, theta.d * p.c);
}

// Per component, everything that depends on neither position nor time.
struct Term {
  double k;              // 1/m
  double kx, ky;         // k cos b, k sin b, 1/m
  double omega;          // rad/s
  double phase;          // rad
  double amplitude;      // m
  double u_x, u_y;       // a w cos b, a w sin b, m/s
  double du_x, du_y;     // a w^2 cos b, a w^2 sin b, m/s^2
  double a_omega;        // a w, m/s
  double a_omega2;       // a w^2, m/s^2
  double rho_g_a_tanh;   // rho g a tanh(kh), Pa: cosh(k(z+h))/cosh(kh) = tanh(kh) cosh(k(z+h))/sinh(kh)
  double e2kh;           // e^{-2kh} (0 in deep water)
  double inv_sinh;       // 1 / (1 - e^{-2kh}) = e^{-kh} / (2 sinh kh)
};

}  // namespace wave_detail

class WaveField {
 public:
  WaveField() = default;  // still, deep water with the default WaveSettings
  // Throws std::invalid_argument for depth <= 0 or NaN, g <= 0, rho <= 0 or ramp_time < 0.
  WaveField(WaveSettings settings, std::vector<WaveComponent> components);
  // One regular Airy wave of height H (m), period T (s), heading (rad), phase (rad).
  static WaveField regular(const WaveSettings& s, double height, double period, double heading = 0.0,
                           double phase = 0.0);

  const WaveSettings& settings() const { return settings_; }
  const std::vector<WaveComponent>& components() const { return components_; }
  bool still() const { return components_.empty(); }
  const SeriesKinematics& series() const { return series_; }  // empty when the sums are direct
  double ramp(double t) const;       // r(t), 0 for t <= 0, 1 for t >= T_r
  double ramp_rate(double t) const;  // dr/dt = pi / (2 T_r) sin(pi t / T_r) for 0 < t < T_r, 1/s

  // eta(x, y, t), m; for double bitwise equal to the eta that flow() compares z with.
  template <class T>
  T elevation(const T& x, const T& y, double t) const {
    using std::cos;
    if constexpr (std::is_same_v<T, double>) {
      wave_detail::SurfaceSums sums;
      if (!series_.empty() && series_.surface(x, y, t, false, sums)) return sums.eta * ramp(t);
    }
    T eta(0.0);
    for (const wave_detail::Term& term : terms_)
      eta += term.amplitude * cos(x * term.kx + y * term.ky + (term.phase - term.omega * t));
    return eta * ramp(t);
  }

  // eta for dual coordinates: the sum and its horizontal gradient in double, then the chain rule once
  // (d eta = eta_x dx + eta_y dy), instead of dual arithmetic in every component.
  template <int N>
  Dual<N> elevation(const Dual<N>& x, const Dual<N>& y, double t) const {
    const SurfaceSlope s = surface_slope(x.v, y.v, t);
    Dual<N> eta(s.eta);
    for (int k = 0; k < N; ++k) eta.d[k] = s.eta_x * x.d[k] + s.eta_y * y.d[k];
    return eta;
  }

  // Kinematics at p = (x, y, z); see the header comment for the profile above the SWL.
  template <class T>
  FlowAt<T> flow(const Vec3<T>& p, double t) const {
    return sample(p, t).flow;
  }

  // flow() with eta and the profile height (what a current profile needs).
  template <class T>
  FlowSample<T> sample(const Vec3<T>& p, double t) const {
    if constexpr (std::is_same_v<T, double>) {  // the series needs no phase buffer
      if (FlowSample<double> out; series_sample(p, t, out)) return out;
    }
    constexpr std::size_t stack_terms = 32;
    if (terms_.size() <= stack_terms) {
      std::array<wave_detail::PhaseValue, stack_terms> phases;  // written before read
      return sample_with(p, t, phases.data());
    }
    std::vector<wave_detail::PhaseValue> phases(terms_.size());
    return sample_with(p, t, phases.data());
  }

  // Height (m) at which the profile is evaluated for a point at z under a surface at eta (wet point).
  template <class T>
  T profile_z(const T& z, const T& eta) const {
    const double h = settings_.depth;
    T zp = z;
    if (settings_.wheeler_stretching) {
      zp = std::isinf(h) ? T(z - eta) : T((z - eta) * h / (eta + h));  // z' = (z - eta) h / (h + eta)
    }
    if (value_of(zp) > 0.0) zp = T(0.0);
    if (value_of(zp) < -h) zp = T(-h);
    return zp;
  }

 private:
  template <class T>
  FlowSample<T> sample_with(const Vec3<T>& p, double t, wave_detail::PhaseValue* phases) const;
  // For dual positions: the sums and their partial derivatives in double (FlowPartials), then the chain
  // rule once per output. Same values and derivatives as the generic form, ~4x cheaper for Dual<6>.
  template <int N>
  FlowSample<Dual<N>> sample_with(const Vec3<Dual<N>>& p, double t, wave_detail::PhaseValue* phases) const;
  // sample() of a double point by the series (series_kinematics.hpp); false where they do not apply.
  bool series_sample(const Vector3& p, double t, FlowSample<double>& out) const;

  // The ramped flow from the unramped sums {u, v, w, du, dv, dw, p_d}: U = r U_airy,
  // dU/dt = r dU_airy/dt + r' U_airy, p_d = r p_airy.
  template <class T>
  static FlowAt<T> ramped(const std::array<T, 7>& q, double r, double dr) {
    return {Vec3<T>(q[0] * r, q[1] * r, q[2] * r),
            Vec3<T>(q[3] * r + q[0] * dr, q[4] * r + q[1] * dr, q[5] * r + q[2] * dr), q[6] * r};
  }

  // eta = r sum_j a_j cos(theta_j) (m) and its horizontal gradient (1), in double; phases receives each
  // component's cos and sin when not null.
  struct SurfaceSlope {
    double eta, eta_x, eta_y;
  };
  SurfaceSlope surface_slope(double x, double y, double t, wave_detail::PhaseValue* phases = nullptr) const {
    if (wave_detail::SurfaceSums sums; !series_.empty() && series_.surface(x, y, t, true, sums)) {
      const double r = ramp(t);
      return {sums.eta * r, sums.eta_x * r, sums.eta_y * r};
    }
    double eta = 0.0, eta_x = 0.0, eta_y = 0.0;
    for (std::size_t j = 0; j < terms_.size(); ++j) {
      const wave_detail::Term& term = terms_[j];
      const wave_detail::PhaseValue ph =
          wave_detail::phase_value(x * term.kx + y * term.ky + (term.phase - term.omega * t));
      if (phases) phases[j] = ph;
      eta += term.amplitude * ph.c;
      eta_x -= term.amplitude * term.kx * ph.s;  // d eta / dx = -a k_x sin(theta)
      eta_y -= term.amplitude * term.ky * ph.s;
    }
    const double r = ramp(t);
    return {eta * r, eta_x * r, eta_y * r};
  }

  // The unramped Airy sums at (x, y, z') and their partial derivatives with respect to x, y and the profile
  // height z' (through theta = k_x x + k_y y - w t + phase and through the depth ratios), in the order
  // u, v, w (m/s), du/dt, dv/dt, dw/dt (m/s^2), p_d (Pa).
  using FlowPartials = wave_detail::FlowPartials;
  FlowPartials flow_partials(double zp, const wave_detail::PhaseValue* phases) const;
  // The same by series at (x, y, z') when the series are in use, else from the phases of the direct sum.
  FlowPartials flow_partials(double x, double y, double zp, double t, const wave_detail::PhaseValue* phases) const {
    if (FlowPartials f; !series_.empty() && series_.flow(x, y, zp, t, true, f)) return f;
    return flow_partials(zp, phases);
  }

  WaveSettings settings_{};
  std::vector<WaveComponent> components_;
  std::vector<wave_detail::Term> terms_;
  SeriesKinematics series_;  // empty: direct sums
};

template <class T>
FlowSample<T> WaveField::sample_with(const Vec3<T>& p, double t, wave_detail::PhaseValue* phases) const {
  using std::exp;
  const double r = ramp(t);
  if constexpr (std::is_same_v<T, double>) {
    if (FlowSample<double> out; series_sample(p, t, out)) return out;
  }
  const auto theta = [&](const wave_detail::Term& term) {
    return T(p[0] * term.kx + p[1] * term.ky + (term.phase - term.omega * t));
  };
  T eta(0.0);
  for (std::size_t j = 0; j < terms_.size(); ++j) {
    const wave_detail::Term& term = terms_[j];
    const T th = theta(term);
    phases[j] = wave_detail::phase_value(th);
    eta += wave_detail::cos_of(th, phases[j]) * term.amplitude;
  }
  eta *= r;
  if (value_of(p[2]) > value_of(eta)) return {FlowAt<T>::zero(), eta, T(0.0), false};

  const T zp = profile_z(p[2], eta);
  // Unramped sums: velocity, acceleration, pressure.
  T u(0.0), v(0.0), w(0.0), du(0.0), dv(0.0), dw(0.0), pd(0.0);
  for (std::size_t j = 0; j < terms_.size(); ++j) {
    const wave_detail::Term& term = terms_[j];
    const T th = theta(term);
    const T e1 = exp(zp * term.k);                              // e^{k z'}
    const T e2 = term.e2kh > 0.0 ? T(term.e2kh / e1) : T(0.0);  // e^{-k (z' + 2h)}
    const T cosh_ratio = (e1 + e2) * term.inv_sinh;             // cosh(k(z'+h)) / sinh(kh)
    const T sinh_ratio = (e1 - e2) * term.inv_sinh;             // sinh(k(z'+h)) / sinh(kh)
    const T c = wave_detail::cos_of(th, phases[j]);
    const T s = wave_detail::sin_of(th, phases[j]);
    const T cc = cosh_ratio * c;
    const T cs = cosh_ratio * s;
    const T sc = sinh_ratio * c;
    const T ss = sinh_ratio * s;
    u += cc * term.u_x;            // u_h = a w cosh/sinh cos(theta), m/s, along the heading
    v += cc * term.u_y;
    w += ss * term.a_omega;        // w = a w sinh/sinh sin(theta), m/s
    du += cs * term.du_x;          // d u_h / dt = a w^2 cosh/sinh sin(theta), m/s^2
    dv += cs * term.du_y;
    dw -= sc * term.a_omega2;      // dw/dt = -a w^2 sinh/sinh cos(theta), m/s^2
    pd += cc * term.rho_g_a_tanh;  // p_d = rho g a cosh/cosh cos(theta), Pa
  }
  return {ramped<T>({u, v, w, du, dv, dw, pd}, r, ramp_rate(t)), eta, zp, true};
}

inline bool WaveField::series_sample(const Vector3& p, double t, FlowSample<double>& out) const {
  wave_detail::SurfaceSums sums;
  if (series_.empty() || !series_.surface(p[0], p[1], t, false, sums)) return false;
  const double r = ramp(t);
  const double eta = sums.eta * r;
  if (p[2] > eta) {
    out = {FlowAt<double>::zero(), eta, 0.0, false};
    return true;
  }
  const double zp = profile_z(p[2], eta);
  wave_detail::FlowPartials f;
  if (!series_.flow(p[0], p[1], zp, t, false, f)) return false;
  out = {ramped(f.value, r, ramp_rate(t)), eta, zp, true};  // f.value: u, v, w, du, dv, dw, p_d
  return true;
}

inline WaveField::FlowPartials WaveField::flow_partials(double zp, const wave_detail::PhaseValue* phases) const {
  FlowPartials out;
  for (std::size_t j = 0; j < terms_.size(); ++j) {
    const wave_detail::Term& term = terms_[j];
    const double e1 = std::exp(zp * term.k);                  // e^{k z'}
    const double e2 = term.e2kh > 0.0 ? term.e2kh / e1 : 0.0;  // e^{-k (z' + 2h)}
    const double ch = (e1 + e2) * term.inv_sinh;              // cosh(k(z'+h)) / sinh(kh); d/dz' = k sh
    const double sh = (e1 - e2) * term.inv_sinh;              // sinh(k(z'+h)) / sinh(kh); d/dz' = k ch
    const double c = phases[j].c, s = phases[j].s;            // d c / d theta = -s, d s / d theta = c
    // Per output: the value, its derivative in theta, its derivative in z'.
    const std::array<double, 7> v{ch * c * term.u_x,  ch * c * term.u_y,  sh * s * term.a_omega,
                                  ch * s * term.du_x, ch * s * term.du_y, -sh * c * term.a_omega2,
                                  ch * c * term.rho_g_a_tanh};
    const std::array<double, 7> v_theta{-ch * s * term.u_x, -ch * s * term.u_y, sh * c * term.a_omega,
                                        ch * c * term.du_x, ch * c * term.du_y, sh * s * term.a_omega2,
                                        -ch * s * term.rho_g_a_tanh};
    const double k = term.k;
    const std::array<double, 7> v_z{k * sh * c * term.u_x,  k * sh * c * term.u_y,  k * ch * s * term.a_omega,
                                    k * sh * s * term.du_x, k * sh * s * term.du_y, -k * ch * c * term.a_omega2,
                                    k * sh * c * term.rho_g_a_tanh};
    for (int i = 0; i < 7; ++i) {
      out.value[i] += v[i];
      out.d_x[i] += v_theta[i] * term.kx;
      out.d_y[i] += v_theta[i] * term.ky;
      out.d_z[i] += v_z[i];
    }
  }
  return out;
}

template <int N>
FlowSample<Dual<N>> WaveField::sample_with(const Vec3<Dual<N>>& p, double t, wave_detail::PhaseValue* phases) const {
  using D = Dual<N>;
  const SurfaceSlope slope = surface_slope(p[0].v, p[1].v, t, phases);
  D eta(slope.eta);
  for (int k = 0; k < N; ++k) eta.d[k] = slope.eta_x * p[0].d[k] + slope.eta_y * p[1].d[k];
  if (p[2].v > eta.v) return {FlowAt<D>::zero(), eta, D(0.0), false};

  const D zp = profile_z(p[2], eta);
  const FlowPartials f = flow_partials(p[0].v, p[1].v, zp.v, t, phases);
  // Ramped: U = r U_airy, dU/dt = r dU_airy/dt + r' U_airy, p_d = r p_airy; then the chain rule
  // d out = out_x dx + out_y dy + out_z' dz'.
  const double r = ramp(t), dr = ramp_rate(t);
  const auto output = [&](int i, double scale, int rate_of = -1, double rate_scale = 0.0) {
    double value = f.value[i] * scale, dx = f.d_x[i] * scale, dy = f.d_y[i] * scale, dz = f.d_z[i] * scale;
    if (rate_of >= 0) {
      value += f.value[rate_of] * rate_scale;
      dx += f.d_x[rate_of] * rate_scale;
      dy += f.d_y[rate_of] * rate_scale;
      dz += f.d_z[rate_of] * rate_scale;
    }
    D out(value);
    for (int k = 0; k < N; ++k) out.d[k] = dx * p[0].d[k] + dy * p[1].d[k] + dz * zp.d[k];
    return out;
  };
  FlowAt<D> flow{Vec3<D>(output(0, r), output(1, r), output(2, r)),
                 Vec3<D>(output(3, r, 0, dr), output(4, r, 1, dr), output(5, r, 2, dr)), output(6, r)};
  return {flow, eta, zp, true};
}

}  // namespace floatdyn
