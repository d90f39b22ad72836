// Analytic test problems for any TimeIntegrator (Newmark, HHT, IDA, CVODE): second-order residuals
// R(t, q, v, a) = 0 implementing SecondOrderProblem, each with its equation and, where one exists, its
// closed-form solution. Dimensionless units (time in s, coordinates in m).
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "integrators/problem.hpp"
#include "integrators/sparse_pattern.hpp"

namespace floatdyn::analytic {

struct ExactState {
  double q;
  double v;
};

// Free vibration of q'' + 2 zeta omega q' + omega^2 q = 0 with 0 <= zeta < 1, q(0) = q0, q'(0) = v0:
//   q(t) = exp(-s t) (q0 cos(wd t) + B sin(wd t)),   s = zeta omega, wd = omega sqrt(1 - zeta^2),
//   B = (v0 + s q0) / wd;   q'(t) = exp(-s t) ((B wd - s q0) cos(wd t) - (q0 wd + s B) sin(wd t)).
inline ExactState damped_free_vibration(double omega, double zeta, double q0, double v0, double t) {
  if (!(zeta >= 0.0 && zeta < 1.0)) throw std::invalid_argument("damped_free_vibration: needs 0 <= zeta < 1");
  const double s = zeta * omega;
  const double wd = omega * std::sqrt(1.0 - zeta * zeta);
  const double b = (v0 + s * q0) / wd;
  const double decay = std::exp(-s * t);
  const double c = std::cos(wd * t);
  const double sn = std::sin(wd * t);
  return {decay * (q0 * c + b * sn), decay * ((b * wd - s * q0) * c - (q0 * wd + s * b) * sn)};
}

// One coordinate with a diagonal-only pattern and a name for messages.
class OneDofProblem : public SecondOrderProblem {
 public:
  explicit OneDofProblem(std::string name) : name_(std::move(name)), pattern_(1, {}) {}
  int size() const override { return 1; }
  const SparsePattern& pattern() const override { return pattern_; }
  std::string coordinate_name(int /*i*/) const override { return name_; }

 private:
  std::string name_;
  SparsePattern pattern_;
};

// Damped linear oscillator q'' + 2 zeta omega q' + omega^2 q = 0:
//   R = a + 2 zeta omega v + omega^2 q   (m/s^2), closed form damped_free_vibration.
class DampedOscillator : public OneDofProblem {
 public:
  DampedOscillator(double omega, double zeta, std::string name = "oscillator.q")
      : OneDofProblem(std::move(name)), omega_(omega), zeta_(zeta) {}

  Status residual(double /*t*/, const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& a,
                  Eigen::VectorXd& r) override {
    r[0] = a[0] + 2.0 * zeta_ * omega_ * v[0] + omega_ * omega_ * q[0];
    return Status::ok;
  }
  Status jacobian(double /*t*/, const Eigen::VectorXd& /*q*/, const Eigen::VectorXd& /*v*/,
                  const Eigen::VectorXd& /*a*/, double c_q, double c_v, double c_a, SparseMatrix& J) override {
    J.coeffRef(0, 0) += c_q * omega_ * omega_ + c_v * 2.0 * zeta_ * omega_ + c_a;
    return Status::ok;
  }

  ExactState exact(double q0, double v0, double t) const { return damped_free_vibration(omega_, zeta_, q0, v0, t); }
  double omega() const { return omega_; }
  double zeta() const { return zeta_; }

 private:
  double omega_;
  double zeta_;
};

// Undamped oscillator q'' + omega^2 q = 0: q(t) = q0 cos(omega t) + v0 / omega sin(omega t); the energy
// E = v^2 / 2 + omega^2 q^2 / 2 (per unit mass, m^2/s^2) is constant.
class UndampedOscillator : public DampedOscillator {
 public:
  explicit UndampedOscillator(double omega, std::string name = "oscillator.q")
      : DampedOscillator(omega, 0.0, std::move(name)) {}
  double energy(double q, double v) const { return 0.5 * v * v + 0.5 * omega() * omega() * q * q; }
};

// Forced Duffing oscillator q'' + c q' + k q + k3 q^3 = F cos(W t):
//   R = a + c v + k q + k3 q^3 - F cos(W t),   dR/dq = k + 3 k3 q^2, dR/dv = c, dR/da = 1.
// No closed form: orders come from step halving against a fine reference.
struct DuffingParameters {
  double c = 0.1;   // 1/s
  double k = 1.0;   // 1/s^2
  double k3 = 1.0;  // 1/(m^2 s^2)
  double F = 0.5;   // m/s^2
  double W = 1.4;   // rad/s
};

class DuffingOscillator : public OneDofProblem {
 public:
  explicit DuffingOscillator(DuffingParameters p = {}) : OneDofProblem("duffing.q"), p_(p) {}

