// Analytic test problems for any TimeIntegrator (Newmark, HHT, IDA, CVODE): second-order residuals
// R(t, q, v, a) = 0 implementing SecondOrderProblem, each with its equation and, where one exists, its
// closed-form solution. Dimensionless units (time in s, coordinates in m).
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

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

}  // namespace floatdyn::analytic
