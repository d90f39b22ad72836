#include "integrators/reduced_linear_solver.hpp"

#include <algorithm>
#include <stdexcept>

namespace floatdyn {

// The C entry points SUNDIALS calls through the solver's and the matrix's operation tables; each finds
// its ReducedLinearSolver in the object's content.
struct ReducedLinearSolver::Callbacks {
  static ReducedLinearSolver& of(void* content) { return *static_cast<ReducedLinearSolver*>(content); }

  static SUNLinearSolver_Type type(SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; }
  static SUNLinearSolver_ID id(SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; }
  static int setup(SUNLinearSolver solver, SUNMatrix) { return of(solver->content).factorise(); }
  static int solve(SUNLinearSolver solver, SUNMatrix, N_Vector x, N_Vector b, realtype /*tol*/) {
    return of(solver->content).eliminate(x, b);
  }
  // Frees the SUNDIALS shell only: the ReducedLinearSolver owns the shell, not the reverse.
  static int free_solver(SUNLinearSolver solver) {
    solver->content = nullptr;
    SUNLinSolFreeEmpty(solver);
    return SUNLS_SUCCESS;
  }

  static SUNMatrix_ID matrix_id(SUNMatrix) { return SUNMATRIX_CUSTOM; }
  static int zero_matrix(SUNMatrix matrix) {
    of(matrix->content).zero();
    return 0;
  }
  static void destroy_matrix(SUNMatrix matrix) {
    matrix->content = nullptr;
    SUNMatFreeEmpty(matrix);
  }
};

ReducedLinearSolver::ReducedLinearSolver(SUNContext context, const SparsePattern& pattern, Form form,
                                         DirectSolverChoice direct_solver)
    : form_(form),
      n_(pattern.size()),
      blocks_(form == Form::ida ? 2 : 3, pattern.make_matrix()),
      K_(pattern.make_matrix()),
      direct_(pattern, direct_solver),
      rhs_(Eigen::VectorXd::Zero(pattern.size())),
      product_(Eigen::VectorXd::Zero(pattern.size())) {
  solver_.reset(SUNLinSolNewEmpty(context));
  if (!solver_) throw std::runtime_error("ReducedLinearSolver: SUNLinSolNewEmpty failed");
  SUNLinearSolver_Ops ops = solver_->ops;
  ops->gettype = &Callbacks::type;
  ops->getid = &Callbacks::id;
  ops->setup = &Callbacks::setup;
  ops->solve = &Callbacks::solve;
  ops->free = &Callbacks::free_solver;
  solver_->content = this;

  matrix_.reset(SUNMatNewEmpty(context));
  if (!matrix_) throw std::runtime_error("ReducedLinearSolver: SUNMatNewEmpty failed");
  matrix_->ops->getid = &Callbacks::matrix_id;
  matrix_->ops->zero = &Callbacks::zero_matrix;
  matrix_->ops->destroy = &Callbacks::destroy_matrix;
  matrix_->content = this;
}

ReducedLinearSolver::~ReducedLinearSolver() = default;

SparseMatrix& ReducedLinearSolver::block(int k) {
  if (k < 0 || k >= block_count())
    throw std::out_of_range("ReducedLinearSolver: no block " + std::to_string(k));
  return blocks_[static_cast<size_t>(k)];
}

void ReducedLinearSolver::zero() {
  for (SparseMatrix& b : blocks_) std::fill(b.valuePtr(), b.valuePtr() + b.nonZeros(), 0.0);
}

// IDA: K = R_q + c B.   CVODE: K = c^2 R_q + c R_v + M.   (All on the same pattern, value by value.)
void ReducedLinearSolver::assemble(double c) {
  c_ = c;
  const Index nnz = K_.nonZeros();
  double* k = K_.valuePtr();
  const double* dq = blocks_[0].valuePtr();
  const double* b1 = blocks_[1].valuePtr();
  if (form_ == Form::ida) {
    for (Index i = 0; i < nnz; ++i) k[i] = dq[i] + c * b1[i];
  } else {
    const double* m = blocks_[2].valuePtr();
    for (Index i = 0; i < nnz; ++i) k[i] = m[i] + c * (b1[i] + c * dq[i]);
  }
}

int ReducedLinearSolver::factorise() noexcept {
  const long before = direct_.numeric_factorizations();
  try {
    direct_.factor(K_);
    factorizations_ += direct_.numeric_factorizations() - before;
    return SUNLS_SUCCESS;
  } catch (const SingularMatrixError& e) {
    factorizations_ += direct_.numeric_factorizations() - before + 1;  // + the failed attempt
    try {
      last_error_ = std::string("the reduced Newton matrix is singular: ") + e.what();
    } catch (...) {
      // Out of memory while recording a message: the return code still says what happened.
    }
    return SUNLS_LUFACT_FAIL;  // recoverable: the integrator retries with a smaller step
  } catch (const std::exception& e) {
    try {
      last_error_ = std::string("factorising the reduced Newton matrix: ") + e.what();
    } catch (...) {
      // As above.
    }
  } catch (...) {
    // As below.
  }
  return SUNLS_PACKAGE_FAIL_UNREC;
}

// IDA:   dq = K^-1 (r2 + B r1),          dv = c dq - r1.
// CVODE: dv = K^-1 (M r2 - c R_q r1),    dq = r1 + c dv.
// x may be b itself: each half of b is read before the half of x at its place is written.
int ReducedLinearSolver::eliminate(N_Vector x, N_Vector b) noexcept {
  try {
    Eigen::Map<Eigen::VectorXd> rhs = sundials::values(b);
    Eigen::Map<Eigen::VectorXd> solution = sundials::values(x);
    const auto r1 = rhs.head(n_);
    const auto r2 = rhs.tail(n_);
    if (form_ == Form::ida) {
      rhs_ = r2;
      rhs_.noalias() += blocks_[1] * r1;
      direct_.solve(rhs_);
      solution.tail(n_) = c_ * rhs_ - r1;
      solution.head(n_) = rhs_;
    } else {
      rhs_.noalias() = blocks_[2] * r2;
      product_.noalias() = blocks_[0] * r1;
      rhs_ -= c_ * product_;
      direct_.solve(rhs_);
      solution.head(n_) = r1 + c_ * rhs_;
      solution.tail(n_) = rhs_;
    }
    ++solves_;
    return SUNLS_SUCCESS;
  } catch (const std::exception& e) {
    try {
      last_error_ = std::string("solving with the reduced Newton matrix: ") + e.what();
    } catch (...) {
      // Out of memory while recording a message: the return code still says what happened.
    }
  } catch (...) {
    // Nothing may cross into SUNDIALS.
  }
  return SUNLS_PACKAGE_FAIL_UNREC;
}

}  // namespace floatdyn
