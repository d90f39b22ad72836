// Newton-Raphson on a sparse nonlinear system F(x) = 0 with the iteration matrix factorised by DirectSolver.
//
// Each iteration solves J dx = -F(x) and corrects x <- x + dx. Corrections are measured in the weighted
// max-norm |dx|_w = max_i |dx_i| / (tol (1 + |x_i|)), in which the tolerance is 1.
// J is evaluated afresh every jacobian_update_interval iterations (1 = full Newton); a J may be kept
// from one solve to the next (modified Newton) until invalidate_jacobian() says it no longer applies.
//
// Plain test (reuse off): converged when |dx_k|_w <= 1 and the residual it came from was finite.
// Rate-controlled reuse (reuse.enabled; IDA, CVODE, Hairer & Wanner IV.8): with the contraction rate
// rho_k = |dx_k|_w / |dx_{k-1}|_w the error left after iteration k is about rho_k / (1 - rho_k) |dx_k|_w,
// so the test is rho_k / (1 - rho_k) |dx_k|_w <= 1 (k >= 2). At k = 1, with no rate yet, the test is
// |dx_1|_w <= 1, which is the rate test for any rho <= 1/2 (the rate limit keeps rho there). With
// reuse.carry_rate the rate is carried from solve to solve, as IDA and CVODE carry theirs: at k = 1 the test
// is rho_J / (1 - rho_J) |dx_1|_w <= 1 with rho_J the largest rate measured with the current J in earlier
// solves that kept it (a fresh J's first solve converges quadratically, so its rate says nothing of a kept
// J's; without such a measurement the plain k = 1 test applies), and only while |dx_1|_w is at most twice the
// previous solve's: a first correction that jumps says the problem may have changed under the kept J (a
// contact made, a line gone slack), and its rate with it. A rate below reuse.rate_floor (0.01) counts as the
// floor: a J exact to rounding (a linear problem) says nothing of how it fits once the problem changes. The error it accepts
// is bounded as at k >= 2, so the answer stays within the tolerance of full Newton's while the rate holds;
// what it cannot see is a change of the problem within one step that leaves |dx_1| small (IDA and CVODE
// have their local error test behind it; Newmark has not). J is
// re-formed for the next iteration when rho_k > reuse.max_rate, and at the start of a solve once it has
// served reuse.max_age solves; corrections that grow (rho_k >= 1) with a J kept from an earlier solve end
// the solve as not converged (the caller retries with a fresh J).
#pragma once

#include <string>

#include <Eigen/Core>

#include "integrators/direct_solver.hpp"
#include "integrators/problem.hpp"
#include "integrators/sparse_pattern.hpp"
#include "integrators/time_integrator.hpp"

namespace floatdyn {

// F(x) = 0 as Newton sees it. The system owns its iterate x (and whatever depends on it).
class NonlinearSystem {
 public:
  virtual ~NonlinearSystem() = default;
  // r = F(x) at the current iterate.
  virtual Status residual(Eigen::VectorXd& r) = 0;
  // J = dF/dx at the current iterate; J arrives with the pattern's structure and zero values.
  virtual Status jacobian(SparseMatrix& J) = 0;
  // r = F(x) and J = dF/dx at the current iterate together (J as for jacobian()); a system that computes F on
  // the way to J overrides this to evaluate once. The default calls the two.
  virtual Status residual_and_jacobian(Eigen::VectorXd& r, SparseMatrix& J) {
    if (const Status s = residual(r); s != Status::ok) return s;
    return jacobian(J);
  }
  // x <- x + dx.
  virtual void correct(const Eigen::VectorXd& dx) = 0;
  // The current iterate x, which scales the convergence test.
  virtual const Eigen::VectorXd& unknowns() const = 0;
  virtual std::string coordinate_name(Index i) const { return "x[" + std::to_string(i) + "]"; }
  virtual std::string last_error() const { return {}; }
};

// Modified Newton with the rate-controlled convergence test (see above); off by default.
struct JacobianReuse {
  bool enabled = false;
  double max_rate = 0.2;  // re-form J when rho_k exceeds this; in (0, 1/2]
  int max_age = 20;       // solves one J serves at most (the solve that formed it included)
  bool carry_rate = false;  // the k = 1 test uses the rate measured with the kept J in earlier solves
  double rate_floor = 0.01;  // a carried rate below this counts as this; in (0, 1/2]
};

// How the corrections are measured, each component in units of tolerance (1 + |x_i|): their largest (the
// default), or their root mean square, the norm of IDA's, CVODE's and ARKODE's Newton tests and of their local
// error tests (an integrator whose error test is a WRMS norm stops its Newton in the same norm).
enum class NewtonNorm { max, rms };

struct NewtonSettings {
  double tolerance = 1e-10;          // |dx_i| <= tolerance (1 + |x_i|)
  int max_iterations = 25;
  int jacobian_update_interval = 1;  // evaluate J every this many iterations; 1 = full Newton
  JacobianReuse reuse;
  NewtonNorm norm = NewtonNorm::max;
  DirectSolverChoice direct_solver = DirectSolverChoice::automatic;
};
// Throws std::invalid_argument naming the offending setting.
void validate(const NewtonSettings& settings);

enum class NewtonOutcome {
  converged,
  not_converged,        // max_iterations reached
  non_finite_residual,  // F(x) has a NaN or an infinity
  non_finite_jacobian,  // J has a NaN or an infinity
  non_finite_correction,
  singular_matrix,
  recoverable,          // the system said so (retry with a smaller step)
  fatal,                // the system said so
};

struct NewtonReport {
  NewtonOutcome outcome = NewtonOutcome::not_converged;
  int iterations = 0;
  double residual_norm = 0.0;   // max |F_i| of the last residual evaluated
  Index worst = -1;             // row of the largest (or first non-finite) |F_i|, or J's column at fault
  double worst_residual = 0.0;  // F_worst
  bool jacobian_reused = false; // the first iteration used a J kept from an earlier solve
  std::string detail;           // the linear solver's message or the system's last_error()
  bool converged() const { return outcome == NewtonOutcome::converged; }
};

class NewtonSolver {
 public:
  // Analyses the pattern once; validates the settings.
  NewtonSolver(const SparsePattern& pattern, const NewtonSettings& settings);