  Status residual(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& a,
                  Eigen::VectorXd& r) override {
    r[0] = a[0] + p_.c * v[0] + p_.k * q[0] + p_.k3 * q[0] * q[0] * q[0] - p_.F * std::cos(p_.W * t);
    return Status::ok;
  }
  Status jacobian(double /*t*/, const Eigen::VectorXd& q, const Eigen::VectorXd& /*v*/,
                  const Eigen::VectorXd& /*a*/, double c_q, double c_v, double c_a, SparseMatrix& J) override {
    J.coeffRef(0, 0) += c_q * (p_.k + 3.0 * p_.k3 * q[0] * q[0]) + c_v * p_.c + c_a;
    return Status::ok;
  }

 private:
  DuffingParameters p_;
};

// Stiff two-mass chain: unit masses, a soft spring k_s from the ground to mass 1, a stiff spring k_f
// between masses 1 and 2, Rayleigh damping C = a_r M + b_r K:
//   R = M a + C v + K q,   M = I,   K = [[k_s + k_f, -k_f], [-k_f, k_f]]   (N/kg).
// Closed form by modal superposition: K phi_i = omega_i^2 phi_i (orthonormal phi_i), modal damping
// zeta_i = a_r / (2 omega_i) + b_r omega_i / 2, q(t) = sum_i phi_i x_i(t) with x_i the damped free
// vibration from x_i(0) = phi_i^T q0, x_i'(0) = phi_i^T v0. For k_f >> k_s: omega_slow^2 ~ k_s / 2
// (the masses move together), omega_fast^2 ~ 2 k_f (they move against each other).
// The 2 x 2 eigenproblem in closed form: lambda = (K00 + K11) / 2 -+ sqrt(((K00 - K11) / 2)^2 + K01^2),
// eigenvector (K01, lambda - K00).
class StiffTwoDof : public SecondOrderProblem {
 public:
  StiffTwoDof(double k_slow = 1.0, double k_fast = 1.0e4, double a_r = 0.0, double b_r = 0.0)
      : pattern_(2, {{0, 1}, {1, 0}}), a_r_(a_r), b_r_(b_r) {
    K_ << k_slow + k_fast, -k_fast, -k_fast, k_fast;
    C_ = a_r * Eigen::Matrix2d::Identity() + b_r * K_;
    const double mean = 0.5 * (K_(0, 0) + K_(1, 1));
    const double radius = std::hypot(0.5 * (K_(0, 0) - K_(1, 1)), K_(0, 1));
    const double lambda[2] = {mean - radius, mean + radius};
    for (int i = 0; i < 2; ++i) {
      omega_[i] = std::sqrt(lambda[i]);
      modes_.col(i) = Eigen::Vector2d(K_(0, 1), lambda[i] - K_(0, 0)).normalized();
    }
  }

  int size() const override { return 2; }
  const SparsePattern& pattern() const override { return pattern_; }
  std::string coordinate_name(int i) const override { return i == 0 ? "chain.mass1.x" : "chain.mass2.x"; }

  Status residual(double /*t*/, const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& a,
                  Eigen::VectorXd& r) override {
    for (int i = 0; i < 2; ++i)
      r[i] = a[i] + C_(i, 0) * v[0] + C_(i, 1) * v[1] + K_(i, 0) * q[0] + K_(i, 1) * q[1];
    return Status::ok;
  }
  Status jacobian(double /*t*/, const Eigen::VectorXd& /*q*/, const Eigen::VectorXd& /*v*/,
                  const Eigen::VectorXd& /*a*/, double c_q, double c_v, double c_a, SparseMatrix& J) override {
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j)
        add_to_pattern(J, i, j, c_q * K_(i, j) + c_v * C_(i, j) + (i == j ? c_a : 0.0));
    return Status::ok;
  }

