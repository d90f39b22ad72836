#include <gtest/gtest.h>

#include <random>
#include <utility>
#include <vector>

#include "integrators/block_tridiagonal_solver.hpp"
#include "integrators/direct_solver.hpp"

namespace floatdyn {
namespace {

// Every entry of the block tridiagonal band of m blocks of b.
SparsePattern band_pattern(Index m, int b) {
  std::vector<std::pair<Index, Index>> entries;
  const Index n = m * b;
  for (Index i = 0; i < n; ++i)
    for (Index j = 0; j < n; ++j)
      if (std::abs(i / b - j / b) <= 1) entries.emplace_back(i, j);
  return SparsePattern(n, entries);
}

// Random values in [-1, 1] on the pattern, each diagonal entry then raised by 1 + its row's sum of |A_ij|: diagonally
// dominant, so block diagonally dominant for every block size.
SparseMatrix random_matrix(const SparsePattern& pattern, unsigned seed) {
  std::mt19937 generator(seed);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  SparseMatrix A = pattern.make_matrix();
  for (Index k = 0; k < A.nonZeros(); ++k) A.valuePtr()[k] = value(generator);
  const Eigen::VectorXd row_sums = A.cwiseAbs() * Eigen::VectorXd::Ones(A.cols());
  for (Index i = 0; i < A.rows(); ++i) add_to_pattern(A, i, i, 1.0 + row_sums[i]);
  return A;
}

// b = A x for a known x by the matrix-vector product, solved, compared with x.
template <class Solver>
void expect_solves(Solver& solver, const SparseMatrix& A, double tolerance) {
  Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(A.rows(), -3.0, 5.0);
  Eigen::VectorXd b = A * x;
  solver.solve(b);
  EXPECT_LT((b - x).cwiseAbs().maxCoeff(), tolerance);
}

TEST(BlockTridiagonalSolver, FindsTheSmallestBlockSizeOfTheBand) {
  EXPECT_EQ(BlockTridiagonalSolver::block_size_of(band_pattern(7, 3)), 3);
  EXPECT_EQ(BlockTridiagonalSolver::block_size_of(band_pattern(9, 1)), 1);
  EXPECT_EQ(BlockTridiagonalSolver::block_size_of(band_pattern(5, 2)), 2);
  EXPECT_EQ(BlockTridiagonalSolver::block_size_of(band_pattern(4, 6)), 6);
  // Fewer than three blocks is no band: a dense 6 x 6 (one rigid body) stays with KLU's pivoting.
  EXPECT_EQ(BlockTridiagonalSolver::block_size_of(SparsePattern::dense(6)), 0);
  // Tridiagonal plus a corner entry (a closed loop): no block size up to 6 holds it.
  std::vector<std::pair<Index, Index>> ring{{0, 29}, {29, 0}};
  for (Index i = 0; i + 1 < 30; ++i) ring.insert(ring.end(), {{i, i + 1}, {i + 1, i}});
  EXPECT_EQ(BlockTridiagonalSolver::block_size_of(SparsePattern(30, ring)), 0);
  EXPECT_THROW(BlockTridiagonalSolver(SparsePattern(30, ring), 3), std::invalid_argument);
}

TEST(BlockTridiagonalSolver, SolvesBlockDiagonallyDominantSystemsOfEveryBlockSize) {
  for (int b = 1; b <= BlockTridiagonalSolver::max_block_size; ++b)
    for (const Index m : {1, 2, 17}) {
      SCOPED_TRACE("blocks of " + std::to_string(b) + ", " + std::to_string(m) + " blocks");
      const SparsePattern pattern = band_pattern(m, b);
      BlockTridiagonalSolver solver(pattern, b);
      const SparseMatrix A = random_matrix(pattern, static_cast<unsigned>(10 * b + m));
      ASSERT_TRUE(solver.factor(A));
      EXPECT_GT(solver.smallest_pivot_rcond(), BlockTridiagonalSolver::min_pivot_rcond);
      expect_solves(solver, A, 1e-12);
    }
}

// A tridiagonal matrix whose first pivot is zero: nonsingular (it needs a row exchange), refused by the block LU,
// solved by DirectSolver through KLU; the next, well-conditioned matrix goes back to the block LU.
TEST(DirectSolver, FallsBackToKluWhereTheBlockLuWouldNeedToPivot) {
  const SparsePattern pattern = band_pattern(6, 1);
  SparseMatrix A = random_matrix(pattern, 7);
  A.coeffRef(0, 0) = 0.0;
  BlockTridiagonalSolver block(pattern, 1);
  EXPECT_FALSE(block.factor(A));
  EXPECT_FALSE(block.factored());

  DirectSolver solver(pattern);
  EXPECT_EQ(solver.block_size(), 1);
  solver.factor(A);
  EXPECT_EQ(solver.block_refusals(), 1);
  EXPECT_EQ(solver.klu_factorizations(), 1);
  EXPECT_EQ(solver.block_factorizations(), 0);
  expect_solves(solver, A, 1e-12);

  const SparseMatrix B = random_matrix(pattern, 8);
  solver.factor(B);
  EXPECT_EQ(solver.block_factorizations(), 1);
  expect_solves(solver, B, 1e-12);
}

// A pivot block singular to 1e-13 (reciprocal condition ~ 1e-13 / 4, below the bound 1e-10) is refused; KLU's
// row exchanges across blocks then solve the matrix, which is well conditioned.
TEST(DirectSolver, RefusesAnIllConditionedPivotBlock) {
  const SparsePattern pattern = band_pattern(3, 2);
  SparseMatrix A = random_matrix(pattern, 3);
  A.coeffRef(0, 0) = 1.0;
  A.coeffRef(0, 1) = 1.0;
  A.coeffRef(1, 0) = 1.0;
  A.coeffRef(1, 1) = 1.0 + 1e-13;
  BlockTridiagonalSolver block(pattern, 2);
  EXPECT_FALSE(block.factor(A));
  EXPECT_LT(block.smallest_pivot_rcond(), BlockTridiagonalSolver::min_pivot_rcond);
  DirectSolver solver(pattern);
  solver.factor(A);
  EXPECT_EQ(solver.block_refusals(), 1);
  expect_solves(solver, A, 1e-9);
}

TEST(DirectSolver, UsesKluForOtherPatternsAndWhenAskedTo) {
  std::vector<std::pair<Index, Index>> ring{{0, 29}, {29, 0}};
  for (Index i = 0; i + 1 < 30; ++i) ring.insert(ring.end(), {{i, i + 1}, {i + 1, i}});
  const SparsePattern loop(30, ring);
  DirectSolver general(loop);
  EXPECT_EQ(general.block_size(), 0);
  const SparseMatrix L = random_matrix(loop, 5);
  general.factor(L);
  EXPECT_EQ(general.klu_factorizations(), 1);
  expect_solves(general, L, 1e-12);

  const SparsePattern band = band_pattern(8, 3);
  DirectSolver klu(band, DirectSolverChoice::klu);
  EXPECT_EQ(klu.block_size(), 0);
  const SparseMatrix A = random_matrix(band, 6);
  klu.factor(A);
  EXPECT_EQ(klu.block_factorizations(), 0);
  EXPECT_EQ(klu.klu_factorizations(), 1);
  expect_solves(klu, A, 1e-12);
  DirectSolver unfactored(band);
  Eigen::VectorXd b = Eigen::VectorXd::Ones(24);
  EXPECT_THROW(unfactored.solve(b), std::logic_error);
}

// A singular matrix: the block LU refuses it and KLU reports it as KluSolver does.
TEST(DirectSolver, ReportsASingularMatrixAsKluDoes) {
  const SparsePattern pattern = band_pattern(4, 3);
  SparseMatrix A = pattern.make_matrix();  // all zero
  DirectSolver solver(pattern);
  EXPECT_THROW(solver.factor(A), SingularMatrixError);
  EXPECT_FALSE(solver.factored());
}

}  // namespace
}  // namespace floatdyn
