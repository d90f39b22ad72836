#include "integrators/block_tridiagonal_solver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>

#include <Eigen/LU>

namespace floatdyn {

namespace {

// Which of the three block diagonals holds entry (row, col), for blocks of b: -1 sub, 0 main, +1 super, or 2
// for none (outside the block tridiagonal band).
int block_diagonal(Index row, Index col, int b) {
  const Index offset = col / b - row / b;
  return offset >= -1 && offset <= 1 ? static_cast<int>(offset) : 2;
}

bool is_block_tridiagonal(const SparsePattern& pattern, int b) {
  const auto& start = pattern.column_start();
  const auto& rows = pattern.row_index();
  for (Index col = 0; col < pattern.size(); ++col)
    for (Index k = start[static_cast<size_t>(col)]; k < start[static_cast<size_t>(col) + 1]; ++k)
      if (block_diagonal(rows[static_cast<size_t>(k)], col, b) == 2) return false;
  return true;
}

// |M|_1, the largest column sum of |M_ij|.
template <class Matrix>
double one_norm(const Matrix& m) {
  return m.cwiseAbs().colwise().sum().maxCoeff();
}

// f(std::integral_constant<int, B>{}) for the block size b in 1..6: the kernels are compiled per block size.
template <class F>
auto with_block_size(int b, F&& f) {
  switch (b) {
    case 1: return f(std::integral_constant<int, 1>{});
    case 2: return f(std::integral_constant<int, 2>{});
    case 3: return f(std::integral_constant<int, 3>{});
    case 4: return f(std::integral_constant<int, 4>{});
    case 5: return f(std::integral_constant<int, 5>{});
    default: return f(std::integral_constant<int, 6>{});
  }
}

}  // namespace

int BlockTridiagonalSolver::block_size_of(const SparsePattern& pattern) {
  const Index n = pattern.size();
  for (int b = 1; b <= max_block_size; ++b)
    if (n >= 3 * b && n % b == 0 && is_block_tridiagonal(pattern, b)) return b;
  return 0;
}

BlockTridiagonalSolver::BlockTridiagonalSolver(const SparsePattern& pattern, int block_size)
    : n_(pattern.size()), block_size_(block_size) {
  if (block_size < 1 || block_size > max_block_size || n_ <= 0 || n_ % block_size != 0 ||
      !is_block_tridiagonal(pattern, block_size))
    throw std::invalid_argument("BlockTridiagonalSolver: the pattern (n = " + std::to_string(n_) +
                                ") is not block tridiagonal for blocks of " + std::to_string(block_size));
  blocks_ = n_ / block_size;
  const size_t entries = static_cast<size_t>(blocks_ * block_size * block_size);
  diagonal_.assign(entries, 0.0);
  lower_.assign(entries, 0.0);
  upper_.assign(entries, 0.0);
}

bool BlockTridiagonalSolver::factor(const SparseMatrix& A) {
  factored_ = false;
  if (A.rows() != n_ || A.cols() != n_ || !A.isCompressed())
    throw std::invalid_argument("BlockTridiagonalSolver: the matrix is not the compressed n x n of its pattern");
  std::fill(diagonal_.begin(), diagonal_.end(), 0.0);
  std::fill(lower_.begin(), lower_.end(), 0.0);
  std::fill(upper_.begin(), upper_.end(), 0.0);
  const int b = block_size_;
  for (Index col = 0; col < n_; ++col)
    for (SparseMatrix::InnerIterator it(A, col); it; ++it) {
      const Index row = it.row();
      const size_t at = static_cast<size_t>((row / b) * b * b + (col % b) * b + row % b);  // in block row row / b
      switch (block_diagonal(row, col, b)) {
        case 0: diagonal_[at] = it.value(); break;
        case 1: upper_[at] = it.value(); break;
        case -1: lower_[at] = it.value(); break;
        default: throw std::invalid_argument("BlockTridiagonalSolver: an entry outside the block tridiagonal band");
      }
    }
  factored_ = with_block_size(b, [this](auto size) { return factor_blocks<decltype(size)::value>(); });
  return factored_;
}

template <int B>
bool BlockTridiagonalSolver::factor_blocks() {
  using Block = Eigen::Matrix<double, B, B>;
  constexpr Index size = B * B;
  smallest_rcond_ = std::numeric_limits<double>::infinity();
  for (Index k = 0; k < blocks_; ++k) {
    Eigen::Map<Block> diagonal(diagonal_.data() + k * size);
    if (k > 0)  // D'_k = D_k - L_k X_{k-1}
      diagonal.noalias() -= Eigen::Map<const Block>(lower_.data() + k * size) *
                            Eigen::Map<const Block>(upper_.data() + (k - 1) * size);
    const Block pivot = diagonal;
    Block inverse;
    if constexpr (B <= 4)
      inverse = pivot.inverse();  // cofactors: an exactly singular block gives non-finite entries
    else
      inverse = pivot.partialPivLu().inverse();
    if (!inverse.allFinite()) {
      smallest_rcond_ = 0.0;
      return false;
    }
    const double rcond = 1.0 / (one_norm(pivot) * one_norm(inverse));
    smallest_rcond_ = std::min(smallest_rcond_, rcond);
    if (!(rcond >= min_pivot_rcond)) return false;
    diagonal = inverse;
    if (k + 1 < blocks_) {  // X_k = D'_k^-1 U_k
      Eigen::Map<Block> upper(upper_.data() + k * size);
      const Block x = inverse * upper;
      upper = x;
    }
  }
  return true;
}

void BlockTridiagonalSolver::solve(Eigen::VectorXd& b) const {
  if (!factored_) throw std::logic_error("BlockTridiagonalSolver: solve without a factorisation");
  if (b.size() != n_) throw std::invalid_argument("BlockTridiagonalSolver: the right-hand side has the wrong size");
  with_block_size(block_size_, [this, &b](auto size) { solve_blocks<decltype(size)::value>(b.data()); });
}

template <int B>
void BlockTridiagonalSolver::solve_blocks(double* b) const {
  using Block = Eigen::Matrix<double, B, B>;
  using Vector = Eigen::Matrix<double, B, 1>;
  constexpr Index size = B * B;
  for (Index k = 0; k < blocks_; ++k) {  // y_k = D'_k^-1 (b_k - L_k y_{k-1})
    Eigen::Map<Vector> y(b + k * B);
    if (k > 0) y.noalias() -= Eigen::Map<const Block>(lower_.data() + k * size) * Eigen::Map<const Vector>(b + (k - 1) * B);
    const Vector rhs = y;
    y.noalias() = Eigen::Map<const Block>(diagonal_.data() + k * size) * rhs;
  }
  for (Index k = blocks_ - 2; k >= 0; --k)  // x_k = y_k - X_k x_{k+1}
    Eigen::Map<Vector>(b + k * B).noalias() -=
        Eigen::Map<const Block>(upper_.data() + k * size) * Eigen::Map<const Vector>(b + (k + 1) * B);
}

}  // namespace floatdyn
