#include <gtest/gtest.h>

#include <utility>
#include <vector>

#include "integrators/klu_solver.hpp"

namespace floatdyn {
namespace {

// A non-symmetric 5 x 5 matrix with a known structure: tridiagonal plus entries (0, 4) and (4, 0).
SparsePattern five_by_five_pattern() {
  std::vector<std::pair<Index, Index>> entries{{0, 4}, {4, 0}};
  for (Index i = 0; i + 1 < 5; ++i) {
    entries.emplace_back(i, i + 1);
    entries.emplace_back(i + 1, i);
  }
  return SparsePattern(5, entries);
}

SparseMatrix five_by_five(const SparsePattern& pattern, double scale) {
  SparseMatrix A = pattern.make_matrix();
  for (Index i = 0; i < 5; ++i) add_to_pattern(A, i, i, scale * (4.0 + i));
  for (Index i = 0; i + 1 < 5; ++i) {
    add_to_pattern(A, i, i + 1, -1.0 - 0.1 * i);
    add_to_pattern(A, i + 1, i, scale * 0.5);
  }
  add_to_pattern(A, 0, 4, 2.0);
  add_to_pattern(A, 4, 0, -1.5 * scale);
  return A;
}

// b = A x for the exact solution x, by the matrix-vector product (independent of any factorisation).
void expect_solves(KluSolver& klu, const SparseMatrix& A, const Eigen::VectorXd& x, double tolerance) {
  Eigen::VectorXd b = A * x;
  klu.solve(b);
  for (Index i = 0; i < x.size(); ++i) EXPECT_NEAR(b[i], x[i], tolerance) << "component " << i;
}

SparseMatrix two_by_two(double a00, double a01, double a10, double a11) {
  SparseMatrix A = SparsePattern::dense(2).make_matrix();
  add_to_pattern(A, 0, 0, a00);
  add_to_pattern(A, 0, 1, a01);
  add_to_pattern(A, 1, 0, a10);
  add_to_pattern(A, 1, 1, a11);
  return A;
}

TEST(KluSolver, SolvesAKnownSparseSystem) {
  const SparsePattern pattern = five_by_five_pattern();
  KluSolver klu(pattern);
  EXPECT_EQ(klu.size(), 5);
  EXPECT_FALSE(klu.factored());
  const SparseMatrix A = five_by_five(pattern, 1.0);
  klu.factor(A);
  EXPECT_TRUE(klu.factored());
  EXPECT_EQ(klu.fresh_factorizations(), 1);
  EXPECT_GT(klu.rcond(), 0.0);
  Eigen::VectorXd x(5);
  x << 1.0, -2.0, 3.5, 0.25, -7.0;
  expect_solves(klu, A, x, 1e-13);
}

// A reducible matrix: its block triangular form has irreducible blocks of sizes 1, 2 and 3 with off-diagonal
// blocks between them, coordinates shuffled, so the solve goes through every part of the factors (the row scaling,
// both permutations, singleton and larger blocks, the off-diagonal blocks), before and after a refactorisation.
TEST(KluSolver, SolvesAReducibleSystemThroughItsBlockTriangularForm) {
  // Block structure on the permuted order [0 | 1 2 | 3 4 5], upper block triangular; order maps a permuted index to
  // the matrix's own.
  const std::vector<Index> order{4, 0, 5, 2, 1, 3};
  std::vector<std::pair<Index, Index>> permuted{{0, 0}, {0, 2}, {0, 4}, {1, 1}, {1, 2}, {2, 1}, {2, 2}, {1, 5},
                                                 {3, 3}, {3, 4}, {4, 4}, {4, 5}, {5, 5}, {5, 3}, {2, 3}};
  std::vector<std::pair<Index, Index>> entries;
  for (const auto& [i, j] : permuted) entries.emplace_back(order[static_cast<size_t>(i)], order[static_cast<size_t>(j)]);
  const SparsePattern pattern(6, entries);
  KluSolver klu(pattern);
  for (double scale : {1.0, 3.0}) {
    SparseMatrix A = pattern.make_matrix();
    for (size_t k = 0; k < entries.size(); ++k) {
      const auto [i, j] = entries[k];
      const double value = i == j ? scale * (5.0 + static_cast<double>(i)) * (i % 2 ? 1e3 : 1.0)
                                  : (0.5 + 0.25 * static_cast<double>(k)) * (k % 3 ? 1.0 : -1.0);
      add_to_pattern(A, i, j, value);
    }
    klu.factor(A);
    Eigen::VectorXd x(6);
    x << 1.0, -2.0, 3.5, 0.25, -7.0, 0.125;
    expect_solves(klu, A, x, 1e-12);
  }
  EXPECT_EQ(klu.fresh_factorizations() + klu.refactorizations(), 2);
}

TEST(KluSolver, RefactorsWithNewValues) {
  const SparsePattern pattern = five_by_five_pattern();
  KluSolver klu(pattern);
  klu.factor(five_by_five(pattern, 1.0));
  Eigen::VectorXd x(5);
  x << -1.0, 0.5, 2.0, -3.0, 4.0;
  for (double scale : {2.0, 0.7, 3.5}) {
    const SparseMatrix A = five_by_five(pattern, scale);
    klu.factor(A);
    expect_solves(klu, A, x, 1e-13);
  }
  EXPECT_EQ(klu.fresh_factorizations(), 1);
  EXPECT_EQ(klu.refactorizations(), 3);
  EXPECT_EQ(klu.refactor_fallbacks(), 0);
}

// Diagonal pivots suit [[4, 1], [1, 4]]; for [[e, 1], [1, e]] either diagonal pivot is e, so a refactor
// with the old pivot order breaks down (e = 0) or loses accuracy (tiny e) and a fresh factorisation
// with new pivots must take over.
TEST(KluSolver, FallsBackToAFreshFactorisationWhenAPivotGoesBad) {
  const Eigen::VectorXd x = Eigen::Vector2d(1.0, -2.0);
  for (double e : {0.0, 1e-14}) {
    KluSolver klu(SparsePattern::dense(2));
    klu.factor(two_by_two(4.0, 1.0, 1.0, 4.0));
    const SparseMatrix A = two_by_two(e, 1.0, 1.0, e);
    klu.factor(A);
    EXPECT_EQ(klu.refactor_fallbacks(), 1) << "e = " << e;
    EXPECT_EQ(klu.fresh_factorizations(), 2) << "e = " << e;
    EXPECT_EQ(klu.refactorizations(), 0) << "e = " << e;
    expect_solves(klu, A, x, 1e-15);
  }
}

TEST(KluSolver, ReportsASingularMatrix) {
  KluSolver klu(SparsePattern::dense(2));
  try {
    klu.factor(two_by_two(1.0, 2.0, 2.0, 4.0));
    FAIL() << "a singular matrix was factored";
  } catch (const SingularMatrixError& e) {
    EXPECT_NE(std::string(e.what()).find("singular"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(klu.factored());
  Eigen::VectorXd b = Eigen::VectorXd::Ones(2);
  EXPECT_THROW(klu.solve(b), std::logic_error);

  // The same through the refactor path: a good factorisation first, then singular values.
  klu.factor(two_by_two(1.0, 2.0, 3.0, 4.0));
  EXPECT_THROW(klu.factor(two_by_two(1.0, 2.0, 2.0, 4.0)), SingularMatrixError);
  EXPECT_FALSE(klu.factored());
}

TEST(KluSolver, NamesTheColumnOfAZeroColumn) {
  // Diagonal pattern with column 1 all zero: structurally fine, numerically without a pivot there.
  KluSolver klu(SparsePattern(3, {}));
  SparseMatrix A = SparsePattern(3, {}).make_matrix();
  add_to_pattern(A, 0, 0, 1.0);
  add_to_pattern(A, 2, 2, 1.0);
  try {
    klu.factor(A);
    FAIL() << "a singular matrix was factored";
  } catch (const SingularMatrixError& e) {
    EXPECT_EQ(e.column(), 1) << e.what();
  }
}

TEST(KluSolver, RejectsAMatrixOfAnotherStructure) {
  KluSolver klu(five_by_five_pattern());
  EXPECT_THROW(klu.factor(SparsePattern::dense(5).make_matrix()), std::invalid_argument);
  EXPECT_THROW(KluSolver(SparsePattern(0, {})), std::invalid_argument);
}

TEST(KluSolver, MovesItsFactorisation) {
  const SparsePattern pattern = five_by_five_pattern();
  KluSolver first(pattern);
  const SparseMatrix A = five_by_five(pattern, 1.0);
  first.factor(A);
  KluSolver second = std::move(first);
  EXPECT_TRUE(second.factored());
  Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(5, -1.0, 1.0);
  expect_solves(second, A, x, 1e-13);
}

}  // namespace
}  // namespace floatdyn
