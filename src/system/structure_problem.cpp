#include "src/system/structure_problem.hpp"

#include <stdexcept>
#include <utility>

namespace floatdyn {

StructureProblem::StructureProblem(BeamStructure structure, std::vector<bool> fixed)
    : structure_(std::move(structure)), fixed_(std::move(fixed)) {
  const int n = structure_.coordinates();
  if (static_cast<int>(fixed_.size()) != n)
    throw std::invalid_argument("structure problem: " + std::to_string(fixed_.size()) + " fixed flags for " +
                                std::to_string(n) + " coordinates");
  for (int i = 0; i < structure_.nodes(); ++i) {
    const auto k = static_cast<size_t>(6 * i);
    const bool any = fixed_[k + 3] || fixed_[k + 4] || fixed_[k + 5];
    const bool all = fixed_[k + 3] && fixed_[k + 4] && fixed_[k + 5];
    if (any && !all)
      throw std::invalid_argument("structure problem: node " + std::to_string(i) +
                                  " has some but not all of its rotations fixed");
  }
  position_.assign(static_cast<size_t>(n), -1);
  for (int i = 0; i < n; ++i) {
    if (fixed_[static_cast<size_t>(i)]) continue;
    position_[static_cast<size_t>(i)] = static_cast<int>(free_.size());
    free_.push_back(i);
  }
  if (free_.empty()) throw std::invalid_argument("structure problem: every coordinate is fixed");
  held_ = structure_.reference_coordinates();
  // The structure's Jacobian stores every entry of its element, spring and node blocks.
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  const Eigen::SparseMatrix<double> J = structure_.jacobian(held_, zero, zero, 1.0, 1.0, 1.0);
  std::vector<std::pair<Index, Index>> entries;
  for (int col = 0; col < J.outerSize(); ++col)
    for (Eigen::SparseMatrix<double>::InnerIterator it(J, col); it; ++it) {
      const int i = position_[static_cast<size_t>(it.row())], j = position_[static_cast<size_t>(it.col())];
      if (i >= 0 && j >= 0) entries.emplace_back(i, j);
    }
  pattern_ = SparsePattern(size(), std::move(entries));
}

Eigen::VectorXd StructureProblem::initial_coordinates() const {
  Eigen::VectorXd q(size());
  for (int k = 0; k < size(); ++k) q[k] = held_[free_[static_cast<size_t>(k)]];
  return q;
}

Eigen::VectorXd StructureProblem::full_coordinates(const Eigen::VectorXd& q) const {
  Eigen::VectorXd full = held_;
  for (int k = 0; k < size(); ++k) full[free_[static_cast<size_t>(k)]] = q[k];
  return full;
}

Eigen::VectorXd StructureProblem::full_velocities(const Eigen::VectorXd& v) const {
  Eigen::VectorXd full = Eigen::VectorXd::Zero(structure_.coordinates());
  for (int k = 0; k < size(); ++k) full[free_[static_cast<size_t>(k)]] = v[k];
  return full;
}

Status StructureProblem::residual(double /*t*/, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                  const Eigen::VectorXd& a, Eigen::VectorXd& r) {
  Eigen::VectorXd full_r;
  structure_.residual(full_coordinates(q), full_velocities(v), full_velocities(a), full_r);
  r.resize(size());
  for (int k = 0; k < size(); ++k) r[k] = full_r[free_[static_cast<size_t>(k)]];
  if (!r.allFinite()) {
    last_error_ = "structure: the residual is not finite";
    return Status::recoverable;
  }
  return Status::ok;
}

Status StructureProblem::jacobian(double /*t*/, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                  const Eigen::VectorXd& a, double c_q, double c_v, double c_a, SparseMatrix& J) {
  const Eigen::SparseMatrix<double> full =
      structure_.jacobian(full_coordinates(q), full_velocities(v), full_velocities(a), c_q, c_v, c_a);
  for (int col = 0; col < full.outerSize(); ++col)
    for (Eigen::SparseMatrix<double>::InnerIterator it(full, col); it; ++it) {
      const int i = position_[static_cast<size_t>(it.row())], j = position_[static_cast<size_t>(it.col())];
      if (i < 0 || j < 0) continue;
      if (!add_to_pattern(J, i, j, it.value())) {
        last_error_ = "structure: Jacobian entry outside the pattern";
        return Status::fatal;
      }
    }
  return Status::ok;
}

std::string StructureProblem::coordinate_name(int i) const {
  static const char* const names[6] = {"x", "y", "z", "rx", "ry", "rz"};
  const int c = free_[static_cast<size_t>(i)];
  return "node" + std::to_string(c / 6) + "." + names[c % 6];
}

BeamEnergy StructureProblem::energy(const Eigen::VectorXd& q, const Eigen::VectorXd& v) const {
  return structure_.energy(full_coordinates(q), full_velocities(v));
}

bool StructureProblem::rebase_if_beyond(double limit, Eigen::VectorXd& q, Eigen::VectorXd& v) {
  Eigen::VectorXd full_q = full_coordinates(q), full_v = full_velocities(v);
  if (!(structure_.largest_rotation(full_q) > limit)) return false;
  structure_.rebase_rotations(full_q, full_v);
  for (int k = 0; k < size(); ++k) {
    q[k] = full_q[free_[static_cast<size_t>(k)]];
    v[k] = full_v[free_[static_cast<size_t>(k)]];
  }
  return true;
}

}  // namespace floatdyn
