#include "src/system/prescribed_motion.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace floatdyn {

PrescribedMotion PrescribedMotion::fixed(const Vector3& position) {
  if (!position.allFinite()) throw std::invalid_argument("prescribed motion: position is not finite");
  PrescribedMotion m;
  m.mean_ = position;
  return m;
}

PrescribedMotion PrescribedMotion::harmonic(const Vector3& mean, const Vector3& amplitude, double period, double phase,
                                            double ramp_time) {
  if (!mean.allFinite() || !amplitude.allFinite() || !std::isfinite(phase))
    throw std::invalid_argument("harmonic prescribed motion: mean, amplitude and phase must be finite");
  if (!(std::isfinite(period) && period > 0.0))
    throw std::invalid_argument("harmonic prescribed motion: period must be > 0 s (got " + std::to_string(period) + ")");
  if (!(std::isfinite(ramp_time) && ramp_time >= 0.0))
    throw std::invalid_argument("harmonic prescribed motion: ramp time must be >= 0 s");
  PrescribedMotion m;
  m.kind_ = Kind::harmonic;
  m.mean_ = mean;
  m.amplitude_ = amplitude;
  m.omega_ = 2.0 * std::numbers::pi / period;
  m.phase_ = phase;
  m.ramp_time_ = ramp_time;
  return m;
}

// Natural spline moments M_k = r''(t_k): M_0 = M_{n-1} = 0 and, for 0 < k < n-1,
//   h_{k-1} M_{k-1} + 2 (h_{k-1} + h_k) M_k + h_k M_{k+1} = 6 [(r_{k+1} - r_k)/h_k - (r_k - r_{k-1})/h_{k-1}],
// a tridiagonal system solved by the Thomas algorithm (diagonally dominant: no pivoting needed).
PrescribedMotion PrescribedMotion::table(std::vector<double> times, std::vector<Vector3> positions) {
  const size_t n = times.size();
  if (n < 2 || positions.size() != n)
    throw std::invalid_argument("prescribed motion table: needs at least two rows and one position per time");
  for (size_t k = 0; k < n; ++k) {
    if (!std::isfinite(times[k]) || !positions[k].allFinite())
      throw std::invalid_argument("prescribed motion table: row " + std::to_string(k) + " is not finite");
    if (k > 0 && !(times[k] > times[k - 1]))
      throw std::invalid_argument("prescribed motion table: times must increase strictly (row " + std::to_string(k) +
                                  ")");
  }
  PrescribedMotion m;
  m.kind_ = Kind::table;
  m.second_derivatives_.assign(n, Vector3::Zero());
  if (n > 2) {
    std::vector<double> diagonal(n), upper(n);
    std::vector<Vector3> rhs(n);
    for (size_t k = 1; k + 1 < n; ++k) {
      const double h0 = times[k] - times[k - 1], h1 = times[k + 1] - times[k];
      diagonal[k] = 2.0 * (h0 + h1);
      upper[k] = h1;
      rhs[k] = 6.0 * ((positions[k + 1] - positions[k]) / h1 - (positions[k] - positions[k - 1]) / h0);
      if (k > 1) {  // eliminate the sub-diagonal entry h0 with the previous row
        const double f = h0 / diagonal[k - 1];
        diagonal[k] -= f * upper[k - 1];
        rhs[k] -= f * rhs[k - 1];
      }
    }
    for (size_t k = n - 2; k >= 1; --k) {
      const Vector3 next = k + 2 < n ? Vector3(upper[k] * m.second_derivatives_[k + 1]) : Vector3::Zero();
      m.second_derivatives_[k] = (rhs[k] - next) / diagonal[k];
    }
  }
  m.times_ = std::move(times);
  m.positions_ = std::move(positions);
  return m;
}

PointMotion<double> PrescribedMotion::at(double t) const {
  PointMotion<double> p{mean_, Vector3::Zero(), Vector3::Zero()};
  switch (kind_) {
    case Kind::fixed:
      return p;
    case Kind::harmonic: {
      // r = r0 + rho A s, r' = A (rho' s + rho w c), r'' = A (rho'' s + 2 rho' w c - rho w^2 s).
      double rho = t > 0.0 ? 1.0 : 0.0, drho = 0.0, ddrho = 0.0;
      if (ramp_time_ > 0.0 && t > 0.0 && t < ramp_time_) {
        const double w = std::numbers::pi / ramp_time_;
        rho = 0.5 * (1.0 - std::cos(w * t));
        drho = 0.5 * w * std::sin(w * t);
        ddrho = 0.5 * w * w * std::cos(w * t);
      } else if (ramp_time_ == 0.0) {
        rho = 1.0;
      }
      const double s = std::sin(omega_ * t + phase_), c = std::cos(omega_ * t + phase_);
      p.position += rho * s * amplitude_;
      p.velocity = (drho * s + rho * omega_ * c) * amplitude_;
      p.acceleration = (ddrho * s + 2.0 * drho * omega_ * c - rho * omega_ * omega_ * s) * amplitude_;
      return p;
    }
    case Kind::table: {
      const double t0 = times_.front(), t1 = times_.back();
      const double slack = 1e-9 * (t1 - t0);
      if (!(t >= t0 - slack && t <= t1 + slack))
        throw std::out_of_range("prescribed motion table covers t = " + std::to_string(t0) + " to " +
                                std::to_string(t1) + " s, asked for t = " + std::to_string(t) + " s");
      t = std::clamp(t, t0, t1);
      const size_t k = std::min<size_t>(
          static_cast<size_t>(std::upper_bound(times_.begin(), times_.end(), t) - times_.begin()), times_.size() - 1) -
          1;
      // On [t_k, t_k+1], a = (t_k+1 - t)/h, b = (t - t_k)/h:
      //   r = a r_k + b r_k+1 + [(a^3 - a) M_k + (b^3 - b) M_k+1] h^2 / 6,
      //   r' = (r_k+1 - r_k)/h - (3 a^2 - 1) h M_k / 6 + (3 b^2 - 1) h M_k+1 / 6,   r'' = a M_k + b M_k+1.
      const double h = times_[k + 1] - times_[k];
      const double a = (times_[k + 1] - t) / h, b = (t - times_[k]) / h;
      const Vector3& m0 = second_derivatives_[k];
      const Vector3& m1 = second_derivatives_[k + 1];
      p.position = a * positions_[k] + b * positions_[k + 1] + ((a * a * a - a) * m0 + (b * b * b - b) * m1) * (h * h / 6.0);
      p.velocity = (positions_[k + 1] - positions_[k]) / h - ((3.0 * a * a - 1.0) * h / 6.0) * m0 +
                   ((3.0 * b * b - 1.0) * h / 6.0) * m1;
      p.acceleration = a * m0 + b * m1;
      return p;
    }
  }
  return p;
}

}  // namespace floatdyn
