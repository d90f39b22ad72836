#include "integrators/klu_solver.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <type_traits>
#include <vector>

#include <klu.h>

namespace floatdyn {

static_assert(std::is_same_v<SuiteSparse_long, Index>,
              "KLU's klu_l_* routines must use the same 64-bit index type as SparseMatrix");

struct KluSolver::Impl {
  KluOptions options;
  Index n = 0;
  // Copies of the pattern: KLU's C API takes non-const index arrays.
  std::vector<Index> column_start;
  std::vector<Index> row_index;
  klu_l_common common{};
  klu_l_symbolic* symbolic = nullptr;
  klu_l_numeric* numeric = nullptr;
  double rcond = 0.0;
  double rcond_fresh = 0.0;  // rcond of the last fresh factorisation
  long fresh_factorizations = 0;
  long refactorizations = 0;
  long refactor_fallbacks = 0;

  ~Impl() {
    if (numeric) klu_l_free_numeric(&numeric, &common);
    if (symbolic) klu_l_free_symbolic(&symbolic, &common);
  }

  void check_structure(const SparseMatrix& A) const;
  bool try_refactor(double* values);
  void fresh_factor(double* values);
  double current_rcond();
};

void KluSolver::Impl::check_structure(const SparseMatrix& A) const {
  const bool same = A.rows() == n && A.cols() == n && A.isCompressed() &&
                    A.nonZeros() == static_cast<Index>(row_index.size()) &&
                    std::equal(column_start.begin(), column_start.end(), A.outerIndexPtr()) &&
                    std::equal(row_index.begin(), row_index.end(), A.innerIndexPtr());
  if (!same)
    throw std::invalid_argument(
        "KluSolver: the matrix structure differs from the analysed pattern (was an entry written "
        "outside the pattern?)");
}

double KluSolver::Impl::current_rcond() {
  if (!klu_l_rcond(symbolic, numeric, &common)) return 0.0;
  return std::isfinite(common.rcond) ? common.rcond : 0.0;
}

bool KluSolver::Impl::try_refactor(double* values) {
  const bool ok = klu_l_refactor(column_start.data(), row_index.data(), values, symbolic, numeric, &common);
  const double r = ok ? current_rcond() : 0.0;
  if (ok && r > 0.0 && r >= options.refactor_rcond_drop * rcond_fresh) {
    rcond = r;
    ++refactorizations;
    return true;
  }
  ++refactor_fallbacks;
  return false;
}

void KluSolver::Impl::fresh_factor(double* values) {
  if (numeric) klu_l_free_numeric(&numeric, &common);
  rcond = 0.0;
  numeric = klu_l_factor(column_start.data(), row_index.data(), values, symbolic, &common);
  if (!numeric) {
    if (common.status == KLU_SINGULAR) {
      const Index column = common.singular_col;
      throw SingularMatrixError("KLU: the matrix is singular (no pivot in column " + std::to_string(column) + ")",
                                column);
    }
    throw std::runtime_error("KLU: klu_l_factor failed with status " + std::to_string(common.status));
  }
  const double r = current_rcond();
  if (!(r >= options.singular_rcond)) {
    klu_l_free_numeric(&numeric, &common);
    char text[160];
    std::snprintf(text, sizeof text, "KLU: the matrix is numerically singular (rcond = %.3g)", r);
    throw SingularMatrixError(text, -1);
  }
  rcond = r;
  rcond_fresh = r;
  ++fresh_factorizations;
}

KluSolver::KluSolver(const SparsePattern& pattern, KluOptions options) : impl_(std::make_unique<Impl>()) {
  if (pattern.size() <= 0) throw std::invalid_argument("KluSolver: the pattern is empty");
  Impl& s = *impl_;
  s.options = options;
  s.n = pattern.size();
  s.column_start = pattern.column_start();
  s.row_index = pattern.row_index();
  klu_l_defaults(&s.common);
  s.symbolic = klu_l_analyze(s.n, s.column_start.data(), s.row_index.data(), &s.common);
  if (!s.symbolic)
    throw std::runtime_error("KLU: klu_l_analyze failed with status " + std::to_string(s.common.status));
}

KluSolver::~KluSolver() = default;
KluSolver::KluSolver(KluSolver&&) noexcept = default;
KluSolver& KluSolver::operator=(KluSolver&&) noexcept = default;

Index KluSolver::size() const { return impl_->n; }

void KluSolver::factor(const SparseMatrix& A) {
  Impl& s = *impl_;
  s.check_structure(A);
  // KLU reads the values through a non-const pointer but never writes them.
  double* values = const_cast<double*>(A.valuePtr());
  if (s.numeric && s.try_refactor(values)) return;
  s.fresh_factor(values);
}

void KluSolver::solve(Eigen::VectorXd& b) {
  Impl& s = *impl_;
  if (!s.numeric) throw std::logic_error("KluSolver::solve: no factorisation");
  if (b.size() != s.n) throw std::invalid_argument("KluSolver::solve: right-hand side of the wrong size");
  if (!klu_l_solve(s.symbolic, s.numeric, s.n, 1, b.data(), &s.common))
    throw std::runtime_error("KLU: klu_l_solve failed with status " + std::to_string(s.common.status));
}

bool KluSolver::factored() const { return impl_->numeric != nullptr; }
double KluSolver::rcond() const { return impl_->rcond; }
long KluSolver::fresh_factorizations() const { return impl_->fresh_factorizations; }
long KluSolver::refactorizations() const { return impl_->refactorizations; }
long KluSolver::refactor_fallbacks() const { return impl_->refactor_fallbacks; }

}  // namespace floatdyn
