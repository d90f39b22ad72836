#include "integrators/sundials_support.hpp"

#include "integrators/serial_vector_operations.hpp"

#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <utility>

#include <cvode/cvode.h>
#include <ida/ida.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_sparse.h>

namespace floatdyn::sundials {

void ContextDeleter::operator()(SUNContext context) const noexcept { SUNContext_Free(&context); }
void VectorDeleter::operator()(N_Vector vector) const noexcept { N_VDestroy(vector); }
void MatrixDeleter::operator()(SUNMatrix matrix) const noexcept { SUNMatDestroy(matrix); }
void LinearSolverDeleter::operator()(SUNLinearSolver solver) const noexcept { SUNLinSolFree(solver); }
void IdaMemoryDeleter::operator()(void* memory) const noexcept { IDAFree(&memory); }
void CvodeMemoryDeleter::operator()(void* memory) const noexcept { CVodeFree(&memory); }

Context make_context() {
  SUNContext context = nullptr;
  const int flag = SUNContext_Create(nullptr, &context);
  if (flag != 0 || !context)
    throw std::runtime_error("SUNContext_Create failed with flag " + std::to_string(flag));
  return Context(context);
}

Vector make_vector(Index length, SUNContext context) {
  Vector vector(N_VNew_Serial(length, context));
  if (!vector) throw std::runtime_error("N_VNew_Serial(" + std::to_string(length) + ") failed");
  install_serial_operations(vector.get());
  N_VConst(0.0, vector.get());
  return vector;
}

Matrix make_sparse_matrix(Index rows, Index columns, Index nonzeros, SUNContext context) {
  Matrix matrix(SUNSparseMatrix(rows, columns, nonzeros, CSC_MAT, context));
  if (!matrix) throw std::runtime_error("SUNSparseMatrix(" + std::to_string(rows) + " x " + std::to_string(columns) +
                                        ", " + std::to_string(nonzeros) + " nonzeros) failed");
  return matrix;
}

LinearSolver make_klu_solver(N_Vector y, SUNMatrix A, SUNContext context) {
  LinearSolver solver(SUNLinSol_KLU(y, A, context));
  if (!solver) throw std::runtime_error("SUNLinSol_KLU failed");
  return solver;
}

Eigen::Map<Eigen::VectorXd> values(N_Vector vector) {
  return Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(vector), N_VGetLength(vector));
}

// The C entry points of the counting solver; each finds its CountingLinearSolver in the content.
struct CountingLinearSolver::Callbacks {
  static CountingLinearSolver& of(SUNLinearSolver solver) {
    return *static_cast<CountingLinearSolver*>(solver->content);
  }
  static SUNLinearSolver_Type type(SUNLinearSolver solver) { return SUNLinSolGetType(of(solver).inner_.get()); }
  static SUNLinearSolver_ID id(SUNLinearSolver solver) { return SUNLinSolGetID(of(solver).inner_.get()); }
  static int initialize(SUNLinearSolver solver) { return SUNLinSolInitialize(of(solver).inner_.get()); }
  static int setup(SUNLinearSolver solver, SUNMatrix A) {
    CountingLinearSolver& self = of(solver);
    ++self.setups_;
    return SUNLinSolSetup(self.inner_.get(), A);
  }
  static int solve(SUNLinearSolver solver, SUNMatrix A, N_Vector x, N_Vector b, realtype tol) {
    CountingLinearSolver& self = of(solver);
    ++self.solves_;
    return SUNLinSolSolve(self.inner_.get(), A, x, b, tol);
  }
  static sunindextype last_flag(SUNLinearSolver solver) { return SUNLinSolLastFlag(of(solver).inner_.get()); }
  // Frees the SUNDIALS shell only: the CountingLinearSolver owns the shell and the inner solver.
  static int free_solver(SUNLinearSolver solver) {
    solver->content = nullptr;
    SUNLinSolFreeEmpty(solver);
    return SUNLS_SUCCESS;
  }
};

CountingLinearSolver::CountingLinearSolver(SUNContext context, LinearSolver inner) : inner_(std::move(inner)) {
  if (!inner_) throw std::runtime_error("CountingLinearSolver: no solver to count");
  if (inner_->ops->setatimes || inner_->ops->setpreconditioner || inner_->ops->setscalingvectors ||
      inner_->ops->setzeroguess || inner_->ops->numiters || inner_->ops->resid)
    throw std::runtime_error("CountingLinearSolver: only direct solvers are forwarded");
  outer_.reset(SUNLinSolNewEmpty(context));
  if (!outer_) throw std::runtime_error("CountingLinearSolver: SUNLinSolNewEmpty failed");
  SUNLinearSolver_Ops ops = outer_->ops;
  ops->gettype = &Callbacks::type;
  ops->getid = &Callbacks::id;
  if (inner_->ops->initialize) ops->initialize = &Callbacks::initialize;
  if (inner_->ops->setup) ops->setup = &Callbacks::setup;
  ops->solve = &Callbacks::solve;
  if (inner_->ops->lastflag) ops->lastflag = &Callbacks::last_flag;
  ops->free = &Callbacks::free_solver;
  outer_->content = this;
}

