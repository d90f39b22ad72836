#include "src/system/static_equilibrium.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "integrators/klu_solver.hpp"

namespace floatdyn {

namespace {

struct Evaluation {
  Eigen::VectorXd r;
  bool ok = false;
};

// R(t, q, 0, 0), with the rows of held coordinates set to zero (they are satisfied by construction).
Evaluation evaluate(SecondOrderProblem& p, double t, const Eigen::VectorXd& q, int held) {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(q.size());
  Evaluation e;
  e.r.resize(q.size());
  e.ok = p.residual(t, q, zero, zero, e.r) == Status::ok && e.r.allFinite();
  e.r.head(held).setZero();
  return e;
}

// Rows of held coordinates become identity rows, so Newton leaves those coordinates where they are.
void hold_rows(SparseMatrix& J, int held) {
  for (Eigen::Index k = 0; k < J.outerSize(); ++k)
    for (SparseMatrix::InnerIterator it(J, k); it; ++it)
      if (it.row() < held) it.valueRef() = it.row() == it.col() ? 1.0 : 0.0;
}

[[noreturn]] void fail(SecondOrderProblem& p, const std::string& why, int iterations, const Eigen::VectorXd& r) {
  std::ostringstream out;
  out << "static equilibrium: " << why << " after " << iterations << " iterations";
  if (r.size() > 0 && r.allFinite()) {
    Eigen::Index worst = 0;
    const double norm = r.cwiseAbs().maxCoeff(&worst);
    out << ": |R| = " << norm << ", worst " << p.coordinate_name(static_cast<int>(worst));
  }
  if (!p.last_error().empty()) out << " (" << p.last_error() << ")";
  throw std::runtime_error(out.str());
}

}  // namespace

StaticResult solve_static_equilibrium(SecondOrderProblem& problem, const Eigen::VectorXd& q_guess,
                                      const StaticSettings& settings) {
  const Eigen::Index n = problem.size();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  StaticResult result;
  result.q = q_guess;
  KluSolver solver(problem.pattern());
  SparseMatrix J = problem.pattern().make_matrix();

  const int held = settings.held_leading;
  Evaluation current = evaluate(problem, settings.time, result.q, held);
  if (!current.ok) fail(problem, "the residual cannot be evaluated at the initial guess", 0, current.r);
  // Row scales from the first Jacobian's diagonal keep force and moment rows comparable in the line search.
  Eigen::VectorXd row_scale = Eigen::VectorXd::Ones(n);
  for (int it = 1; it <= settings.max_iterations; ++it) {
    std::fill(J.valuePtr(), J.valuePtr() + J.nonZeros(), 0.0);
    if (problem.jacobian(settings.time, result.q, zero, zero, 1.0, 0.0, 0.0, J) != Status::ok)
      fail(problem, "the Jacobian cannot be evaluated", it, current.r);
    hold_rows(J, held);
    if (it == 1)
      for (Eigen::Index i = 0; i < n; ++i) row_scale[i] = 1.0 / std::max(std::abs(J.coeff(i, i)), 1e-300);
    try {
      solver.factor(J);
    } catch (const std::exception& e) {
      fail(problem, std::string("singular stiffness matrix (is a coordinate unrestrained?): ") + e.what(), it,
           current.r);
    }
    Eigen::VectorXd step = -current.r;
    solver.solve(step);
    const double largest = step.cwiseAbs().maxCoeff();
    if (largest > settings.max_step) step *= settings.max_step / largest;

    // Backtracking: halve the step until the scaled residual decreases.
    const double norm0 = current.r.cwiseProduct(row_scale).norm();
    double lambda = 1.0;
    Evaluation trial;
    for (int k = 0; k < 30; ++k, lambda *= 0.5) {
      trial = evaluate(problem, settings.time, result.q + lambda * step, held);
      if (trial.ok && trial.r.cwiseProduct(row_scale).norm() <= (1.0 - 1e-4 * lambda) * norm0) break;
    }
    if (!trial.ok) fail(problem, "the line search left the model's domain", it, current.r);
    result.q += lambda * step;
    current = trial;
    result.iterations = it;
    bool converged = true;
    for (Eigen::Index i = 0; i < n; ++i)
      if (std::abs(lambda * step[i]) > settings.tolerance * (1.0 + std::abs(result.q[i]))) converged = false;
    if (converged) {
      Eigen::Index worst = 0;
      result.residual_norm = current.r.cwiseAbs().maxCoeff(&worst);
      result.worst_coordinate = static_cast<int>(worst);
      return result;
    }
  }
  fail(problem, "Newton did not converge", settings.max_iterations, current.r);
}

}  // namespace floatdyn
