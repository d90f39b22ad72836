// Direct solve of A x = b for a matrix whose pattern is block tridiagonal: with square blocks of B rows and
// columns, A(i, j) can be nonzero only where |i / B - j / B| <= 1. One line's iteration matrix is such a matrix
// (its nodes' coordinates in order along the line, B = 3), and KLU's general sparse solves spent about a third
// of a one-line run (issue 11: 32 % of ESDIRK on 200 elements, perf).
//
// Block LU without pivoting between block rows (the block Thomas algorithm, Golub & Van Loan, Matrix
// Computations, 4th ed., §4.5.1), with L_k, D_k, U_k the sub-, main- and super-diagonal blocks of block row k:
//     D'_0 = D_0,   D'_k = D_k - L_k X_{k-1},   X_k = D'_k^-1 U_k
//     forward  y_0 = D'_0^-1 b_0,   y_k = D'_k^-1 (b_k - L_k y_{k-1})
//     back     x_m-1 = y_m-1,       x_k = y_k - X_k x_{k+1}
// (each D'_k inverted in full: 3 B^2 multiply-adds a block row per solve, against ~2 nnz(L + U) indexed ones
// for KLU). It is stable when A is block diagonally dominant (ibid., Theorem 4.5.1), as an iteration matrix
// M / (h gamma) + C + h gamma K is at moderate steps; it is not in general, so factor() checks each pivot
// block's reciprocal condition number 1 / (|D'_k|_1 |D'_k^-1|_1) and refuses the matrix when one falls below
// min_pivot_rcond: the caller then uses a pivoting solver (DirectSolver falls back to KLU).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "integrators/sparse_pattern.hpp"

namespace floatdyn {

class BlockTridiagonalSolver {
 public:
  static constexpr int max_block_size = 6;
  static constexpr double min_pivot_rcond = 1e-10;

  // The smallest B in 1..max_block_size that divides n into at least three blocks for which the pattern is block
  // tridiagonal, or 0 if there is none (with one or two blocks every pattern is, and the solve is a dense LU
  // without row exchanges between blocks: KLU's is better there).
  static int block_size_of(const SparsePattern& pattern);

  // For matrices of this pattern, which must be block tridiagonal for block_size (std::invalid_argument if not).
  BlockTridiagonalSolver(const SparsePattern& pattern, int block_size);

  int block_size() const { return block_size_; }
  Index size() const { return n_; }

  // Factorises A (the pattern's structure, compressed). False, and left unfactored, when a pivot block is
  // singular or its reciprocal condition number is below min_pivot_rcond, or A is not finite.
  bool factor(const SparseMatrix& A);
  // b <- A^-1 b with the last factorisation; std::logic_error if there is none.
  void solve(Eigen::VectorXd& b) const;
  bool factored() const { return factored_; }
  // The smallest pivot block reciprocal condition number of the last factor() call.
  double smallest_pivot_rcond() const { return smallest_rcond_; }

 private:
  template <int B>
  bool factor_blocks();
  template <int B>
  void solve_blocks(double* b) const;

  Index n_ = 0;
  int block_size_ = 0;
  Index blocks_ = 0;
  // Column-major B x B blocks, block k at k B^2: the matrix's D_k, L_k (k >= 1), U_k (k < m - 1) as read, then
  // D'_k^-1 in place of D_k and X_k in place of U_k.
  std::vector<double> diagonal_, lower_, upper_;
  bool factored_ = false;
  double smallest_rcond_ = 0.0;
};

}  // namespace floatdyn
