#include "integrators/sparse_pattern.hpp"

#include <algorithm>
#include <stdexcept>

namespace floatdyn {

SparsePattern::SparsePattern(Index n, std::vector<std::pair<Index, Index>> entries) : n_(n) {
  for (Index i = 0; i < n; ++i) entries.emplace_back(i, i);
  for (const auto& [r, c] : entries)
    if (r < 0 || r >= n || c < 0 || c >= n) throw std::out_of_range("SparsePattern: entry outside n x n");
  // Sort by column, then row, and merge duplicates.
  std::sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) {
    return a.second != b.second ? a.second < b.second : a.first < b.first;
  });
  entries.erase(std::unique(entries.begin(), entries.end()), entries.end());
  column_start_.assign(static_cast<size_t>(n + 1), 0);
  row_index_.reserve(entries.size());
  for (const auto& [r, c] : entries) {
    ++column_start_[static_cast<size_t>(c + 1)];
    row_index_.push_back(r);
  }
  for (Index c = 0; c < n; ++c) column_start_[c + 1] += column_start_[c];
}

SparsePattern SparsePattern::dense(Index n) {
  std::vector<std::pair<Index, Index>> entries;
  entries.reserve(static_cast<size_t>(n * n));
  for (Index c = 0; c < n; ++c)
    for (Index r = 0; r < n; ++r) entries.emplace_back(r, c);
  return SparsePattern(n, std::move(entries));
}

Index SparsePattern::position(Index row, Index col) const {
  if (col < 0 || col >= n_) return -1;
  const auto first = row_index_.begin() + column_start_[col];
  const auto last = row_index_.begin() + column_start_[col + 1];
  const auto it = std::lower_bound(first, last, row);
  return (it != last && *it == row) ? static_cast<Index>(it - row_index_.begin()) : -1;
}

SparseMatrix SparsePattern::make_matrix() const {
  SparseMatrix J(n_, n_);
  J.resizeNonZeros(nonzeros());
  std::copy(column_start_.begin(), column_start_.end(), J.outerIndexPtr());
  std::copy(row_index_.begin(), row_index_.end(), J.innerIndexPtr());
  std::fill(J.valuePtr(), J.valuePtr() + nonzeros(), 0.0);
  return J;
}

bool add_to_pattern(SparseMatrix& J, Index row, Index col, double value) {
  const Index* first = J.innerIndexPtr() + J.outerIndexPtr()[col];
  const Index* last = J.innerIndexPtr() + J.outerIndexPtr()[col + 1];
  const Index* it = std::lower_bound(first, last, row);
  if (it == last || *it != row) return false;
  J.valuePtr()[it - J.innerIndexPtr()] += value;
  return true;
}

}  // namespace floatdyn
