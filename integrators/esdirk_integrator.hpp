// Adaptive ESDIRK (explicit-first-stage, singly diagonally implicit Runge-Kutta) integration of
// R(t, q, v, a) = 0 in its second-order form: the Runge-Kutta stages are taken for y = [q; v], y' = [v; a],
// and each implicit stage is solved for its velocity directly on R, with no inner solve for a.
//
// One step of size h from (t_n, q_n, v_n, a_n), Butcher table (A, b, c, d) with diagonal gamma, a_11 = 0
// (explicit first stage) and b_j = a_sj (stiffly accurate); stage i = 2..s at t_i = t_n + c_i h:
//     V_i = v_n + h sum_{j<i} a_ij A_j + h gamma A_i,   Q_i = q_n + h sum_{j<i} a_ij V_j + h gamma V_i,
//     R(t_i, Q_i, V_i, A_i) = 0,
// with (V_1, A_1) = (v_n, a_n). Newton on V_i: Q_i = qhat_i + h gamma V_i, A_i = (V_i - vhat_i) / (h gamma),
// iteration matrix dR/dV_i = h gamma dR/dq + dR/dv + dR/da / (h gamma) (the one matrix of every stage and, while
// h gamma holds, of every step: modified Newton with the rate test of newton_solver.hpp). The step's end is
// the last stage, (q, v, a)_{n+1} = (Q_s, V_s, A_s), so R = 0 holds there and a_{n+1} starts the next step.
// The local error estimate is h sum_j (b_j - d_j) [V_j; A_j] (d the embedded method), in the WRMS norm of
// the weights 1 / (rtol |y_i| + atol_i) as in CVODE; a step with norm > 1 is retried with a smaller h.
//
// Why (issue 11): the methods are L-stable. IDA's and CVODE's BDF orders 3 to 5 are not A-stable, so an
// undamped high-frequency mode bounds their step even when it carries nothing (a line's element axial modes:
// IDA's step falls as 1 / N with the element count); order 2 is A-stable but needs ~10x more steps for the
// same error. ESDIRK of order 4 or 5 damps the unresolved modes and takes its step from the resolved motion.
//
// The tables are SUNDIALS ARKODE's (ARKodeButcherTable_LoadDIRKByName; Kennedy & Carpenter 2016, 2019):
// ESDIRK547L2SA2 (order 5, embedded 4, 7 stages, the default), ESDIRK436L2SA (4, 3, 6 stages),
// ESDIRK437L2SA (4, 3, 7), ESDIRK325L2SA (3, 2, 5). Outputs are at exact instants (a step is cut to end
// there); no events (use IDA or CVODE), no algebraic rows.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "integrators/newton_solver.hpp"
#include "integrators/problem.hpp"
#include "integrators/time_integrator.hpp"

namespace floatdyn {

struct EsdirkSettings {
  double rtol = 1e-6;
  std::vector<double> atol_q{1e-6};  // units of q: one value for every coordinate, or one per coordinate
  std::vector<double> atol_v{1e-6};  // units of v: likewise
  std::string method = "ESDIRK547L2SA2";  // ARKODE's table name, with or without the "ARKODE_" prefix and suffix
  double initial_step = 0.0;  // s; 0 = from the accelerations (|h a| ~ rtol-scaled state)
  double max_step = 0.0;      // s; 0 = no limit
  double fixed_step = 0.0;    // s; > 0: no error control, every step this long (order-of-accuracy studies)
  long max_num_steps = 10000000;  // steps per advance_to call
  // Newton on each stage stops at |dV_i| <= nonlinear_convergence (rtol |V_i| + atol_v_i) in the root mean square
  // over the coordinates (NewtonNorm::rms): a fraction of the error weights in the error test's norm, as CVODE's 0.1.
  double nonlinear_convergence = 0.1;
  int max_nonlinear_iterations = 4;  // per stage solve; more, and the step is retried at h / 4 with a fresh J
  double jacobian_gamma_change = 0.3;  // re-form J when h gamma has changed by more than this fraction (ARKODE: 0.2)
  double max_growth = 5.0;  // largest step ratio after an accepted step
  // An accepted step's proposed ratio below this (and >= 1) keeps h: the iteration matrix, which depends on
  // h gamma, then stays valid (IDA also grows its step only by a factor of 2).
  double growth_deadband = 1.5;
  // the iteration matrix's solver: automatic (the block tridiagonal LU for a block tridiagonal pattern, one line's) or KLU
  DirectSolverChoice direct_solver = DirectSolverChoice::automatic;

