// Radiation memory of a rigid body in the time domain (Cummins 1962): with A_inf in the mass matrix, the
// load that remains of the radiation is, for each DOF i,
//     F_i(t) = - sum_j int_0^t K_ij(t - s) v_j(s) ds                                      N or N m
// with v the body's velocity (m/s, rad/s) about the BEM reference point and K_ij the retardation kernel of
// B_ij (retardation_kernel.hpp). Two ways to evaluate it, selectable:
//
// RadiationStateSpace: each pair's kernel realised as K_ij(t) ~ C e^{A t} B (kernel_realization.hpp), so
//     z_ij' = A_ij z_ij + B_ij v_j,   F_i = - sum_j C_ij z_ij,
// ordinary first-order states of the ODE, linear, with the exact Jacobian blocks A, B and -C.
//
// RadiationConvolution: the integral itself over a stored velocity history (below).
//
// Which pairs: those whose damping reaches pair_threshold sqrt(max B_ii max B_jj) somewhere in the table
// (default 1e-2; for OC4 this keeps the diagonal and surge-pitch, sway-roll, and leaves out surge-heave at
// 0.3 % and the rest below 1e-4, couplings that a symmetric body does not have and the BEM gives as noise).
#pragma once

#include <utility>
#include <vector>

#include <Eigen/Core>

#include "models/common/vec.hpp"
#include "models/hydro/kernel_realization.hpp"
#include "models/hydro/radiation_coefficients.hpp"

namespace floatdyn {

// The (0-based) DOF pairs (i, j) of the header's rule.
std::vector<std::pair<int, int>> memory_pairs(const RadiationCoefficients& c, double pair_threshold = 1e-2);

struct RadiationMemoryPair {
  int i, j;  // 0-based: the load on DOF i from the velocity of DOF j
  KernelRealization fit;
};

class RadiationStateSpace {
 public:
  RadiationStateSpace() = default;
  explicit RadiationStateSpace(std::vector<RadiationMemoryPair> pairs);

  int state_count() const { return state_count_; }
  const std::vector<RadiationMemoryPair>& pairs() const { return pairs_; }
  int offset(std::size_t pair) const { return offsets_[pair]; }  // first state of the pair

  // z' = A z + B v (all pairs stacked), 1/s times the state.
  Eigen::VectorXd state_rate(const Eigen::VectorXd& z, const Vector6& v) const;
  // F = -C z, N and N m.
  Vector6 force(const Eigen::VectorXd& z) const;
  // The exact Jacobians: d z'/dz (block diagonal), d z'/dv (n x 6), dF/dz (6 x n).
  Eigen::MatrixXd rate_state_jacobian() const;
  Eigen::MatrixXd rate_velocity_jacobian() const;
  Eigen::MatrixXd force_state_jacobian() const;

 private:
  std::vector<RadiationMemoryPair> pairs_;
  std::vector<int> offsets_;  // first state of each pair
  int state_count_ = 0;
};

// The same realizations with each pair's states rescaled, z -> z / s with s = max |B| (B -> B / s, C -> C s;
// C e^{A t} B unchanged), so that max |B| = 1: a state then has the units of its velocity times seconds (m or
// rad), which is what an integrator's absolute tolerances assume of a coordinate's rate.
RadiationStateSpace with_unit_input(const RadiationStateSpace& states);

// Each pair of memory_pairs fitted by fit_kernel on K_ij from B_ij.
RadiationStateSpace fit_radiation_state_space(const RadiationCoefficients& c, const RealizationSettings& settings = {},
                                              double pair_threshold = 1e-2);

// The convolution over a velocity history. The kernel of each pair is sampled at k dt up to its support
// T = (N - 1) dt and taken linear between samples; the velocity is linear between the history's nodes.
// Each product of the two is then quadratic on the pieces between both sets of nodes, and Simpson's rule
// integrates it exactly there: the only approximations are the two linear interpolants (of K: error
// dt^2 max|K''| / 8; of v: h^2 max|v''| / 8 for the integrator's steps h) and the support T.
//
// Variable steps and step rejection: force(t, v) reads the committed history and the trial velocity v at
// t and changes nothing; the history used is every committed node before t plus (t, v). Only commit(t, v)
// writes, called by the application once a step is accepted, so Newton iterates, a rejected step and the
// trial steps of IDA or CVODE leave no trace. A commit at or before the last committed time first drops
// the nodes at and after it (a step redone, or a restart from an earlier instant). Before the first
// commit the body is taken at rest. Nodes older than the support are dropped.
class RadiationConvolution {
 public:
  struct Kernel {
    int i, j;                     // 0-based DOF pair
    std::vector<double> samples;  // K_ij(k dt), N/m/s (per pair's units)
  };
  RadiationConvolution() = default;
  // dt > 0 and at least two samples in every kernel, else std::invalid_argument.
  RadiationConvolution(std::vector<Kernel> kernels, double dt);

  void commit(double t, const Vector6& v);
  Vector6 force(double t, const Vector6& v) const;
  // dF/dv at t for the trial velocity (the hat of the last node): -sum int_0^h K(s) (1 - s/h) ds per pair.
  Matrix6 velocity_jacobian(double t) const;
  double support() const { return support_; }
  std::size_t history_size() const { return times_.size(); }

 private:
  // int_{s0}^{s1} K(s) (a + b s) ds, exact for the linear K between its samples.
  double weighted_integral(const Kernel& k, double s0, double s1, double a, double b) const;

  std::vector<Kernel> kernels_;
  double dt_ = 0.0, support_ = 0.0;
  std::vector<double> times_;
  std::vector<Vector6> velocities_;
};

// Each pair of memory_pairs sampled at dt over [0, duration].
RadiationConvolution radiation_convolution(const RadiationCoefficients& c, double dt = 0.025, double duration = 100.0,
                                           double pair_threshold = 1e-2);

}  // namespace floatdyn