  double omega(int mode) const { return omega_[mode]; }
  double zeta(int mode) const { return a_r_ / (2.0 * omega_[mode]) + b_r_ * omega_[mode] / 2.0; }
  // Columns are the orthonormal mode shapes, slow first.
  const Eigen::Matrix2d& modes() const { return modes_; }

  // Exact (q, v) at t from q(0) = q0, q'(0) = v0.
  std::pair<Eigen::Vector2d, Eigen::Vector2d> exact(const Eigen::Vector2d& q0, const Eigen::Vector2d& v0,
                                                    double t) const {
    Eigen::Vector2d q = Eigen::Vector2d::Zero();
    Eigen::Vector2d v = Eigen::Vector2d::Zero();
    for (int i = 0; i < 2; ++i) {
      const Eigen::Vector2d phi = modes_.col(i);
      const ExactState x = damped_free_vibration(omega_[i], zeta(i), phi.dot(q0), phi.dot(v0), t);
      q += x.q * phi;
      v += x.v * phi;
    }
    return {q, v};
  }

 private:
  SparsePattern pattern_;
  Eigen::Matrix2d K_;
  Eigen::Matrix2d C_;
  double a_r_;
  double b_r_;
  double omega_[2] = {0.0, 0.0};
  Eigen::Matrix2d modes_ = Eigen::Matrix2d::Zero();
};

// A chain of n point masses m_i between two walls, neighbours joined by hardening springs with force
// s(d) = k d + k3 d^3 for the elongation d, and by dashpots c (q_0 = q_{n+1} = 0 are the walls):
//   R_i = m_i a_i + s(q_i - q_{i-1}) - s(q_{i+1} - q_i) + c (2 v_i - v_{i-1} - v_{i+1})   (N)
//   dR_i/dq_i = s'(d_i) + s'(d_{i+1}), dR_i/dq_{i-1} = -s'(d_i), dR_i/dq_{i+1} = -s'(d_{i+1}),
//   s'(d) = k + 3 k3 d^2, d_i = q_i - q_{i-1}; the same stencil with c for dR/dv; dR/da = diag(m).
// Tridiagonal pattern. The masses m_i = 1 + 0.5 sin(i) kg vary along the chain. With c = 0 the energy
//   E = sum_i m_i v_i^2 / 2 + sum_{i=1}^{n+1} (k d_i^2 / 2 + k3 d_i^4 / 4)   (J) is constant.
class NonlinearSpringChain : public SecondOrderProblem {
 public:
  NonlinearSpringChain(int n, double k = 1.0e4, double k3 = 1.0e6, double c = 1.0)
      : n_(n), k_(k), k3_(k3), c_(c), pattern_(n, neighbours(n)), m_(n) {
    for (int i = 0; i < n; ++i) m_[i] = 1.0 + 0.5 * std::sin(static_cast<double>(i + 1));
  }

  int size() const override { return n_; }
  const SparsePattern& pattern() const override { return pattern_; }
  std::string coordinate_name(int i) const override { return "chain.mass" + std::to_string(i + 1) + ".x"; }

  Status residual(double /*t*/, const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& a,
                  Eigen::VectorXd& r) override {
    for (int i = 0; i < n_; ++i) {
      const double d_left = q[i] - at(q, i - 1), d_right = at(q, i + 1) - q[i];
      r[i] = m_[i] * a[i] + force(d_left) - force(d_right) + c_ * (2.0 * v[i] - at(v, i - 1) - at(v, i + 1));
    }
    return Status::ok;
  }
  Status jacobian(double /*t*/, const Eigen::VectorXd& q, const Eigen::VectorXd& /*v*/,
                  const Eigen::VectorXd& /*a*/, double c_q, double c_v, double c_a, SparseMatrix& J) override {
    for (int i = 0; i < n_; ++i) {
      const double s_left = stiffness(q[i] - at(q, i - 1)), s_right = stiffness(at(q, i + 1) - q[i]);
      add_to_pattern(J, i, i, c_q * (s_left + s_right) + c_v * 2.0 * c_ + c_a * m_[i]);
      if (i > 0) add_to_pattern(J, i, i - 1, -c_q * s_left - c_v * c_);
      if (i + 1 < n_) add_to_pattern(J, i, i + 1, -c_q * s_right - c_v * c_);
    }
    return Status::ok;
  }