  // Iterates on the system from its current iterate. Adds to the counters in statistics
  // (residual/jacobian evaluations, linear solves, factorisations, Newton iterations, failures).
  // Allocates nothing unless it fails.
  NewtonReport solve(NonlinearSystem& system, SolverStatistics& statistics);

  // The kept J no longer matches the system (other coefficients, another system): evaluate it afresh.
  void invalidate_jacobian() { jacobian_current_ = false; }
  const NewtonSettings& settings() const { return settings_; }

 private:
  bool jacobian_due() const;
  // r = F(x), with J as well when with_jacobian (one evaluation: NonlinearSystem::residual_and_jacobian), then
  // F's finiteness; such a J is then checked for finiteness and factorised by factorise_jacobian.
  bool evaluate_residual(NonlinearSystem& system, SolverStatistics& statistics, NewtonReport& report,
                         bool with_jacobian);
  bool factorise_jacobian(NonlinearSystem& system, SolverStatistics& statistics, NewtonReport& report);
  // One correction x <- x - J^-1 F(x); false (with report.outcome set) if it could not be made.
  bool iterate(NonlinearSystem& system, SolverStatistics& statistics, NewtonReport& report);
  // |dx|_w, the correction in units of the tolerance.
  double weighted_norm(const Eigen::VectorXd& x) const;
  // The test after iteration k with |dx_k|_w = norm: plain, or rate-controlled (which may ask for a
  // fresh J or stop the solve).
  enum class Verdict { converged, iterate, diverged };
  static Verdict plain_test(double norm);
  Verdict rate_test(int k, double norm, double previous_norm, NewtonReport& report);

  NewtonSettings settings_;
  SparseMatrix J_;
  DirectSolver linear_solver_;
  Eigen::VectorXd r_;
  Eigen::VectorXd dx_;
  bool jacobian_current_ = false;
  bool jacobian_from_this_solve_ = false;
  int iterations_since_jacobian_ = 0;
  int solves_with_jacobian_ = 0;  // solves that used the current J
  double kept_rate_ = -1.0;       // largest rate measured with the current J while kept (< 0: none yet)
  double previous_first_norm_ = 0.0;  // |dx_1|_w of the previous solve
};

// One Newton solve with a solver of its own (a static equilibrium, say). statistics may be null.
NewtonReport solve_newton(NonlinearSystem& system, const SparsePattern& pattern, const NewtonSettings& settings,
                          SolverStatistics* statistics = nullptr);

// A sentence on why a solve failed, e.g. "Newton did not converge at t = 1.5 s after 25 iterations:
// |R| = 3.2e+05, worst platform.heave (R = 3.1e+05)"; where is inserted after the verb ("at t = 1.5 s").
std::string describe_failure(const NewtonReport& report, const NonlinearSystem& system, const std::string& where);

}  // namespace floatdyn
