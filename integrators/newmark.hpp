// Fixed-step Newmark-beta and HHT-alpha integration of R(t, q, v, a) = 0, Newton-Raphson on KLU.
//
// One step of size h from (t0, q0, v0, a0) to t1 = t0 + h (Newmark 1959):
//     q1 = q0 + h v0 + h^2 ((1/2 - beta) a0 + beta a1),   v1 = v0 + h ((1 - gamma) a0 + gamma a1)
// HHT-alpha (Hilber, Hughes & Taylor 1977; alpha in [-1/3, 0], alpha = 0 is plain Newmark) enforces
// the equation at the intermediate instant:
//     R(t0 + (1 + alpha) h, (1 + alpha) q1 - alpha q0, (1 + alpha) v1 - alpha v0, a1) = 0
// Newton corrects q1 (and with it v1, a1) with the iteration matrix J = c_q dR/dq + c_v dR/dv +
// c_a dR/da, c_q = 1 + alpha, c_v = (1 + alpha) gamma / (beta h), c_a = 1 / (beta h^2). R and J are asked
// through SecondOrderProblem::blended_residual / blended_jacobian with the step's BlendedInstant (t0, h,
// 1 + alpha), so that a problem with prescribed inputs blends them as the state.
// With alpha = 0: beta = 1/4, gamma = 1/2 (average acceleration) is second order and conserves the
// energy of a linear undamped system; gamma > 1/2 damps and drops to first order. HHT with
// gamma = 1/2 - alpha, beta = (1 - alpha)^2 / 4 is second order and damps high frequencies, with
// spectral radius (1 + alpha) / (1 - alpha) as omega h -> infinity.
// The initial acceleration comes from equilibrium, R(t0, q0, v0, a0) = 0 (else the order drops to 1).
// Newton is modified Newton by default: the factorised J is kept across iterations and steps while
// the corrections contract at a rate rho <= jacobian_max_rate, and re-formed when they do not, after
// jacobian_max_age steps, when the step size changes (halving), at initialise() (a restart after an
// event changes the problem) and after a failed solve, which is then retried once with a fresh J. The
// convergence test accounts for the rate (rho / (1 - rho)) |dq|_w <= 1, see newton_solver.hpp, so each
// step's answer is within the Newton tolerance of full Newton's (reuse_jacobian = false).
#pragma once

#include <memory>
#include <string>

#include <Eigen/Core>

#include "integrators/acceleration_predictor.hpp"
#include "integrators/newton_solver.hpp"
#include "integrators/problem.hpp"
#include "integrators/time_integrator.hpp"

namespace floatdyn {

struct NewmarkSettings {
  double step = 0.01;               // s, h
  double beta = 0.25, gamma = 0.5;  // Newmark parameters (average acceleration by default)
  double alpha = 0.0;               // HHT alpha in [-1/3, 0]; 0 = plain Newmark
  double newton_tolerance = 1e-10;  // |dq_i| <= tol (1 + |q_i|), with the residual finite
  int max_newton_iterations = 25;
  bool reuse_jacobian = true;        // modified Newton; false = full Newton (a fresh J every iteration)
  double jacobian_max_rate = 0.2;    // re-form J when rho = |dq_k| / |dq_k-1| exceeds this; in (0, 1/2]
  int jacobian_max_age = 20;         // steps one J serves at most
  // The first Newton iteration of a step is tested with the rate the kept J showed in earlier steps,
  // rho / (1 - rho) |dq_1|_w <= 1, as IDA and CVODE do (newton_solver.hpp, JacobianReuse::carry_rate), instead
  // of |dq_1|_w <= 1: a step whose predictor is close enough then costs one residual, not two.
  bool carry_newton_rate = true;
  int max_step_halvings = 4;         // a recoverable failure retries the step as halves, at most this deep
  int predictor_max_order = 3;       // highest extrapolation order of the first guess (acceleration_predictor.hpp)
  // the iteration matrix's solver: automatic (the block tridiagonal LU for a block tridiagonal pattern, one line's) or KLU
  DirectSolverChoice direct_solver = DirectSolverChoice::automatic;

  // HHT-alpha with its second-order, dissipative parameters gamma = 1/2 - alpha, beta = (1 - alpha)^2 / 4.
  static NewmarkSettings hht(double alpha, double step);
  // Throws std::invalid_argument naming the offending setting.
  void validate() const;
};

class NewmarkIntegrator final : public TimeIntegrator {
 public:
  // Keeps a reference to problem, which must outlive the integrator. Validates the settings.
  NewmarkIntegrator(SecondOrderProblem& problem, const NewmarkSettings& settings);
  ~NewmarkIntegrator() override;
  NewmarkIntegrator(const NewmarkIntegrator&) = delete;
  NewmarkIntegrator& operator=(const NewmarkIntegrator&) = delete;

  std::string name() const override;  // "Newmark" or "HHT-alpha"
  // Solves R(t0, q0, v0, a0) = 0 for a0; throws IntegrationError if that fails. May be called again
  // to restart (after an event); the statistics keep accumulating.
  void initialise(double t0, const Eigen::VectorXd& q0, const Eigen::VectorXd& v0) override;
  // Fixed steps of h up to t_out, which must be t0 + n h (within 1e-9 h), else std::invalid_argument.
  void advance_to(double t_out) override;
  double time() const override { return t_; }
  const Eigen::VectorXd& q() const override { return q_; }
  const Eigen::VectorXd& v() const override { return v_; }
  // For HHT this is a1 of the scheme, which satisfies R at the intermediate instant, not at time().
  const Eigen::VectorXd& a() const override { return a_; }
  const SolverStatistics& statistics() const override { return statistics_; }
  const NewmarkSettings& settings() const { return settings_; }

 private:
  class StepSystem;

  void take_step(double t_start, double h, int depth);
  NewtonReport try_step(double t_start, double h);
  void accept_step(double h);

  SecondOrderProblem& problem_;
  NewmarkSettings settings_;
  SolverStatistics statistics_;
  bool initialised_ = false;
  double t0_ = 0.0;
  double t_ = 0.0;
  long step_count_ = 0;  // full steps of h since t0: time() = t0 + step_count h
  Eigen::VectorXd q_, v_, a_;     // state at time()
  Eigen::VectorXd q1_, v1_, a1_;  // end of the step being solved
  AccelerationPredictor predictor_;  // the first guess of a1, from the last steps' accelerations
  std::unique_ptr<NewtonSolver> newton_;
  std::unique_ptr<StepSystem> step_system_;
  double jacobian_h_ = 0.0;  // step whose coefficients the kept Jacobian has (0: none)
};

}  // namespace floatdyn