CountingLinearSolver::~CountingLinearSolver() = default;

std::string flag_name(FlagNamer namer, int flag) {
  if (!namer) return "flag " + std::to_string(flag);
  // SUNDIALS allocates the name with malloc; the caller frees it.
  std::unique_ptr<char, decltype(&std::free)> name(namer(flag), &std::free);
  return name ? std::string(name.get()) : "flag " + std::to_string(flag);
}

std::string seconds(double t) {
  char text[64];
  std::snprintf(text, sizeof text, "%.10g s", t);
  return text;
}

void check(int flag, const char* call, double t) {
  if (flag >= 0) return;
  throw IntegrationError(std::string(call) + " failed at t = " + seconds(t) + " with flag " + std::to_string(flag),
                         t);
}

int callback_code(Status status) {
  switch (status) {
    case Status::ok:
      return 0;
    case Status::recoverable:
      return 1;
    case Status::fatal:
      return -1;
  }
  return -1;
}

Diagnostics::Diagnostics(std::string integrator, FlagNamer flags, FlagNamer linear_solver_flags)
    : integrator_(std::move(integrator)), flags_(flags), linear_solver_flags_(linear_solver_flags) {}

void Diagnostics::handle_error(int error_code, const char* module, const char* function, char* message,
                               void* diagnostics) {
  if (error_code >= 0 || !diagnostics) return;  // a warning
  auto& self = *static_cast<Diagnostics*>(diagnostics);
  try {
    self.sundials_error_ = std::string(module ? module : "?") + "::" + (function ? function : "?") + ": " +
                           (message ? message : "");
  } catch (...) {
    // Out of memory while recording a message: keep going without it.
  }
}

void Diagnostics::check(int flag, const char* call, double t) const {
  if (flag < 0) fail_with(flags_, flag, call, t);
}

void Diagnostics::check_linear_solver(int flag, const char* call, double t) const {
  if (flag < 0) fail_with(linear_solver_flags_, flag, call, t);
}

void Diagnostics::fail(int flag, const char* call, double t) const { fail_with(flags_, flag, call, t); }

void Diagnostics::fail_with(FlagNamer namer, int flag, const char* call, double t) const {
  throw IntegrationError(integrator_ + ": " + call + " failed at t = " + seconds(t) + " with " +
                             flag_name(namer, flag) + details(),
                         t);
}

IntegrationError Diagnostics::error(const std::string& what, double t) const {
  return IntegrationError(integrator_ + ": " + what + details(), t);
}

std::string Diagnostics::details() const {
  std::string text;
  if (!sundials_error_.empty()) text += ": " + sundials_error_;
  if (!callback_failure_.empty()) text += "; last callback failure: " + callback_failure_;
  if (problem_) {
    const std::string said = problem_->last_error();
    if (!said.empty() && callback_failure_.find(said) == std::string::npos) text += "; the problem says: " + said;
  }
  return text;
}

void Diagnostics::note_callback_failure(const std::string& what) noexcept {
  try {
    callback_failure_ = what;
  } catch (...) {
    // Out of memory while recording a message: keep going without it.
  }
}

int Diagnostics::note_status(Status status, const char* evaluation, double t,
                             const SecondOrderProblem& problem) noexcept {
  if (status == Status::ok) return 0;
  try {
    const std::string said = problem.last_error();
    note_callback_failure(std::string("the problem's ") + evaluation + " failed at t = " + seconds(t) +
                          (status == Status::recoverable ? " (recoverable)" : " (fatal)") +
                          (said.empty() ? std::string() : ": " + said));
  } catch (...) {
    // Out of memory while recording a message: keep going without it.
  }
  return callback_code(status);
}

void Diagnostics::note_exception(const char* callback, double t, const char* what) noexcept {
  try {
    note_callback_failure(std::string(callback) + " threw at t = " + seconds(t) + ": " + what);
  } catch (...) {
    // Out of memory while recording a message: keep going without it.
  }
}

void Diagnostics::clear() noexcept {
  sundials_error_.clear();
  callback_failure_.clear();
}

