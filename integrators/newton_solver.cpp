#include "integrators/newton_solver.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace floatdyn {

namespace {

// The carried rate's guards (rate_test, newton_solver.hpp): the first correction may at most double from the
// previous solve's, and a rate below the floor reuse.rate_floor (a J exact to rounding, as for a linear problem)
// counts as the floor, so that with the default 0.01 one correction ends a solve only when it is at most 99
// tolerance units.
constexpr double carried_growth_limit = 2.0;

std::string format_number(const char* format, double value) {
  char text[64];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

// ", worst platform.heave (R = 3.1e+05)"
std::string worst_entry(const NewtonReport& report, const NonlinearSystem& system,
                        const char* lead = ", worst ") {
  if (report.worst < 0) return {};
  return lead + system.coordinate_name(report.worst) + " (R = " + format_number("%.3g", report.worst_residual) +
         ")";
}

}  // namespace

void validate(const NewtonSettings& settings) {
  if (!(settings.tolerance > 0.0) || !std::isfinite(settings.tolerance))
    throw std::invalid_argument("NewtonSettings: tolerance must be positive and finite");
  if (settings.max_iterations < 1) throw std::invalid_argument("NewtonSettings: max_iterations must be at least 1");
  if (settings.jacobian_update_interval < 1)
    throw std::invalid_argument("NewtonSettings: jacobian_update_interval must be at least 1");
  if (!(settings.reuse.max_rate > 0.0 && settings.reuse.max_rate <= 0.5))
    throw std::invalid_argument("NewtonSettings: reuse.max_rate must be in (0, 1/2]");
  if (settings.reuse.max_age < 1) throw std::invalid_argument("NewtonSettings: reuse.max_age must be at least 1");
  if (!(settings.reuse.rate_floor > 0.0 && settings.reuse.rate_floor <= 0.5))
    throw std::invalid_argument("NewtonSettings: reuse.rate_floor must be in (0, 1/2]");
}

NewtonSolver::NewtonSolver(const SparsePattern& pattern, const NewtonSettings& settings)
    : settings_(settings),
      J_(pattern.make_matrix()),
      linear_solver_(pattern, settings.direct_solver),
      r_(Eigen::VectorXd::Zero(pattern.size())),
      dx_(Eigen::VectorXd::Zero(pattern.size())) {
  validate(settings_);
}

bool NewtonSolver::jacobian_due() const {
  return !jacobian_current_ || iterations_since_jacobian_ >= settings_.jacobian_update_interval;
}

bool NewtonSolver::evaluate_residual(NonlinearSystem& system, SolverStatistics& statistics,
                                     NewtonReport& report, bool with_jacobian) {
  if (with_jacobian) {
    std::fill(J_.valuePtr(), J_.valuePtr() + J_.nonZeros(), 0.0);
    ++statistics.jacobian_evaluations;
  }
  const Status status = with_jacobian ? system.residual_and_jacobian(r_, J_) : system.residual(r_);
  ++statistics.residual_evaluations;
  if (status != Status::ok) {
    report.outcome = status == Status::recoverable ? NewtonOutcome::recoverable : NewtonOutcome::fatal;
    report.detail = system.last_error();
    return false;
  }
  report.residual_norm = 0.0;
  for (Index i = 0; i < r_.size(); ++i) {
    if (!std::isfinite(r_[i])) {
      report.outcome = NewtonOutcome::non_finite_residual;
      report.residual_norm = std::abs(r_[i]);
      report.worst = i;
      report.worst_residual = r_[i];
      return false;
    }
    if (std::abs(r_[i]) > report.residual_norm || report.worst < 0) {
      report.residual_norm = std::abs(r_[i]);
      report.worst = i;
      report.worst_residual = r_[i];
    }
  }
  return true;
}

bool NewtonSolver::factorise_jacobian(NonlinearSystem& system, SolverStatistics& statistics, NewtonReport& report) {
  for (Index column = 0; column < J_.outerSize(); ++column)
    for (SparseMatrix::InnerIterator it(J_, column); it; ++it)
      if (!std::isfinite(it.value())) {
        report.outcome = NewtonOutcome::non_finite_jacobian;
        report.worst = column;
        report.detail = "dR(" + system.coordinate_name(it.row()) + ")/d(" + system.coordinate_name(column) +
                        ") = " + format_number("%g", it.value());
        return false;
      }
  const long before = linear_solver_.numeric_factorizations();
  try {
    linear_solver_.factor(J_);
  } catch (const SingularMatrixError& e) {
    statistics.factorizations += linear_solver_.numeric_factorizations() - before + 1;  // + the failed attempt
    report.outcome = NewtonOutcome::singular_matrix;
    report.detail = e.what();
    if (e.column() >= 0) report.detail += ", which is " + system.coordinate_name(e.column());
    return false;
  }
  statistics.factorizations += linear_solver_.numeric_factorizations() - before;
  jacobian_current_ = true;
  jacobian_from_this_solve_ = true;
  iterations_since_jacobian_ = 0;
  solves_with_jacobian_ = 0;
  kept_rate_ = -1.0;
  return true;
}

double NewtonSolver::weighted_norm(const Eigen::VectorXd& x) const {
  if (dx_.size() == 0) return 0.0;
  const auto ratio = dx_.array().abs() / (1.0 + x.array().abs());
  if (settings_.norm == NewtonNorm::rms) return std::sqrt(ratio.square().mean()) / settings_.tolerance;
  return ratio.maxCoeff() / settings_.tolerance;
}

NewtonSolver::Verdict NewtonSolver::plain_test(double norm) {
  return norm <= 1.0 ? Verdict::converged : Verdict::iterate;
}

NewtonSolver::Verdict NewtonSolver::rate_test(int k, double norm, double previous_norm, NewtonReport& report) {
  if (k == 1) {
    // The carried rate describes the kept J only while the problem has not changed under it: a first
    // correction more than twice the previous solve's (a contact made, a line gone slack) says it may have.
    const bool carried = settings_.reuse.carry_rate && kept_rate_ >= 0.0 && !jacobian_from_this_solve_ &&
                         norm <= carried_growth_limit * previous_first_norm_;
    previous_first_norm_ = norm;
    const double rho = std::max(kept_rate_, settings_.reuse.rate_floor);
    return carried && rho / (1.0 - rho) * norm <= 1.0 ? Verdict::converged : plain_test(norm);
  }
  const double rho = norm / previous_norm;  // previous_norm > 0: a zero correction has converged
  if (!jacobian_from_this_solve_ && rho < 1.0) kept_rate_ = std::max(kept_rate_, rho);
  if (rho < 1.0 && rho / (1.0 - rho) * norm <= 1.0) return Verdict::converged;
  if (rho >= 1.0 && !jacobian_from_this_solve_) {
    report.detail = "the corrections grew (rate " + format_number("%.3g", rho) +
                    ") with an iteration matrix kept from an earlier step";
    return Verdict::diverged;
  }
  if (rho > settings_.reuse.max_rate) jacobian_current_ = false;
  return Verdict::iterate;
}

bool NewtonSolver::iterate(NonlinearSystem& system, SolverStatistics& statistics, NewtonReport& report) {
  ++statistics.newton_iterations;
  const bool fresh = jacobian_due();
  if (!evaluate_residual(system, statistics, report, fresh)) return false;
  if (fresh && !factorise_jacobian(system, statistics, report)) return false;
  dx_ = -r_;
  linear_solver_.solve(dx_);
  ++statistics.linear_solves;
  ++iterations_since_jacobian_;
  if (!dx_.allFinite()) {
    report.outcome = NewtonOutcome::non_finite_correction;
    return false;
  }
  system.correct(dx_);
  return true;
}

NewtonReport NewtonSolver::solve(NonlinearSystem& system, SolverStatistics& statistics) {
  NewtonReport report;
  const bool reuse = settings_.reuse.enabled;
  if (reuse && solves_with_jacobian_ >= settings_.reuse.max_age) jacobian_current_ = false;
  report.jacobian_reused = !jacobian_due();
  jacobian_from_this_solve_ = false;
  report.outcome = NewtonOutcome::not_converged;
  double previous_norm = 0.0;
  for (int k = 1; k <= settings_.max_iterations; ++k) {
    report.iterations = k;
    if (!iterate(system, statistics, report)) break;
    const double norm = weighted_norm(system.unknowns());
    const Verdict verdict = reuse ? rate_test(k, norm, previous_norm, report) : plain_test(norm);
    if (verdict == Verdict::converged) {
      report.outcome = NewtonOutcome::converged;
      ++solves_with_jacobian_;
      return report;
    }
    if (verdict == Verdict::diverged) break;
    previous_norm = norm;
  }
  ++statistics.newton_failures;
  jacobian_current_ = false;
  return report;
}

NewtonReport solve_newton(NonlinearSystem& system, const SparsePattern& pattern, const NewtonSettings& settings,
                          SolverStatistics* statistics) {
  SolverStatistics local;
  NewtonSolver solver(pattern, settings);
  return solver.solve(system, statistics ? *statistics : local);
}

std::string describe_failure(const NewtonReport& report, const NonlinearSystem& system,
                             const std::string& where) {
  const std::string norm = "|R| = " + format_number("%.3g", report.residual_norm);
  const std::string iteration = std::to_string(report.iterations);
  std::string text;
  switch (report.outcome) {
    case NewtonOutcome::converged:
      text = "Newton converged " + where + " after " + iteration + " iterations";
      break;
    case NewtonOutcome::not_converged:
      text = "Newton did not converge " + where + " after " + iteration + " iterations: " + norm +
             worst_entry(report, system);
      break;
    case NewtonOutcome::non_finite_residual:
      text = "the residual is not finite " + where + " (Newton iteration " + iteration + ")" +
             worst_entry(report, system, " in ");
      break;
    case NewtonOutcome::non_finite_jacobian:
      text = "the Jacobian is not finite " + where;
      break;
    case NewtonOutcome::non_finite_correction:
      text = "the Newton correction is not finite " + where + " (iteration " + iteration + "): " + norm +
             worst_entry(report, system);
      break;
    case NewtonOutcome::singular_matrix:
      text = "the iteration matrix is singular " + where;
      break;
    case NewtonOutcome::recoverable:
      text = "the problem could not be evaluated " + where + " (recoverable failure)";
      break;
    case NewtonOutcome::fatal:
      text = "the problem failed " + where;
      break;
  }
  if (!report.detail.empty()) text += ": " + report.detail;
  return text;
}

}  // namespace floatdyn
