// Fixed sparsity pattern of the n x n iteration matrix, in compressed sparse columns (CSC), with
// 64-bit indices (SUNDIALS' sunindextype and KLU's klu_l_* routines use the same width).
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include <Eigen/SparseCore>

namespace floatdyn {

using Index = std::int64_t;
using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, Index>;

class SparsePattern {
 public:
  SparsePattern() = default;
  // Pattern of the given (row, column) entries plus the whole diagonal; duplicates are merged.
  SparsePattern(Index n, std::vector<std::pair<Index, Index>> entries);
  // Dense n x n pattern.
  static SparsePattern dense(Index n);

  Index size() const { return n_; }
  Index nonzeros() const { return static_cast<Index>(row_index_.size()); }
  const std::vector<Index>& column_start() const { return column_start_; }
  const std::vector<Index>& row_index() const { return row_index_; }
  bool contains(Index row, Index col) const { return position(row, col) >= 0; }
  // Position of (row, col) in the value array, or -1 if not in the pattern.
  Index position(Index row, Index col) const;

  // A compressed matrix with this structure and all values zero.
  SparseMatrix make_matrix() const;

 private:
  Index n_ = 0;
  std::vector<Index> column_start_{0};
  std::vector<Index> row_index_;
};

// J(row, col) += value for an entry that must be in J's pattern; returns false if it is not.
bool add_to_pattern(SparseMatrix& J, Index row, Index col, double value);

}  // namespace floatdyn