  double energy(const Eigen::VectorXd& q, const Eigen::VectorXd& v) const {
    double e = 0.0;
    for (int i = 0; i < n_; ++i) e += 0.5 * m_[i] * v[i] * v[i];
    for (int i = 0; i <= n_; ++i) {
      const double d = at(q, i) - at(q, i - 1);
      e += 0.5 * k_ * d * d + 0.25 * k3_ * d * d * d * d;
    }
    return e;
  }
  // The shape q_i = amplitude sin(pi i / (n + 1)) of the slowest linear mode of a uniform chain.
  Eigen::VectorXd arch(double amplitude) const {
    Eigen::VectorXd q(n_);
    for (int i = 0; i < n_; ++i) q[i] = amplitude * std::sin(3.14159265358979323846 * (i + 1) / (n_ + 1));
    return q;
  }

 private:
  static std::vector<std::pair<Index, Index>> neighbours(int n) {
    std::vector<std::pair<Index, Index>> entries;
    for (Index i = 0; i + 1 < n; ++i) {
      entries.emplace_back(i, i + 1);
      entries.emplace_back(i + 1, i);
    }
    return entries;
  }
  // x_i, with the walls x_{-1} = x_n = 0 (0-based).
  double at(const Eigen::VectorXd& x, int i) const { return i < 0 || i >= n_ ? 0.0 : x[i]; }
  double force(double d) const { return k_ * d + k3_ * d * d * d; }
  double stiffness(double d) const { return k_ + 3.0 * k3_ * d * d; }

  int n_;
  double k_, k3_, c_;
  SparsePattern pattern_;
  Eigen::VectorXd m_;
};

// An index-1 algebraic row: a unit mass on a spring, q0'' + omega^2 q0 = 0, and a coordinate q1 that
// follows q0^2 through the rate form of q1 - q0^2 = const:
//   R_0 = a0 + omega^2 q0,   R_1 = v1 - 2 q0 v0   (algebraic: no a; a1 appears in no row, so v1 is an
//   algebraic variable, fixed by R_1 since dR_1/dv1 = 1).
// (The position form R_1 = q1 - q0^2 would contain no algebraic variable: index 2, and IDACalcIC's
// matrix would be singular.) Closed form: q0, v0 of the harmonic oscillator, v1 = 2 q0 v0,
// q1 = q0^2 + q1(0) - q0(0)^2.
class ParabolicFollower : public SecondOrderProblem {
 public:
  explicit ParabolicFollower(double omega) : omega_(omega), pattern_(2, {{1, 0}}) {}

  int size() const override { return 2; }
  const SparsePattern& pattern() const override { return pattern_; }
  std::vector<bool> algebraic_rows() const override { return {false, true}; }
  std::string coordinate_name(int i) const override { return i == 0 ? "slider.x" : "follower.y"; }

  Status residual(double /*t*/, const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& a,
                  Eigen::VectorXd& r) override {
    r[0] = a[0] + omega_ * omega_ * q[0];
    r[1] = v[1] - 2.0 * q[0] * v[0];
    return Status::ok;
  }
  Status jacobian(double /*t*/, const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& /*a*/,
                  double c_q, double c_v, double c_a, SparseMatrix& J) override {
    add_to_pattern(J, 0, 0, c_q * omega_ * omega_ + c_a);
    add_to_pattern(J, 1, 0, -2.0 * (c_q * v[0] + c_v * q[0]));
    add_to_pattern(J, 1, 1, c_v);
    return Status::ok;
  }

  // Exact q, v at t from q0 = (x0, y0), v0 = (u0, any).
  std::pair<Eigen::Vector2d, Eigen::Vector2d> exact(const Eigen::Vector2d& q0, double u0, double t) const {
    const ExactState x = damped_free_vibration(omega_, 0.0, q0[0], u0, t);
    return {Eigen::Vector2d(x.q, x.q * x.q + q0[1] - q0[0] * q0[0]), Eigen::Vector2d(x.v, 2.0 * x.q * x.v)};
  }
  double omega() const { return omega_; }

 private:
  double omega_;
  SparsePattern pattern_;
};

