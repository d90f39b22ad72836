// Sparse direct solver for the iteration matrix: SuiteSparse KLU (64-bit klu_l_* routines) behind RAII.
//
// The pattern is analysed once (BTF + AMD ordering). The first numeric factorisation uses klu_l_factor
// (with partial pivoting); later ones reuse its pivot sequence with klu_l_refactor, which is much
// cheaper. A refactor keeps pivots that may have become poor for the new values, so its reciprocal
// pivot ratio rcond = min |U_kk| / max |U_kk| (klu_l_rcond) is compared with the one of the last fresh
// factorisation; a large drop, or a zero pivot, falls back to a fresh klu_l_factor.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>

#include <Eigen/Core>

#include "integrators/sparse_pattern.hpp"

namespace floatdyn {

// The matrix has no usable pivot: exactly singular, or numerically so by the rcond estimate.
class SingularMatrixError : public std::runtime_error {
 public:
  SingularMatrixError(const std::string& what, Index column) : std::runtime_error(what), column_(column) {}
  // Column of the original matrix without a pivot, or -1 when only the rcond estimate shows it.
  Index column() const { return column_; }

 private:
  Index column_;
};

struct KluOptions {
  // A refactor is rejected (and a fresh factorisation made) when its rcond falls below this fraction
  // of the rcond of the last fresh factorisation.
  double refactor_rcond_drop = 1e-3;
  // A fresh factorisation with rcond below this is reported as numerically singular.
  double singular_rcond = 1e-15;
};

class KluSolver {
 public:
  // Analyses the pattern (symbolic factorisation); throws std::invalid_argument for an empty pattern.
  explicit KluSolver(const SparsePattern& pattern, KluOptions options = {});
  ~KluSolver();
  KluSolver(const KluSolver&) = delete;
  KluSolver& operator=(const KluSolver&) = delete;
  KluSolver(KluSolver&&) noexcept;
  KluSolver& operator=(KluSolver&&) noexcept;

  Index size() const;

  // Numeric factorisation of A, which must have exactly the analysed structure (compressed); throws
  // std::invalid_argument if it has not, SingularMatrixError if A is singular (the solver is then
  // left unfactored).
  void factor(const SparseMatrix& A);

  // b <- A^-1 b with the last factorisation; throws std::logic_error if there is none.
  void solve(Eigen::VectorXd& b);

  bool factored() const;
  // rcond of the current factorisation (min |U_kk| / max |U_kk| of the row-scaled matrix).
  double rcond() const;

  // Counters: fresh klu_l_factor calls, accepted klu_l_refactor calls, refactors rejected in favour
  // of a fresh factorisation. Every accepted call of factor() adds one to the first or the second.
  long fresh_factorizations() const;
  long refactorizations() const;
  long refactor_fallbacks() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace floatdyn
