// The 2n x 2n Newton systems of IDA and CVODE on y = [q; v], solved through one n x n sparse matrix with
// the problem's pattern, factorised by DirectSolver (KLU analysed once and refactored, or the block LU for a
// block tridiagonal pattern). With R_q, R_v, R_a the partial derivatives of R(t, q, v, a) and the right-hand
// side [r1; r2]:
//
// IDA, F = [q' - v; R(t, q, v, v')], Newton matrix dF/dy + c dF/dy' = [[c I, -I], [R_q, B]], B = R_v + c R_a
// (c = c_j); eliminating dv = c dq - r1:
//     (R_q + c B) dq = r2 + B r1,          R_q + c B = R_q + c R_v + c^2 R_a
// CVODE, y' = [v; a(t, q, v)] with M = R_a, da/dq = -M^-1 R_q, da/dv = -M^-1 R_v, Newton matrix
// I - c df/dy = [[I, -c I], [c M^-1 R_q, I + c M^-1 R_v]] (c = gamma); eliminating dq = r1 + c dv:
//     (M + c R_v + c^2 R_q) dv = M r2 - c R_q r1
//
// It is a SUNDIALS direct linear solver (SUNLinSolSetup factorises the n x n matrix, SUNLinSolSolve does
// the elimination) paired with a SUNMatrix of its own that stands for the 2n x 2n matrix: the
// integrator's Jacobian callback fills the n x n blocks and calls assemble(c). Being matrix-based (not
// SUNLINEARSOLVER_MATRIX_EMBEDDED, for which SUNDIALS 6.4.1 never calls the setup), IDA and CVODE keep
// it across steps as they keep their own matrices, and scale a solution made with a stale coefficient
// by 2 / (1 + c / c_setup) (IDASetLinearSolutionScaling, CVodeSetLinearSolutionScaling): the solve is
// exactly that of the 2n x 2n matrix at the coefficient of the last assemble().
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>

#include "integrators/direct_solver.hpp"
#include "integrators/sparse_pattern.hpp"
#include "integrators/sundials_support.hpp"

namespace floatdyn {

class ReducedLinearSolver {
 public:
  enum class Form {
    ida,    // blocks: 0 = R_q, 1 = R_v + c_j R_a
    cvode,  // blocks: 0 = R_q, 1 = R_v, 2 = R_a (= M)
  };

  // Analyses the pattern; the SUNDIALS objects belong to context, which must outlive this solver.
  ReducedLinearSolver(SUNContext context, const SparsePattern& pattern, Form form,
                      DirectSolverChoice direct_solver = DirectSolverChoice::automatic);
  ~ReducedLinearSolver();
  ReducedLinearSolver(const ReducedLinearSolver&) = delete;
  ReducedLinearSolver& operator=(const ReducedLinearSolver&) = delete;

  // For IDASetLinearSolver(mem, solver(), matrix()) or CVodeSetLinearSolver.
  SUNLinearSolver solver() const { return solver_.get(); }
  SUNMatrix matrix() const { return matrix_.get(); }

  Form form() const { return form_; }
  Index size() const { return n_; }
  int block_count() const { return static_cast<int>(blocks_.size()); }
  // Block k (see Form), with the pattern's structure, for the problem's jacobian to fill.
  SparseMatrix& block(int k);
  // All block values to zero (SUNMatZero on matrix() does the same).
  void zero();
  // The n x n matrix from the blocks for the coefficient c (c_j or gamma), for the next setup and solves.
  void assemble(double c);
  double coefficient() const { return c_; }
  const SparseMatrix& reduced_matrix() const { return K_; }

  // Numeric factorisations (SUNLinSolSetup) and eliminations (SUNLinSolSolve) so far.
  long factorizations() const { return factorizations_; }
  long solves() const { return solves_; }
  // Why the last setup or solve failed (empty if none did).
  const std::string& last_error() const { return last_error_; }

 private:
  struct Callbacks;

  int factorise() noexcept;
  int eliminate(N_Vector x, N_Vector b) noexcept;

  Form form_;
  Index n_;
  std::vector<SparseMatrix> blocks_;
  SparseMatrix K_;
  DirectSolver direct_;  // KLU, or the block tridiagonal LU for a block tridiagonal pattern (direct_solver.hpp)
  double c_ = 0.0;
  Eigen::VectorXd rhs_;  // right-hand side of the n x n solve, then its solution
  Eigen::VectorXd product_;
  long factorizations_ = 0;
  long solves_ = 0;
  std::string last_error_;
  sundials::LinearSolver solver_;
  sundials::Matrix matrix_;
};

}  // namespace floatdyn