// A mass that grows with its displacement (the Lagrangian T = (1 + q^2) v^2 / 2, V = omega^2 q^2 / 2):
//   R = (1 + q^2) a + q v^2 + omega^2 q,   dR/dq = 2 q a + v^2 + omega^2,   dR/dv = 2 q v,   dR/da = 1 + q^2.
// No closed form; the energy E = (1 + q^2) v^2 / 2 + omega^2 q^2 / 2 (m^2/s^2) is constant.
class VariableMassOscillator : public OneDofProblem {
 public:
  explicit VariableMassOscillator(double omega) : OneDofProblem("pendulum.q"), omega_(omega) {}

  Status residual(double /*t*/, const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& a,
                  Eigen::VectorXd& r) override {
    r[0] = (1.0 + q[0] * q[0]) * a[0] + q[0] * v[0] * v[0] + omega_ * omega_ * q[0];
    return Status::ok;
  }
  Status jacobian(double /*t*/, const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& a,
                  double c_q, double c_v, double c_a, SparseMatrix& J) override {
    J.coeffRef(0, 0) += c_q * (2.0 * q[0] * a[0] + v[0] * v[0] + omega_ * omega_) + c_v * 2.0 * q[0] * v[0] +
                        c_a * (1.0 + q[0] * q[0]);
    return Status::ok;
  }
  double energy(double q, double v) const { return 0.5 * (1.0 + q * q) * v * v + 0.5 * omega_ * omega_ * q * q; }

 private:
  double omega_;
};

// A point mass falling under gravity onto a rigid support at q = 0: R = a + g (m/s^2). The event
// function g_0 = q falls through zero at touchdown; the handler then puts q = 0, reverses the velocity
// with restitution e, v+ = -e v-, and asks to reinitialise (or to stop, at touchdown number stop_after).
// From q(0) = h > 0, v(0) = 0 the first touchdown is at t_1 = sqrt(2 h / g) with speed u_1 = g t_1; the
// k-th rebound leaves at e^k u_1 and flies for 2 e^k u_1 / g, so
//   t_{k+1} = t_1 + (2 u_1 / g) e (1 - e^k) / (1 - e).
class BouncingMass : public OneDofProblem {
 public:
  BouncingMass(double g, double e, int stop_after) : OneDofProblem("ball.z"), g_(g), e_(e), stop_after_(stop_after) {}

  Status residual(double /*t*/, const Eigen::VectorXd& /*q*/, const Eigen::VectorXd& /*v*/,
                  const Eigen::VectorXd& a, Eigen::VectorXd& r) override {
    r[0] = a[0] + g_;
    return Status::ok;
  }
  Status jacobian(double /*t*/, const Eigen::VectorXd& /*q*/, const Eigen::VectorXd& /*v*/,
                  const Eigen::VectorXd& /*a*/, double /*c_q*/, double /*c_v*/, double c_a,
                  SparseMatrix& J) override {
    J.coeffRef(0, 0) += c_a;
    return Status::ok;
  }
  int num_events() const override { return 1; }
  Status events(double /*t*/, const Eigen::VectorXd& q, const Eigen::VectorXd& /*v*/, const Eigen::VectorXd& /*a*/,
                Eigen::VectorXd& g) override {
    g[0] = q[0];
    return Status::ok;
  }
  EventAction handle_events(double t, const std::vector<int>& which, const std::vector<int>& direction,
                            Eigen::VectorXd& q, Eigen::VectorXd& v) override {
    if (which.size() != 1 || which[0] != 0 || direction[0] != -1) return EventAction::continue_integration;
    touchdowns_.push_back(t);
    impact_speeds_.push_back(-v[0]);
    if (static_cast<int>(touchdowns_.size()) >= stop_after_) return EventAction::stop;
    q[0] = 0.0;
    v[0] = -e_ * v[0];
    return EventAction::reinitialise;
  }

  // t_k (k = 1, 2, ...) from q(0) = h, v(0) = 0.
  double touchdown(double h, int k) const {
    const double t1 = std::sqrt(2.0 * h / g_);
    const double u1 = g_ * t1;
    return t1 + (2.0 * u1 / g_) * e_ * (1.0 - std::pow(e_, k - 1)) / (1.0 - e_);
  }
  const std::vector<double>& touchdowns() const { return touchdowns_; }
  const std::vector<double>& impact_speeds() const { return impact_speeds_; }

 private:
  double g_, e_;
  int stop_after_;
  std::vector<double> touchdowns_;
  std::vector<double> impact_speeds_;
};

}  // namespace floatdyn::analytic
