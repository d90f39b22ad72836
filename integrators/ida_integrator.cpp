#include "integrators/ida_integrator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <ida/ida.h>
#include <ida/ida_ls.h>
#include <sunmatrix/sunmatrix_sparse.h>

namespace floatdyn {

namespace {

using sundials::seconds;
using sundials::values;

void require(bool condition, const char* setting, const std::string& rule, double value) {
  if (condition) return;
  char text[64];
  std::snprintf(text, sizeof text, " (got %.10g)", value);
  throw std::invalid_argument(std::string("IdaSettings: ") + setting + " " + rule + text);
}

// tout1 - t0 for IDACalcIC. Its Newton matrix is dF/dy + dF/dy' / h with h = 0.001 (tout1 - t0) (cut by
// 10 on failure): the smaller h, the closer to the exact Jacobian of F with respect to the unknowns
// (y_a, y'_d), so a short horizon suits stiff problems.
double calc_ic_horizon(double t) { return 1e-3 * std::max(1.0, std::abs(t)); }

const IdaSettings& validated(const IdaSettings& settings, Index n) {
  settings.validate(n);
  return settings;
}

bool finite_values(const SparseMatrix& J) {
  return std::all_of(J.valuePtr(), J.valuePtr() + J.nonZeros(), [](double x) { return std::isfinite(x); });
}

}  // namespace

void IdaSettings::validate(Index n) const {
  require(rtol > 0.0 && std::isfinite(rtol), "rtol", "must be positive and finite", rtol);
  sundials::absolute_tolerances(atol_q, atol_v, n, "IdaSettings");
  require(max_order >= 1 && max_order <= 5, "max_order", "must be in 1..5", max_order);
  require(max_step >= 0.0 && std::isfinite(max_step), "max_step", "must be >= 0 (0 = no limit) and finite",
          max_step);
  require(initial_step >= 0.0 && std::isfinite(initial_step), "initial_step",
          "must be >= 0 (0 = IDA's estimate) and finite", initial_step);
  require(max_num_steps >= 1, "max_num_steps", "must be at least 1", static_cast<double>(max_num_steps));
  require(max_nonlinear_iterations >= 1, "max_nonlinear_iterations", "must be at least 1",
          max_nonlinear_iterations);
  require(nonlinear_convergence > 0.0 && nonlinear_convergence <= 1.0, "nonlinear_convergence", "must be in (0, 1]",
          nonlinear_convergence);
  require(jacobian_cj_change > 0.0 && jacobian_cj_change < 1.0, "jacobian_cj_change", "must be in (0, 1)",
          jacobian_cj_change);
  require(acceleration_tolerance > 0.0 && std::isfinite(acceleration_tolerance), "acceleration_tolerance",
          "must be positive and finite", acceleration_tolerance);
  require(max_acceleration_iterations >= 1, "max_acceleration_iterations", "must be at least 1",
          max_acceleration_iterations);
}

// The C entry points; each finds its integrator in IDA's user data and keeps exceptions out of IDA.
struct IdaIntegrator::Callbacks {
  static IdaIntegrator& of(void* user_data) { return *static_cast<IdaIntegrator*>(user_data); }