Eigen::VectorXd absolute_tolerances(const std::vector<double>& atol_q, const std::vector<double>& atol_v,
                                    Index n, const std::string& who) {
  Eigen::VectorXd atol(2 * n);
  const auto expand = [&](const std::vector<double>& given, const char* setting, Index offset) {
    const auto count = static_cast<Index>(given.size());
    if (count != 1 && count != n)
      throw std::invalid_argument(who + ": " + setting + " must hold 1 or " + std::to_string(n) +
                                  " values (got " + std::to_string(count) + ")");
    for (Index i = 0; i < n; ++i) {
      const double value = given[static_cast<size_t>(count == 1 ? 0 : i)];
      if (!(value > 0.0) || !std::isfinite(value)) {
        char text[160];
        std::snprintf(text, sizeof text, "%s[%lld] must be positive and finite (got %.10g)", setting,
                      static_cast<long long>(count == 1 ? 0 : i), value);
        throw std::invalid_argument(who + ": " + text);
      }
      atol[offset + i] = value;
    }
  };
  expand(atol_q, "atol_q", 0);
  expand(atol_v, "atol_v", n);
  return atol;
}

// R(t, q, v, a) = 0 as a NonlinearSystem in a.
class AccelerationSolver::System final : public NonlinearSystem {
 public:
  explicit System(SecondOrderProblem& problem) : problem_(problem) {}

  void bind(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v, Eigen::VectorXd& a) {
    t_ = t;
    q_ = &q;
    v_ = &v;
    a_ = &a;
  }
  Status residual(Eigen::VectorXd& r) override { return problem_.residual(t_, *q_, *v_, *a_, r); }
  Status jacobian(SparseMatrix& J) override { return problem_.jacobian(t_, *q_, *v_, *a_, 0.0, 0.0, 1.0, J); }
  void correct(const Eigen::VectorXd& da) override { *a_ += da; }
  const Eigen::VectorXd& unknowns() const override { return *a_; }
  std::string coordinate_name(Index i) const override { return problem_.coordinate_name(static_cast<int>(i)); }
  std::string last_error() const override { return problem_.last_error(); }

 private:
  SecondOrderProblem& problem_;
  double t_ = 0.0;
  const Eigen::VectorXd* q_ = nullptr;
  const Eigen::VectorXd* v_ = nullptr;
  Eigen::VectorXd* a_ = nullptr;
};

namespace {

// R(t, q, v, a) is affine in a, so Newton with the current M = dR/da ends in one correction, and with an M kept
// from an earlier state it contracts at about |M_kept^-1 (M - M_kept)|, small while the state is near the one M
// was formed at. With the plain test every right-hand side of CVODE took a second residual only to see that the
// first correction had been small enough: on the OC4 JONSWAP sea with dynamic lines, 30 s at rtol 3e-10, 5932
// residuals for 1730 steps; carried, 4120 for 1801 steps (issue 11; motion error against IDA rtol 1e-12 8.3e-7
// and 9.5e-7). The floor 1e-4 bounds a first correction the carried test accepts to 1e4 tolerance units; a floor
// of 1e-6 saved another 8 % of the residuals, one of 1e-2 accepted fewer (4264).
constexpr double acceleration_rate_floor = 1e-4;

NewtonSettings acceleration_newton(double tolerance, int max_iterations, bool carry_rate,
                                   DirectSolverChoice direct_solver) {
  NewtonSettings settings;
  settings.direct_solver = direct_solver;
  settings.tolerance = tolerance;
  settings.max_iterations = max_iterations;
  settings.jacobian_update_interval = INT_MAX;  // M is kept until refresh() or a failure
  if (carry_rate) {
    settings.reuse.enabled = true;
    settings.reuse.max_age = INT_MAX;  // and until its rate passes reuse.max_rate
    settings.reuse.carry_rate = true;
    settings.reuse.rate_floor = acceleration_rate_floor;
  }
  return settings;
}

}  // namespace

AccelerationSolver::AccelerationSolver(SecondOrderProblem& problem, double tolerance, int max_iterations,
                                       bool carry_rate, DirectSolverChoice direct_solver)
    : system_(std::make_unique<System>(problem)),
      newton_(problem.pattern(), acceleration_newton(tolerance, max_iterations, carry_rate, direct_solver)) {}

AccelerationSolver::~AccelerationSolver() = default;

NewtonReport AccelerationSolver::solve(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                       Eigen::VectorXd& a, SolverStatistics& work) {
  SolverStatistics local;
  const Eigen::VectorXd start = a;
  system_->bind(t, q, v, a);
  NewtonReport report = newton_.solve(*system_, local);
  if (!report.converged() && report.jacobian_reused && report.outcome != NewtonOutcome::fatal) {
    a = start;  // again from the same guess, with a fresh M (the failed solve dropped the kept one)
    report = newton_.solve(*system_, local);
  }
  work.residual_evaluations += local.residual_evaluations;
  work.jacobian_evaluations += local.jacobian_evaluations;
  work.factorizations += local.factorizations;
  work.linear_solves += local.linear_solves;
  return report;
}

void AccelerationSolver::refresh() { newton_.invalidate_jacobian(); }

std::string AccelerationSolver::describe(const NewtonReport& report, double t) const {
  return "accelerations from R(t, q, v, a) = 0: " + describe_failure(report, *system_, "at t = " + seconds(t));
}

}  // namespace floatdyn::sundials