  // Throws std::invalid_argument naming the offending setting; n is the problem's size.
  void validate(Index n) const;
};

class EsdirkIntegrator final : public TimeIntegrator {
 public:
  // Keeps a reference to problem, which must outlive the integrator. Validates the settings and loads the table;
  // throws std::invalid_argument for a problem with events or algebraic rows or for an unknown table.
  EsdirkIntegrator(SecondOrderProblem& problem, const EsdirkSettings& settings);
  ~EsdirkIntegrator() override;
  EsdirkIntegrator(const EsdirkIntegrator&) = delete;
  EsdirkIntegrator& operator=(const EsdirkIntegrator&) = delete;

  std::string name() const override { return "ESDIRK"; }
  // Solves R(t0, q0, v0, a0) = 0 for a0 (IntegrationError if that fails); may be called again to restart.
  void initialise(double t0, const Eigen::VectorXd& q0, const Eigen::VectorXd& v0) override;
  // Steps to exactly t_out >= time(); IntegrationError when a step fails at the smallest step or the step
  // count runs out (the state is then that of the last accepted step).
  void advance_to(double t_out) override;
  double time() const override { return t_; }
  const Eigen::VectorXd& q() const override { return q_; }
  const Eigen::VectorXd& v() const override { return v_; }
  const Eigen::VectorXd& a() const override { return a_; }
  const SolverStatistics& statistics() const override { return statistics_; }
  const EsdirkSettings& settings() const { return settings_; }

  int order() const { return order_; }           // of the method
  int stages() const { return stages_; }
  double next_step() const { return h_next_; }   // s, the step the controller proposes next

 private:
  class StageSystem;
  enum class Attempt { accepted, error_test_failed, newton_failed };

  Attempt try_step(double h, double& error_norm);
  void accept_step();
  double error_norm() const;
  double first_step() const;
  void guess_stage_acceleration(int i, double h, Eigen::VectorXd& a_guess) const;

  SecondOrderProblem& problem_;
  EsdirkSettings settings_;
  Index n_;
  // The table: A (s x s, lower triangular), b (= last row of A), c, d (embedded), gamma = A(i, i) for i > 0.
  Eigen::MatrixXd A_;
  Eigen::VectorXd b_, c_, d_;
  double gamma_ = 0.0;
  int stages_ = 0, order_ = 0, embedded_order_ = 0;

  Eigen::VectorXd atol_q_, atol_v_, newton_scale_;
  std::unique_ptr<NewtonSolver> newton_;
  std::unique_ptr<StageSystem> stage_system_;
  double jacobian_h_gamma_ = 0.0;  // h gamma of the kept iteration matrix (0: none)

  bool initialised_ = false;
  double t_ = 0.0, h_next_ = 0.0;
  Eigen::VectorXd q_, v_, a_;
  Eigen::VectorXd previous_a_;  // a at the start of the last accepted step (previous_t_), for the stage guesses
  double previous_t_ = 0.0;
  bool previous_known_ = false;
  std::vector<Eigen::VectorXd> stage_v_, stage_a_;  // V_i, A_i of the step being taken
  std::string last_failure_;  // why the last stage solve failed (describe_failure)
  Eigen::VectorXd q_end_;  // Q_s of the step being taken
  Eigen::VectorXd q_hat_, v_hat_, error_q_, error_v_;
  SolverStatistics statistics_;
};

}  // namespace floatdyn
