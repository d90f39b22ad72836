// Adaptive variable-order BDF integration of R(t, q, v, a) = 0 with SUNDIALS IDA, as the DAE in y = [q; v]
//
//     F(t, y, y') = [q' - v; R(t, q, v, v')] = 0,
//
// with the analytic Newton matrix dF/dy + c_j dF/dy' = [[c_j I, -I], [R_q, R_v + c_j R_a]] from two
// problem Jacobians, (c_q, c_v, c_a) = (1, 0, 0) and (0, 1, c_j). Its linear systems are solved either
//   full:    as the 2n x 2n SUNMatrix_Sparse with SUNLinSol_KLU, or
//   reduced: through the n x n matrix R_q + c_j R_v + c_j^2 R_a with KLU (ReducedLinearSolver).
// An algebraic row i of R (no a-dependence; a_i appears in no row) makes v_i an algebraic component
// (IDASetId), and IDACalcIC finds consistent v_i and a; without algebraic rows a0 solves
// R(t0, q0, v0, a0) = 0 by Newton unless IdaSettings::calc_ic asks for IDACalcIC.
// advance_to(t) sets IDASetStopTime(t), so outputs are at exact instants and never interpolated across
// an event. The problem's event functions are located by IDA's rootfinding; a handler asking to
// reinitialise restarts IDA (IDAReInit, which restarts the BDF at order 1) from the changed state.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "integrators/problem.hpp"
#include "integrators/reduced_linear_solver.hpp"
#include "integrators/sundials_support.hpp"
#include "integrators/time_integrator.hpp"

namespace floatdyn {

enum class IdaLinearSolver {
  full,     // 2n x 2n SUNMatrix_Sparse, SUNLinSol_KLU
  reduced,  // n x n, ReducedLinearSolver
};

struct IdaSettings {
  double rtol = 1e-6;
  std::vector<double> atol_q{1e-8};  // units of q: one value for every coordinate, or one per coordinate
  std::vector<double> atol_v{1e-8};  // units of v: likewise
  int max_order = 5;                 // BDF order limit 1..5 (orders above 2 are not A-stable)
  double max_step = 0.0;             // s; 0 = no limit
  double initial_step = 0.0;         // s; 0 = IDA's estimate
  long max_num_steps = 100000;       // internal steps per IDASolve call (per output interval or event)
  IdaLinearSolver linear_solver = IdaLinearSolver::reduced;
  int max_nonlinear_iterations = 4;  // Newton iterations per step attempt (IDA's default)
  double nonlinear_convergence = 0.33;  // Newton stops when its error estimate is below this fraction of the
                                        // local error tolerance (IDASetNonlinConvCoef; IDA's default 0.33)
  // IDA re-forms its Jacobian when c_j = alpha_0 / h has changed by more than this fraction since the last one
  // (IDASetDeltaCjLSetup; IDA's default 0.25), in (0, 1). A larger value keeps J over more order and step
  // changes at the price of slower Newton contraction: worth it where a Jacobian costs several residuals.
  double jacobian_cj_change = 0.25;
  bool calc_ic = false;              // IDACalcIC also without algebraic rows (else Newton on R = 0 for a0)
  double acceleration_tolerance = 1e-12;  // Newton on R(t0, q0, v0, a0) = 0: |da_i| <= tol (1 + |a_i|)
  int max_acceleration_iterations = 25;
  // the iteration matrix's solver: automatic (the block tridiagonal LU for a block tridiagonal pattern, one line's) or KLU
  DirectSolverChoice direct_solver = DirectSolverChoice::automatic;

  // Throws std::invalid_argument naming the offending setting; n is the problem's size.
  void validate(Index n) const;
};

class IdaIntegrator final : public TimeIntegrator {
 public:
  // Keeps a reference to problem, which must outlive the integrator. Validates the settings.
  IdaIntegrator(SecondOrderProblem& problem, const IdaSettings& settings);
  ~IdaIntegrator() override;
  IdaIntegrator(const IdaIntegrator&) = delete;
  IdaIntegrator& operator=(const IdaIntegrator&) = delete;

  std::string name() const override { return "IDA"; }
  // Consistent initial values (see above); throws IntegrationError if they cannot be found. May be called
  // again to restart; the statistics keep accumulating.
  void initialise(double t0, const Eigen::VectorXd& q0, const Eigen::VectorXd& v0) override;
  // Integrates to exactly t_out >= time(), handling events on the way; returns early, with stopped() set,
  // at an event whose handler asks to stop (the state is then that at the event, before the handler's
  // changes). Throws IntegrationError when IDA fails (the state is then
  // that of IDA's last successful step), std::invalid_argument for t_out < time().
  void advance_to(double t_out) override;
  double time() const override { return t_; }
  const Eigen::VectorXd& q() const override { return q_; }
  const Eigen::VectorXd& v() const override { return v_; }
  // IDA's v' at time(); R(t, q, v, a) = 0 holds to the Newton tolerance (for algebraic rows: dv_i/dt).
  const Eigen::VectorXd& a() const override { return a_; }
  const SolverStatistics& statistics() const override { return statistics_; }
  const IdaSettings& settings() const { return settings_; }

  // Size of the last internal step (s) and the BDF order IDA will try next; 0 before the first step
  // after a (re)start.
  double last_step() const;
  int current_order() const;
  // An event handler ended the run at time().
  bool stopped() const { return stopped_; }

 private:
  struct Callbacks;

  void create(double t0);
  void start(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v);
  bool uses_calc_ic() const;
  bool handle_roots(double t_event);
  void copy_state();
  void add_finished_segment();
  void refresh_statistics();

  int residual(double t, N_Vector yy, N_Vector yp, N_Vector rr);
  int jacobian(double t, double c_j, N_Vector yy, N_Vector yp, SUNMatrix J);
  int events(double t, N_Vector yy, N_Vector yp, double* g);
  void load(N_Vector yy, N_Vector yp);
  void fill_full_matrix(SUNMatrix J, double c_j) const;

  SecondOrderProblem& problem_;
  IdaSettings settings_;
  Index n_;
  std::vector<bool> algebraic_;
  bool has_algebraic_rows_ = false;
  int num_events_ = 0;
  sundials::Diagnostics diagnostics_;

  // SUNDIALS objects, in the order they must be freed in reverse.
  sundials::Context context_;
  sundials::Vector y_, yp_, id_, atol_;
  sundials::Matrix full_matrix_;
  std::unique_ptr<sundials::CountingLinearSolver> full_solver_;
  std::unique_ptr<ReducedLinearSolver> reduced_;
  sundials::IdaMemory ida_;

  // The 2n x 2n CSC structure of the full Newton matrix (IDA zeroes the matrix, index arrays included,
  // before each Jacobian call) and the two n x n blocks of the full mode.
  std::vector<Index> full_column_start_, full_row_index_;
  SparseMatrix dR_dq_, dR_dv_;

  sundials::AccelerationSolver accelerations_;

  bool initialised_ = false;
  bool created_ = false;
  bool stopped_ = false;
  double t_ = 0.0;
  Eigen::VectorXd q_, v_, a_;
  Eigen::VectorXd q_work_, v_work_, a_work_, r_work_, g_work_;

  SolverStatistics statistics_;
  SolverStatistics work_;      // our own counts: problem evaluations, acceleration solves
  SolverStatistics finished_;  // IDA's counters from before the last IDAReInit (which resets them)
};

}  // namespace floatdyn