  static int residual(realtype t, N_Vector yy, N_Vector yp, N_Vector rr, void* user_data) {
    IdaIntegrator& self = of(user_data);
    return self.diagnostics_.guard("the residual callback", t, [&] { return self.residual(t, yy, yp, rr); });
  }
  static int jacobian(realtype t, realtype c_j, N_Vector yy, N_Vector yp, N_Vector /*rr*/, SUNMatrix J,
                      void* user_data, N_Vector, N_Vector, N_Vector) {
    IdaIntegrator& self = of(user_data);
    return self.diagnostics_.guard("the Jacobian callback", t,
                                   [&] { return self.jacobian(t, c_j, yy, yp, J); });
  }
  static int events(realtype t, N_Vector yy, N_Vector yp, realtype* g, void* user_data) {
    IdaIntegrator& self = of(user_data);
    return self.diagnostics_.guard("the event callback", t, [&] { return self.events(t, yy, yp, g); });
  }
};

IdaIntegrator::IdaIntegrator(SecondOrderProblem& problem, const IdaSettings& settings)
    : problem_(problem),
      settings_(validated(settings, problem.size())),
      n_(problem.size()),
      algebraic_(problem.algebraic_rows()),
      num_events_(problem.num_events()),
      diagnostics_("IDA", &IDAGetReturnFlagName, &IDAGetLinReturnFlagName),
      accelerations_(problem, settings_.acceleration_tolerance, settings_.max_acceleration_iterations, false,
                     settings_.direct_solver) {
  if (n_ <= 0 || problem_.pattern().size() != n_)
    throw std::invalid_argument("IDA: the problem's size and its pattern's must agree and be positive (size " +
                                std::to_string(n_) + ", pattern " + std::to_string(problem_.pattern().size()) +
                                ")");
  if (!algebraic_.empty() && static_cast<Index>(algebraic_.size()) != n_)
    throw std::invalid_argument("IDA: algebraic_rows() must be empty or have the problem's size " +
                                std::to_string(n_));
  has_algebraic_rows_ = std::find(algebraic_.begin(), algebraic_.end(), true) != algebraic_.end();
  if (num_events_ < 0) throw std::invalid_argument("IDA: num_events() must not be negative");
  diagnostics_.set_problem(&problem_);

  context_ = sundials::make_context();
  y_ = sundials::make_vector(2 * n_, context_.get());
  yp_ = sundials::make_vector(2 * n_, context_.get());
  id_ = sundials::make_vector(2 * n_, context_.get());
  atol_ = sundials::make_vector(2 * n_, context_.get());
  values(atol_.get()) = sundials::absolute_tolerances(settings_.atol_q, settings_.atol_v, n_, "IdaSettings");
  // q and v differential, except v_i of an algebraic row i.
  auto id = values(id_.get());
  id.setOnes();
  for (Index i = 0; i < n_; ++i)
    if (has_algebraic_rows_ && algebraic_[static_cast<size_t>(i)]) id[n_ + i] = 0.0;

  const SparsePattern& pattern = problem_.pattern();
  if (settings_.linear_solver == IdaLinearSolver::reduced) {
    reduced_ = std::make_unique<ReducedLinearSolver>(context_.get(), pattern, ReducedLinearSolver::Form::ida,
                                                     settings_.direct_solver);
  } else {
    // Column j of q: c_j at row j, then R_q(:, j) at rows n + i; column j of v: -1 at row j, then
    // (R_v + c_j R_a)(:, j) at rows n + i.
    const std::vector<Index>& start = pattern.column_start();
    const std::vector<Index>& rows = pattern.row_index();
    full_column_start_.assign(static_cast<size_t>(2 * n_ + 1), 0);
    full_row_index_.clear();
    full_row_index_.reserve(static_cast<size_t>(2 * n_ + 2 * pattern.nonzeros()));
    for (Index half = 0; half < 2; ++half)
      for (Index j = 0; j < n_; ++j) {
        full_row_index_.push_back(j);
        for (Index k = start[j]; k < start[j + 1]; ++k) full_row_index_.push_back(n_ + rows[k]);
        full_column_start_[half * n_ + j + 1] = static_cast<Index>(full_row_index_.size());
      }
    const auto nonzeros = static_cast<Index>(full_row_index_.size());
    full_matrix_ = sundials::make_sparse_matrix(2 * n_, 2 * n_, nonzeros, context_.get());
    full_solver_ = std::make_unique<sundials::CountingLinearSolver>(
        context_.get(), sundials::make_klu_solver(y_.get(), full_matrix_.get(), context_.get()));
    dR_dq_ = pattern.make_matrix();
    dR_dv_ = pattern.make_matrix();
  }

  q_.setZero(n_);
  v_.setZero(n_);
  a_.setZero(n_);
  q_work_.setZero(n_);
  v_work_.setZero(n_);
  a_work_.setZero(n_);
  r_work_.setZero(n_);
  g_work_.setZero(num_events_);
}

IdaIntegrator::~IdaIntegrator() = default;

bool IdaIntegrator::uses_calc_ic() const { return has_algebraic_rows_ || settings_.calc_ic; }

void IdaIntegrator::create(double t0) {
  ida_.reset(IDACreate(context_.get()));
  if (!ida_) throw IntegrationError("IDA: IDACreate failed", t0);
  void* mem = ida_.get();
  const auto& d = diagnostics_;
  d.check(IDASetErrHandlerFn(mem, &sundials::Diagnostics::handle_error, &diagnostics_), "IDASetErrHandlerFn", t0);
  d.check(IDAInit(mem, &Callbacks::residual, t0, y_.get(), yp_.get()), "IDAInit", t0);
  d.check(IDASetUserData(mem, this), "IDASetUserData", t0);
  d.check(IDASVtolerances(mem, settings_.rtol, atol_.get()), "IDASVtolerances", t0);
  d.check(IDASetMaxOrd(mem, settings_.max_order), "IDASetMaxOrd", t0);
  d.check(IDASetMaxNumSteps(mem, settings_.max_num_steps), "IDASetMaxNumSteps", t0);
  d.check(IDASetMaxNonlinIters(mem, settings_.max_nonlinear_iterations), "IDASetMaxNonlinIters", t0);
  d.check(IDASetNonlinConvCoef(mem, settings_.nonlinear_convergence), "IDASetNonlinConvCoef", t0);
  d.check(IDASetDeltaCjLSetup(mem, settings_.jacobian_cj_change), "IDASetDeltaCjLSetup", t0);
  if (settings_.max_step > 0.0) d.check(IDASetMaxStep(mem, settings_.max_step), "IDASetMaxStep", t0);
  if (settings_.initial_step > 0.0) d.check(IDASetInitStep(mem, settings_.initial_step), "IDASetInitStep", t0);
  if (uses_calc_ic()) d.check(IDASetId(mem, id_.get()), "IDASetId", t0);
  if (reduced_)
    d.check_linear_solver(IDASetLinearSolver(mem, reduced_->solver(), reduced_->matrix()), "IDASetLinearSolver",
                          t0);
  else
    d.check_linear_solver(IDASetLinearSolver(mem, full_solver_->solver(), full_matrix_.get()),
                          "IDASetLinearSolver", t0);
  d.check_linear_solver(IDASetJacFn(mem, &Callbacks::jacobian), "IDASetJacFn", t0);
  if (num_events_ > 0) d.check(IDARootInit(mem, num_events_, &Callbacks::events), "IDARootInit", t0);
  created_ = true;
}

void IdaIntegrator::initialise(double t0, const Eigen::VectorXd& q0, const Eigen::VectorXd& v0) {
  sundials::WallClock clock(statistics_.wall_time);
  if (q0.size() != n_ || v0.size() != n_)
    throw std::invalid_argument("IDA: q0 and v0 must have the problem's size " + std::to_string(n_));
  if (!std::isfinite(t0) || !q0.allFinite() || !v0.allFinite())
    throw std::invalid_argument("IDA: t0, q0 and v0 must be finite");
  initialised_ = false;
  stopped_ = false;
  accelerations_.refresh();
  try {
    start(t0, q0, v0);
  } catch (...) {
    refresh_statistics();
    throw;
  }
  initialised_ = true;
  refresh_statistics();
  problem_.accept_state(t_, q_, v_, a_);
}

// (Re)starts IDA at t from q, v with consistent v' = a: by Newton on R(t, q, v, a) = 0, or by IDACalcIC
// (which may also change the algebraic v_i).
void IdaIntegrator::start(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  diagnostics_.clear();
  auto y = values(y_.get());
  auto yp = values(yp_.get());
  y.head(n_) = q;
  y.tail(n_) = v;
  yp.head(n_) = v;
  a_work_ = a_.allFinite() ? a_ : Eigen::VectorXd::Zero(n_);
  if (!uses_calc_ic()) {
    q_work_ = q;
    v_work_ = v;
    const NewtonReport report = accelerations_.solve(t, q_work_, v_work_, a_work_, work_);
    if (!report.converged()) throw diagnostics_.error(accelerations_.describe(report, t), t);
  }
  yp.tail(n_) = a_work_;
  if (!created_) {
    create(t);
  } else {
    add_finished_segment();
    diagnostics_.check(IDAReInit(ida_.get(), t, y_.get(), yp_.get()), "IDAReInit", t);
  }
  if (uses_calc_ic()) {
    diagnostics_.check(IDACalcIC(ida_.get(), IDA_YA_YDP_INIT, t + calc_ic_horizon(t)), "IDACalcIC", t);
    diagnostics_.check(IDAGetConsistentIC(ida_.get(), y_.get(), yp_.get()), "IDAGetConsistentIC", t);
  }
  t_ = t;
  copy_state();
}

void IdaIntegrator::advance_to(double t_out) {
  if (!initialised_) throw std::logic_error("IDA: advance_to before a successful initialise");
  if (stopped_) throw std::logic_error("IDA: the run was stopped by an event at t = " + seconds(t_));
  if (!(t_out >= t_) || !std::isfinite(t_out)) {
    char text[160];
    std::snprintf(text, sizeof text, "IDA: t_out = %.17g s is before the current time %.17g s", t_out, t_);
    throw std::invalid_argument(text);
  }
  sundials::WallClock clock(statistics_.wall_time);
  void* mem = ida_.get();
  try {
    while (t_ < t_out) {
      diagnostics_.clear();
      diagnostics_.check(IDASetStopTime(mem, t_out), "IDASetStopTime", t_);
      double t_reached = t_;
      const int flag = IDASolve(mem, t_out, &t_reached, y_.get(), yp_.get(), IDA_NORMAL);
      if (flag < 0) {
        t_ = t_reached;  // IDA returns its last successful step
        copy_state();
        diagnostics_.fail(flag, "IDASolve", t_reached);
      }
      copy_state();
      if (flag == IDA_ROOT_RETURN) {
        t_ = t_reached;
        if (handle_roots(t_reached)) break;
        continue;
      }
      // IDA_SUCCESS or IDA_TSTOP_RETURN: IDA returns tret = tstop exactly, with y interpolated there.
      t_ = t_out;
    }
  } catch (...) {
    refresh_statistics();
    throw;
  }
  refresh_statistics();
  problem_.accept_state(t_, q_, v_, a_);
}

// The problem's handler at located roots; true if it stopped the run.
bool IdaIntegrator::handle_roots(double t_event) {
  std::vector<int> found(static_cast<size_t>(num_events_), 0);
  diagnostics_.check(IDAGetRootInfo(ida_.get(), found.data()), "IDAGetRootInfo", t_event);
  std::vector<int> which, direction;
  for (int k = 0; k < num_events_; ++k)
    if (found[static_cast<size_t>(k)] != 0) {
      which.push_back(k);
      direction.push_back(found[static_cast<size_t>(k)] > 0 ? 1 : -1);
    }
  Eigen::VectorXd q = q_, v = v_;
  switch (problem_.handle_events(t_event, which, direction, q, v)) {
    case EventAction::continue_integration:
      return false;
    case EventAction::stop:
      stopped_ = true;
      return true;
    case EventAction::reinitialise:
      if (!q.allFinite() || !v.allFinite() || q.size() != n_ || v.size() != n_)
        throw diagnostics_.error("the event handler returned a state that is not finite or of the wrong size at t = " +
                                     seconds(t_event),
                                 t_event);
      start(t_event, q, v);
      return false;
  }
  return false;
}

void IdaIntegrator::copy_state() {
  auto y = values(y_.get());
  auto yp = values(yp_.get());
  q_ = y.head(n_);
  v_ = y.tail(n_);
  a_ = yp.tail(n_);
}

void IdaIntegrator::add_finished_segment() {
  void* mem = ida_.get();
  long count = 0;
  if (IDAGetNumSteps(mem, &count) == IDA_SUCCESS) finished_.steps += count;
  if (IDAGetNumNonlinSolvIters(mem, &count) == IDA_SUCCESS) finished_.newton_iterations += count;
  if (IDAGetNumNonlinSolvConvFails(mem, &count) == IDA_SUCCESS) finished_.newton_failures += count;
  if (IDAGetNumErrTestFails(mem, &count) == IDA_SUCCESS) finished_.error_test_failures += count;
}

void IdaIntegrator::refresh_statistics() {
  SolverStatistics ida = finished_;
  if (created_) {
    void* mem = ida_.get();
    long count = 0;
    if (IDAGetNumSteps(mem, &count) == IDA_SUCCESS) ida.steps += count;
    if (IDAGetNumNonlinSolvIters(mem, &count) == IDA_SUCCESS) ida.newton_iterations += count;
    if (IDAGetNumNonlinSolvConvFails(mem, &count) == IDA_SUCCESS) ida.newton_failures += count;
    if (IDAGetNumErrTestFails(mem, &count) == IDA_SUCCESS) ida.error_test_failures += count;
  }
  statistics_.steps = ida.steps;
  statistics_.newton_iterations = ida.newton_iterations;
  statistics_.newton_failures = ida.newton_failures;
  statistics_.error_test_failures = ida.error_test_failures;
  statistics_.residual_evaluations = work_.residual_evaluations;
  statistics_.jacobian_evaluations = work_.jacobian_evaluations;
  // Each setup of the full solver is one KLU factorisation (SUNLinSol_KLU refactors).
  statistics_.linear_solves = work_.linear_solves + (reduced_ ? reduced_->solves() : full_solver_->solves());
  statistics_.factorizations = work_.factorizations + (reduced_ ? reduced_->factorizations() : full_solver_->setups());
}

double IdaIntegrator::last_step() const {
  double h = 0.0;
  if (created_ && IDAGetLastStep(ida_.get(), &h) != IDA_SUCCESS) return 0.0;
  return h;
}

int IdaIntegrator::current_order() const {
  int order = 0;
  if (created_ && IDAGetCurrentOrder(ida_.get(), &order) != IDA_SUCCESS) return 0;
  return order;
}

void IdaIntegrator::load(N_Vector yy, N_Vector yp) {
  const auto y = values(yy);
  q_work_ = y.head(n_);
  v_work_ = y.tail(n_);
  a_work_ = values(yp).tail(n_);
}

// F = [q' - v; R(t, q, v, v')].
int IdaIntegrator::residual(double t, N_Vector yy, N_Vector yp, N_Vector rr) {
  load(yy, yp);
  ++work_.residual_evaluations;
  const Status status = problem_.residual(t, q_work_, v_work_, a_work_, r_work_);
  if (status != Status::ok) return diagnostics_.note_status(status, "residual", t, problem_);
  for (Index i = 0; i < n_; ++i)
    if (!std::isfinite(r_work_[i])) {
      char value[32];
      std::snprintf(value, sizeof value, "%g", r_work_[i]);
      diagnostics_.note_callback_failure("the residual of " + problem_.coordinate_name(static_cast<int>(i)) +
                                         " is not finite (" + value + ") at t = " + seconds(t));
      return -1;  // a problem that cannot be evaluated here says so by Status::recoverable
    }
  auto r = values(rr);
  r.head(n_) = values(yp).head(n_) - v_work_;
  r.tail(n_) = r_work_;
  return 0;
}

// dF/dy + c_j dF/dy' from R_q (1, 0, 0) and R_v + c_j R_a (0, 1, c_j).
int IdaIntegrator::jacobian(double t, double c_j, N_Vector yy, N_Vector yp, SUNMatrix J) {
  load(yy, yp);
  if (reduced_) reduced_->zero();
  SparseMatrix& dq = reduced_ ? reduced_->block(0) : dR_dq_;
  SparseMatrix& dv = reduced_ ? reduced_->block(1) : dR_dv_;
  if (!reduced_) {
    std::fill(dq.valuePtr(), dq.valuePtr() + dq.nonZeros(), 0.0);
    std::fill(dv.valuePtr(), dv.valuePtr() + dv.nonZeros(), 0.0);
  }
  ++work_.jacobian_evaluations;
  Status status = problem_.jacobian(t, q_work_, v_work_, a_work_, 1.0, 0.0, 0.0, dq);
  if (status != Status::ok) return diagnostics_.note_status(status, "Jacobian", t, problem_);
  ++work_.jacobian_evaluations;
  status = problem_.jacobian(t, q_work_, v_work_, a_work_, 0.0, 1.0, c_j, dv);
  if (status != Status::ok) return diagnostics_.note_status(status, "Jacobian", t, problem_);
  if (!finite_values(dq) || !finite_values(dv)) {
    diagnostics_.note_callback_failure("the problem's Jacobian is not finite at t = " + seconds(t));
    return -1;
  }
  if (reduced_)
    reduced_->assemble(c_j);
  else
    fill_full_matrix(J, c_j);
  return 0;
}

void IdaIntegrator::fill_full_matrix(SUNMatrix J, double c_j) const {
  std::copy(full_column_start_.begin(), full_column_start_.end(), SUNSparseMatrix_IndexPointers(J));
  std::copy(full_row_index_.begin(), full_row_index_.end(), SUNSparseMatrix_IndexValues(J));
  realtype* x = SUNSparseMatrix_Data(J);
  const Index* start = dR_dq_.outerIndexPtr();
  for (Index j = 0; j < n_; ++j) {
    Index q_at = full_column_start_[static_cast<size_t>(j)];
    Index v_at = full_column_start_[static_cast<size_t>(n_ + j)];
    x[q_at++] = c_j;
    x[v_at++] = -1.0;
    for (Index k = start[j]; k < start[j + 1]; ++k) {
      x[q_at++] = dR_dq_.valuePtr()[k];
      x[v_at++] = dR_dv_.valuePtr()[k];
    }
  }
}

int IdaIntegrator::events(double t, N_Vector yy, N_Vector yp, double* g) {
  load(yy, yp);
  const Status status = problem_.events(t, q_work_, v_work_, a_work_, g_work_);
  if (status != Status::ok) {
    diagnostics_.note_status(status, "event functions", t, problem_);
    return -1;  // IDA has no recoverable failure of the event functions
  }
  std::copy(g_work_.data(), g_work_.data() + num_events_, g);
  return 0;
}

}  // namespace floatdyn
