// Adaptive variable-order BDF integration of R(t, q, v, a) = 0 with SUNDIALS CVODE, as the ODE in
// y = [q; v]
//
//     y' = f(t, y) = [v; a(t, q, v)],   R(t, q, v, a(t, q, v)) = 0,
//
// where each right-hand side solves R = 0 for a by Newton with M = dR/da (AccelerationSolver, starting
// from the last a). CVODE's Newton matrix I - gamma df/dy, with df/dy = [[0, I], [-M^-1 R_q, -M^-1 R_v]],
// is solved through the n x n matrix M + gamma R_v + gamma^2 R_q (ReducedLinearSolver); R_q, R_v and M
// are evaluated when CVODE asks for a fresh Jacobian and recombined when only gamma changed.
// CVODE cannot take algebraic rows (M would be singular): use IdaIntegrator for those.
// Outputs are at exact instants (CVodeSetStopTime); events are located by CVODE's rootfinding, and a
// handler asking to reinitialise restarts CVODE (CVodeReInit, order 1) from the changed state.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "integrators/acceleration_predictor.hpp"
#include "integrators/problem.hpp"
#include "integrators/reduced_linear_solver.hpp"
#include "integrators/sundials_support.hpp"
#include "integrators/time_integrator.hpp"

namespace floatdyn {

struct CvodeSettings {
  double rtol = 1e-6;
  std::vector<double> atol_q{1e-8};  // units of q: one value for every coordinate, or one per coordinate
  std::vector<double> atol_v{1e-8};  // units of v: likewise
  int max_order = 5;                 // BDF order limit 1..5 (orders above 2 are not A-stable)
  double max_step = 0.0;             // s; 0 = no limit
  double initial_step = 0.0;         // s; 0 = CVODE's estimate
  long max_num_steps = 100000;       // internal steps per CVode call (per output interval or event)
  int max_nonlinear_iterations = 3;  // Newton iterations per step attempt (CVODE's default)
  double nonlinear_convergence = 0.1;  // Newton stops when its error estimate is below this fraction of the
                                       // local error tolerance (CVodeSetNonlinConvCoef; CVODE's default 0.1)
  double acceleration_tolerance = 1e-10;  // Newton on R(t, q, v, a) = 0: |da_i| <= tol (1 + |a_i|); tighter
                                          // stalls on rounding for lines of hundreds of nodes
  int max_acceleration_iterations = 10;
  // The right-hand sides' Newton on R = 0 for a carries the kept M's measured contraction rate from solve to
  // solve and ends after one correction when it is small enough (sundials_support.cpp, AccelerationSolver);
  // false: every right-hand side checks its correction with a second residual.
  bool carry_acceleration_rate = true;
  // A right-hand side at a time not seen before starts its Newton for a from the accelerations of the last
  // distinct times extrapolated to it (AccelerationPredictor, order chosen by how it would have done) instead
  // of the last right-hand side's a; false: from the last a.
  bool extrapolate_acceleration_guess = true;
  // the iteration matrix's solver: automatic (the block tridiagonal LU for a block tridiagonal pattern, one line's) or KLU
  DirectSolverChoice direct_solver = DirectSolverChoice::automatic;

  // Throws std::invalid_argument naming the offending setting; n is the problem's size.
  void validate(Index n) const;
};

class CvodeIntegrator final : public TimeIntegrator {
 public:
  // Keeps a reference to problem, which must outlive the integrator. Validates the settings; throws
  // std::invalid_argument for a problem with algebraic rows.
  CvodeIntegrator(SecondOrderProblem& problem, const CvodeSettings& settings);
  ~CvodeIntegrator() override;
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  std::string name() const override { return "CVODE"; }
  // Solves R(t0, q0, v0, a0) = 0 for a0 (throws IntegrationError if that fails) and (re)starts CVODE.
  void initialise(double t0, const Eigen::VectorXd& q0, const Eigen::VectorXd& v0) override;
  // Integrates to exactly t_out >= time(), handling events on the way; returns early, with stopped() set,
  // at an event whose handler asks to stop (the state is then that at the event, before the handler's
  // changes). Throws IntegrationError when CVODE fails (the state is then
  // that of CVODE's last successful step), std::invalid_argument for t_out < time().
  void advance_to(double t_out) override;
  double time() const override { return t_; }
  const Eigen::VectorXd& q() const override { return q_; }
  const Eigen::VectorXd& v() const override { return v_; }
  // a(time(), q, v) from R = 0.
  const Eigen::VectorXd& a() const override { return a_; }
  const SolverStatistics& statistics() const override { return statistics_; }
  const CvodeSettings& settings() const { return settings_; }

  // Size of the last internal step (s) and the BDF order CVODE will try next; 0 before the first step
  // after a (re)start.
  double last_step() const;
  int current_order() const;
  // An event handler ended the run at time().
  bool stopped() const { return stopped_; }

 private:
  struct Callbacks;

  void create(double t0);
  void start(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v);
  bool handle_roots(double t_event);
  void copy_state(double t);
  void add_finished_segment();
  void refresh_statistics();

  void guess_accelerations(double t);
  int solve_accelerations(double t, N_Vector y);
  int right_hand_side(double t, N_Vector y, N_Vector ydot);
  int linear_system(double t, N_Vector y, N_Vector fy, bool jacobian_ok, int* jacobian_current, double gamma);
  int events(double t, N_Vector y, double* g);

  SecondOrderProblem& problem_;
  CvodeSettings settings_;
  Index n_;
  int num_events_ = 0;
  sundials::Diagnostics diagnostics_;

  // SUNDIALS objects, in the order they must be freed in reverse.
  sundials::Context context_;
  sundials::Vector y_, atol_;
  std::unique_ptr<ReducedLinearSolver> reduced_;
  sundials::CvodeMemory cvode_;

  sundials::AccelerationSolver accelerations_;
  bool blocks_current_ = false;  // the blocks R_q, R_v, M of reduced_ belong to the current run

  bool initialised_ = false;
  bool created_ = false;
  bool stopped_ = false;
  double t_ = 0.0;
  Eigen::VectorXd q_, v_, a_;
  Eigen::VectorXd q_work_, v_work_, a_work_, a_guess_, g_work_;
  // The guess's history: a_guess_ is a(guess_t_) (q there: q_guess_), the newest time a right-hand side was
  // evaluated at; previous_a_ is a(previous_t_) at the distinct time before it.
  AccelerationPredictor guess_predictor_;
  bool guess_known_ = false, previous_known_ = false;
  double guess_t_ = 0.0, previous_t_ = 0.0;
  Eigen::VectorXd q_guess_, previous_a_;

  SolverStatistics statistics_;
  SolverStatistics work_;      // our own counts: problem evaluations, acceleration solves
  SolverStatistics finished_;  // CVODE's counters from before the last CVodeReInit (which resets them)
};

}  // namespace floatdyn
