#include "integrators/direct_solver.hpp"

#include <stdexcept>

namespace floatdyn {

DirectSolver::DirectSolver(const SparsePattern& pattern, DirectSolverChoice choice) : pattern_(pattern) {
  if (pattern.size() <= 0) throw std::invalid_argument("DirectSolver: the pattern is empty");
  if (choice == DirectSolverChoice::automatic)
    if (const int b = BlockTridiagonalSolver::block_size_of(pattern); b > 0) block_.emplace(pattern, b);
  if (!block_) klu_ = std::make_unique<KluSolver>(pattern_);
}

DirectSolver::~DirectSolver() = default;
DirectSolver::DirectSolver(DirectSolver&&) noexcept = default;
DirectSolver& DirectSolver::operator=(DirectSolver&&) noexcept = default;

long DirectSolver::klu_factorizations() const {
  return klu_ ? klu_->fresh_factorizations() + klu_->refactorizations() + klu_->refactor_fallbacks() : 0;
}

void DirectSolver::factor(const SparseMatrix& A) {
  factored_ = false;
  if (block_) {
    if (block_->factor(A)) {
      ++block_factorizations_;
      block_current_ = factored_ = true;
      return;
    }
    ++block_refusals_;
    if (!klu_) klu_ = std::make_unique<KluSolver>(pattern_);
  }
  block_current_ = false;
  klu_->factor(A);
  factored_ = true;
}

void DirectSolver::solve(Eigen::VectorXd& b) {
  if (!factored_) throw std::logic_error("DirectSolver::solve: no factorisation");
  if (block_current_)
    block_->solve(b);
  else
    klu_->solve(b);
}

}  // namespace floatdyn
