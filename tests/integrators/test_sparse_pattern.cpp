#include <gtest/gtest.h>

#include "integrators/sparse_pattern.hpp"

namespace floatdyn {

TEST(SparsePattern, MergesDuplicatesAndAddsDiagonal) {
  SparsePattern p(3, {{0, 2}, {0, 2}, {2, 0}});
  EXPECT_EQ(p.nonzeros(), 5);  // 3 diagonal + (0,2) + (2,0)
  EXPECT_TRUE(p.contains(0, 2));
  EXPECT_TRUE(p.contains(2, 0));
  EXPECT_FALSE(p.contains(1, 0));
  SparseMatrix J = p.make_matrix();
  EXPECT_TRUE(add_to_pattern(J, 0, 2, 1.5));
  EXPECT_FALSE(add_to_pattern(J, 1, 0, 1.0));
  EXPECT_DOUBLE_EQ(J.coeff(0, 2), 1.5);
  EXPECT_EQ(J.nonZeros(), 5);
}

TEST(SparsePattern, DenseHasEveryEntry) {
  const SparsePattern p = SparsePattern::dense(4);
  EXPECT_EQ(p.nonzeros(), 16);
  for (Index r = 0; r < 4; ++r)
    for (Index c = 0; c < 4; ++c) EXPECT_TRUE(p.contains(r, c));
}

}  // namespace floatdyn
