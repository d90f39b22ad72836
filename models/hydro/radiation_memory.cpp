#include "models/hydro/radiation_memory.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "models/hydro/retardation_kernel.hpp"

namespace floatdyn {

namespace {

std::vector<double> damping_series(const RadiationCoefficients& c, int i, int j) {
  std::vector<double> b;
  b.reserve(c.damping.size());
  for (const Matrix6& m : c.damping) b.push_back(m(i, j));
  return b;
}

}  // namespace

std::vector<std::pair<int, int>> memory_pairs(const RadiationCoefficients& c, double pair_threshold) {
  Vector6 peak = Vector6::Zero();
  Matrix6 pair_peak = Matrix6::Zero();
  for (const Matrix6& m : c.damping) pair_peak = pair_peak.cwiseMax(m.cwiseAbs());
  peak = pair_peak.diagonal();
  std::vector<std::pair<int, int>> out;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      if (pair_peak(i, j) > 0.0 && pair_peak(i, j) >= pair_threshold * std::sqrt(peak[i] * peak[j])) out.emplace_back(i, j);
  return out;
}

RadiationStateSpace::RadiationStateSpace(std::vector<RadiationMemoryPair> pairs) : pairs_(std::move(pairs)) {
  for (const RadiationMemoryPair& p : pairs_) {
    if (p.i < 0 || p.i > 5 || p.j < 0 || p.j > 5) throw std::invalid_argument("RadiationStateSpace: DOF outside 0-5");
    offsets_.push_back(state_count_);
    state_count_ += p.fit.order();
  }
}

Eigen::VectorXd RadiationStateSpace::state_rate(const Eigen::VectorXd& z, const Vector6& v) const {
  Eigen::VectorXd rate(state_count_);
  for (std::size_t p = 0; p < pairs_.size(); ++p) {
    const RadiationMemoryPair& pair = pairs_[p];
    const int n = pair.fit.order(), o = offsets_[p];
    rate.segment(o, n) = pair.fit.A * z.segment(o, n) + pair.fit.B * v[pair.j];
  }
  return rate;
}

Vector6 RadiationStateSpace::force(const Eigen::VectorXd& z) const {
  Vector6 f = Vector6::Zero();
  for (std::size_t p = 0; p < pairs_.size(); ++p) {
    const RadiationMemoryPair& pair = pairs_[p];
    f[pair.i] -= pair.fit.C.dot(z.segment(offsets_[p], pair.fit.order()));
  }
  return f;
}

RadiationStateSpace with_unit_input(const RadiationStateSpace& states) {
  std::vector<RadiationMemoryPair> pairs = states.pairs();
  for (RadiationMemoryPair& p : pairs) {
    const double s = p.fit.B.cwiseAbs().maxCoeff();
    if (!(s > 0.0)) continue;
    p.fit.B /= s;
    p.fit.C *= s;
  }
  return RadiationStateSpace(std::move(pairs));
}

Eigen::MatrixXd RadiationStateSpace::rate_state_jacobian() const {
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(state_count_, state_count_);
  for (std::size_t p = 0; p < pairs_.size(); ++p) {
    const int n = pairs_[p].fit.order();
    J.block(offsets_[p], offsets_[p], n, n) = pairs_[p].fit.A;
  }
  return J;
}

Eigen::MatrixXd RadiationStateSpace::rate_velocity_jacobian() const {
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(state_count_, 6);
  for (std::size_t p = 0; p < pairs_.size(); ++p) J.col(pairs_[p].j).segment(offsets_[p], pairs_[p].fit.order()) = pairs_[p].fit.B;
  return J;
}

Eigen::MatrixXd RadiationStateSpace::force_state_jacobian() const {
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(6, state_count_);
  for (std::size_t p = 0; p < pairs_.size(); ++p)
    J.row(pairs_[p].i).segment(offsets_[p], pairs_[p].fit.order()) = -pairs_[p].fit.C;
  return J;
}

RadiationStateSpace fit_radiation_state_space(const RadiationCoefficients& c, const RealizationSettings& settings,
                                              double pair_threshold) {
  std::vector<RadiationMemoryPair> pairs;
  for (const auto& [i, j] : memory_pairs(c, pair_threshold)) {
    const std::vector<double> b = damping_series(c, i, j);
    pairs.push_back({i, j, fit_kernel([&](double t) { return retardation_kernel(c.omega, b, t); }, settings)});
  }
  return RadiationStateSpace(std::move(pairs));
}

RadiationConvolution::RadiationConvolution(std::vector<Kernel> kernels, double dt) : kernels_(std::move(kernels)), dt_(dt) {
  if (!(dt > 0.0)) throw std::invalid_argument("RadiationConvolution: dt must be > 0");
  std::size_t n = 0;
  for (const Kernel& k : kernels_) {
    if (k.samples.size() < 2 || k.i < 0 || k.i > 5 || k.j < 0 || k.j > 5)
      throw std::invalid_argument("RadiationConvolution: each kernel needs a DOF pair in 0-5 and two samples");
    n = std::max(n, k.samples.size());
  }
  support_ = static_cast<double>(n - 1) * dt;
}

double RadiationConvolution::weighted_integral(const Kernel& k, double s0, double s1, double a, double b) const {
  const std::size_t last = k.samples.size() - 1;
  const double end = std::min(s1, static_cast<double>(last) * dt_);
  double sum = 0.0;
  double lo = std::max(s0, 0.0);
  while (lo < end) {
    // The kernel's cell m holding [lo, hi]: K linear there, K(s) = K_m + (s / dt - m) (K_{m+1} - K_m).
    const std::size_t m = std::min(static_cast<std::size_t>(std::floor(lo / dt_ * (1.0 + 1e-14))), last - 1);
    const double hi = std::min(static_cast<double>(m + 1) * dt_, end);
    if (hi > lo) {
      const auto K = [&](double s) { return k.samples[m] + (s / dt_ - static_cast<double>(m)) * (k.samples[m + 1] - k.samples[m]); };
      const double mid = 0.5 * (lo + hi);
      // Simpson, exact for the quadratic K(s) (a + b s) on the piece.
      sum += (hi - lo) / 6.0 * (K(lo) * (a + b * lo) + 4.0 * K(mid) * (a + b * mid) + K(hi) * (a + b * hi));
    }
    lo = std::max(hi, std::nextafter(lo, end));
  }
  return sum;
}

void RadiationConvolution::commit(double t, const Vector6& v) {
  while (!times_.empty() && times_.back() >= t) {
    times_.pop_back();
    velocities_.pop_back();
  }
  times_.push_back(t);
  velocities_.push_back(v);
  // Drop nodes no longer needed: keep the newest node at or before t - support.
  std::size_t first = 0;
  while (first + 1 < times_.size() && times_[first + 1] <= t - support_) ++first;
  if (first > 64) {  // in chunks, not every step
    times_.erase(times_.begin(), times_.begin() + static_cast<std::ptrdiff_t>(first));
    velocities_.erase(velocities_.begin(), velocities_.begin() + static_cast<std::ptrdiff_t>(first));
  }
}

Vector6 RadiationConvolution::force(double t, const Vector6& v) const {
  Vector6 f = Vector6::Zero();
  // History nodes before t, newest first, with the trial node (t, v) in front.
  std::size_t n = static_cast<std::size_t>(std::lower_bound(times_.begin(), times_.end(), t) - times_.begin());
  double t_next = t;
  Vector6 v_next = v;
  while (n > 0) {
    --n;
    const double t_prev = times_[n];
    const Vector6& v_prev = velocities_[n];
    // segment [t_prev, t_next] is s in [t - t_next, t - t_prev]; v(t - s) linear: v_next at s0, v_prev at s1
    const double s0 = t - t_next, s1 = t - t_prev, h = s1 - s0;
    if (s0 >= support_) break;
    if (h > 0.0) {
      for (const Kernel& k : kernels_) {
        const double slope = (v_prev[k.j] - v_next[k.j]) / h;  // v = a + b s
        f[k.i] -= weighted_integral(k, s0, s1, v_next[k.j] - slope * s0, slope);
      }
    }
    t_next = t_prev;
    v_next = v_prev;
  }
  return f;
}

Matrix6 RadiationConvolution::velocity_jacobian(double t) const {
  Matrix6 J = Matrix6::Zero();
  const std::size_t n = static_cast<std::size_t>(std::lower_bound(times_.begin(), times_.end(), t) - times_.begin());
  if (n == 0) return J;
  const double h = t - times_[n - 1];
  for (const Kernel& k : kernels_) J(k.i, k.j) -= weighted_integral(k, 0.0, h, 1.0, -1.0 / h);  // hat 1 - s/h
  return J;
}

RadiationConvolution radiation_convolution(const RadiationCoefficients& c, double dt, double duration, double pair_threshold) {
  std::vector<RadiationConvolution::Kernel> kernels;
  const int count = static_cast<int>(std::round(duration / dt)) + 1;
  for (const auto& [i, j] : memory_pairs(c, pair_threshold))
    kernels.push_back({i, j, retardation_kernel_samples(c.omega, damping_series(c, i, j), dt, count)});
  return RadiationConvolution(std::move(kernels), dt);
}

}  // namespace floatdyn
