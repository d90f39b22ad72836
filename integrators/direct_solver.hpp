// The iteration matrix's direct solver: the block tridiagonal LU (block_tridiagonal_solver.hpp) when the pattern
// is block tridiagonal (one line, its nodes in order) and the matrix's pivot blocks are well conditioned, KLU
// (klu_solver.hpp, with partial pivoting) otherwise. KLU is analysed only when it is first needed: for a
// block tridiagonal pattern, on the first matrix the block LU refuses.
#pragma once

#include <memory>
#include <optional>

#include <Eigen/Core>

#include "integrators/block_tridiagonal_solver.hpp"
#include "integrators/klu_solver.hpp"
#include "integrators/sparse_pattern.hpp"

namespace floatdyn {

enum class DirectSolverChoice {
  automatic,  // the block tridiagonal LU where the pattern allows it, KLU where it does not or the block LU refuses
  klu,        // KLU always
};

class DirectSolver {
 public:
  // Throws std::invalid_argument for an empty pattern.
  DirectSolver(const SparsePattern& pattern, DirectSolverChoice choice = DirectSolverChoice::automatic);
  ~DirectSolver();
  DirectSolver(DirectSolver&&) noexcept;
  DirectSolver& operator=(DirectSolver&&) noexcept;

  // Factorises A (the pattern's structure, compressed); SingularMatrixError from KLU when A is singular (the
  // solver is then left unfactored), std::invalid_argument for another structure.
  void factor(const SparseMatrix& A);
  // b <- A^-1 b with the last factorisation; std::logic_error if there is none.
  void solve(Eigen::VectorXd& b);
  bool factored() const { return factored_; }

  // Whether the pattern is block tridiagonal (the block LU is tried first), and its block size (0 if not).
  int block_size() const { return block_ ? block_->block_size() : 0; }
  // Numeric factorisations so far: the block LU's, and KLU's (fresh, refactored, and fresh after a rejected
  // refactor), and how many matrices the block LU refused.
  long block_factorizations() const { return block_factorizations_; }
  long klu_factorizations() const;
  long block_refusals() const { return block_refusals_; }
  long numeric_factorizations() const { return block_factorizations_ + klu_factorizations(); }

 private:
  SparsePattern pattern_;
  std::optional<BlockTridiagonalSolver> block_;
  std::unique_ptr<KluSolver> klu_;
  bool factored_ = false;
  bool block_current_ = false;  // the last factorisation is the block LU's
  long block_factorizations_ = 0, block_refusals_ = 0;
};

}  // namespace floatdyn
