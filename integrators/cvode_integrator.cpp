#include "integrators/cvode_integrator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <cvode/cvode.h>
#include <cvode/cvode_ls.h>

namespace floatdyn {

namespace {

using sundials::seconds;
using sundials::values;

void require(bool condition, const char* setting, const std::string& rule, double value) {
  if (condition) return;
  char text[64];
  std::snprintf(text, sizeof text, " (got %.10g)", value);
  throw std::invalid_argument(std::string("CvodeSettings: ") + setting + " " + rule + text);
}

const CvodeSettings& validated(const CvodeSettings& settings, Index n) {
  settings.validate(n);
  return settings;
}

bool finite_values(const SparseMatrix& J) {
  return std::all_of(J.valuePtr(), J.valuePtr() + J.nonZeros(), [](double x) { return std::isfinite(x); });
}

// The algebraic rows of a problem, as a list of coordinate names for a message; empty if none.
std::string algebraic_row_names(const SecondOrderProblem& problem) {
  const std::vector<bool> algebraic = problem.algebraic_rows();
  std::string names;
  for (size_t i = 0; i < algebraic.size(); ++i)
    if (algebraic[i]) names += (names.empty() ? "" : ", ") + problem.coordinate_name(static_cast<int>(i));
  return names;
}

}  // namespace

void CvodeSettings::validate(Index n) const {
  require(rtol > 0.0 && std::isfinite(rtol), "rtol", "must be positive and finite", rtol);
  sundials::absolute_tolerances(atol_q, atol_v, n, "CvodeSettings");
  require(max_order >= 1 && max_order <= 5, "max_order", "must be in 1..5", max_order);
  require(max_step >= 0.0 && std::isfinite(max_step), "max_step", "must be >= 0 (0 = no limit) and finite",
          max_step);
  require(initial_step >= 0.0 && std::isfinite(initial_step), "initial_step",
          "must be >= 0 (0 = CVODE's estimate) and finite", initial_step);
  require(max_num_steps >= 1, "max_num_steps", "must be at least 1", static_cast<double>(max_num_steps));
  require(max_nonlinear_iterations >= 1, "max_nonlinear_iterations", "must be at least 1",
          max_nonlinear_iterations);
  require(nonlinear_convergence > 0.0 && nonlinear_convergence <= 1.0, "nonlinear_convergence", "must be in (0, 1]",
          nonlinear_convergence);
  require(acceleration_tolerance > 0.0 && std::isfinite(acceleration_tolerance), "acceleration_tolerance",
          "must be positive and finite", acceleration_tolerance);
  require(max_acceleration_iterations >= 1, "max_acceleration_iterations", "must be at least 1",
          max_acceleration_iterations);
}

// The C entry points; each finds its integrator in CVODE's user data and keeps exceptions out of CVODE.
struct CvodeIntegrator::Callbacks {
  static CvodeIntegrator& of(void* user_data) { return *static_cast<CvodeIntegrator*>(user_data); }

  static int right_hand_side(realtype t, N_Vector y, N_Vector ydot, void* user_data) {
    CvodeIntegrator& self = of(user_data);
    return self.diagnostics_.guard("the right-hand side callback", t,
                                   [&] { return self.right_hand_side(t, y, ydot); });
  }
  static int linear_system(realtype t, N_Vector y, N_Vector fy, SUNMatrix /*A*/, booleantype jok,
                           booleantype* jcur, realtype gamma, void* user_data, N_Vector, N_Vector, N_Vector) {
    CvodeIntegrator& self = of(user_data);
    return self.diagnostics_.guard("the linear-system callback", t,
                                   [&] { return self.linear_system(t, y, fy, jok != 0, jcur, gamma); });
  }
  static int events(realtype t, N_Vector y, realtype* g, void* user_data) {
    CvodeIntegrator& self = of(user_data);
    return self.diagnostics_.guard("the event callback", t, [&] { return self.events(t, y, g); });
  }
};

CvodeIntegrator::CvodeIntegrator(SecondOrderProblem& problem, const CvodeSettings& settings)
    : problem_(problem),
      settings_(validated(settings, problem.size())),
      n_(problem.size()),
      num_events_(problem.num_events()),
      diagnostics_("CVODE", &CVodeGetReturnFlagName, &CVodeGetLinReturnFlagName),
      accelerations_(problem, settings_.acceleration_tolerance, settings_.max_acceleration_iterations,
                     settings_.carry_acceleration_rate, settings_.direct_solver) {
  if (n_ <= 0 || problem_.pattern().size() != n_)
    throw std::invalid_argument("CVODE: the problem's size and its pattern's must agree and be positive (size " +
                                std::to_string(n_) + ", pattern " + std::to_string(problem_.pattern().size()) +
                                ")");
  const std::string algebraic = algebraic_row_names(problem_);
  if (!algebraic.empty())
    throw std::invalid_argument("CVODE cannot integrate a problem with algebraic rows (" + algebraic +
                                "): its right-hand side needs dR/da to be invertible; use IdaIntegrator");
  if (num_events_ < 0) throw std::invalid_argument("CVODE: num_events() must not be negative");
  diagnostics_.set_problem(&problem_);

  context_ = sundials::make_context();
  y_ = sundials::make_vector(2 * n_, context_.get());
  atol_ = sundials::make_vector(2 * n_, context_.get());
  values(atol_.get()) = sundials::absolute_tolerances(settings_.atol_q, settings_.atol_v, n_, "CvodeSettings");
  reduced_ = std::make_unique<ReducedLinearSolver>(context_.get(), problem_.pattern(),
                                                   ReducedLinearSolver::Form::cvode, settings_.direct_solver);
  q_.setZero(n_);
  v_.setZero(n_);
  a_.setZero(n_);
  q_work_.setZero(n_);
  v_work_.setZero(n_);
  a_work_.setZero(n_);
  a_guess_.setZero(n_);
  g_work_.setZero(num_events_);
}

CvodeIntegrator::~CvodeIntegrator() = default;

void CvodeIntegrator::create(double t0) {
  cvode_.reset(CVodeCreate(CV_BDF, context_.get()));
  if (!cvode_) throw IntegrationError("CVODE: CVodeCreate failed", t0);
  void* mem = cvode_.get();
  const auto& d = diagnostics_;
  d.check(CVodeSetErrHandlerFn(mem, &sundials::Diagnostics::handle_error, &diagnostics_), "CVodeSetErrHandlerFn",
          t0);
  d.check(CVodeInit(mem, &Callbacks::right_hand_side, t0, y_.get()), "CVodeInit", t0);
  d.check(CVodeSetUserData(mem, this), "CVodeSetUserData", t0);
  d.check(CVodeSVtolerances(mem, settings_.rtol, atol_.get()), "CVodeSVtolerances", t0);
  d.check(CVodeSetMaxOrd(mem, settings_.max_order), "CVodeSetMaxOrd", t0);
  d.check(CVodeSetMaxNumSteps(mem, settings_.max_num_steps), "CVodeSetMaxNumSteps", t0);
  d.check(CVodeSetMaxNonlinIters(mem, settings_.max_nonlinear_iterations), "CVodeSetMaxNonlinIters", t0);
  d.check(CVodeSetNonlinConvCoef(mem, settings_.nonlinear_convergence), "CVodeSetNonlinConvCoef", t0);
  if (settings_.max_step > 0.0) d.check(CVodeSetMaxStep(mem, settings_.max_step), "CVodeSetMaxStep", t0);
  if (settings_.initial_step > 0.0) d.check(CVodeSetInitStep(mem, settings_.initial_step), "CVodeSetInitStep", t0);
  d.check_linear_solver(CVodeSetLinearSolver(mem, reduced_->solver(), reduced_->matrix()), "CVodeSetLinearSolver",
                        t0);
  d.check_linear_solver(CVodeSetLinSysFn(mem, &Callbacks::linear_system), "CVodeSetLinSysFn", t0);
  if (num_events_ > 0) d.check(CVodeRootInit(mem, num_events_, &Callbacks::events), "CVodeRootInit", t0);
  created_ = true;
}

void CvodeIntegrator::initialise(double t0, const Eigen::VectorXd& q0, const Eigen::VectorXd& v0) {
  sundials::WallClock clock(statistics_.wall_time);
  if (q0.size() != n_ || v0.size() != n_)
    throw std::invalid_argument("CVODE: q0 and v0 must have the problem's size " + std::to_string(n_));
  if (!std::isfinite(t0) || !q0.allFinite() || !v0.allFinite())
    throw std::invalid_argument("CVODE: t0, q0 and v0 must be finite");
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

// (Re)starts CVODE at t from q, v, with a from R(t, q, v, a) = 0 (which also checks that it can be solved).
void CvodeIntegrator::start(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  diagnostics_.clear();
  auto y = values(y_.get());
  y.head(n_) = q;
  y.tail(n_) = v;
  if (!a_guess_.allFinite()) a_guess_.setZero();
  guess_known_ = previous_known_ = false;  // a restart (an event may have changed the state): no history
  guess_predictor_.reset();
  if (solve_accelerations(t, y_.get()) != 0)
    throw diagnostics_.error("no initial accelerations at t = " + seconds(t), t);
  if (!created_) {
    create(t);
  } else {
    add_finished_segment();
    diagnostics_.check(CVodeReInit(cvode_.get(), t, y_.get()), "CVodeReInit", t);
  }
  blocks_current_ = false;
  t_ = t;
  q_ = q;
  v_ = v;
  a_ = a_work_;
}

void CvodeIntegrator::advance_to(double t_out) {
  if (!initialised_) throw std::logic_error("CVODE: advance_to before a successful initialise");
  if (stopped_) throw std::logic_error("CVODE: the run was stopped by an event at t = " + seconds(t_));
  if (!(t_out >= t_) || !std::isfinite(t_out)) {
    char text[160];
    std::snprintf(text, sizeof text, "CVODE: t_out = %.17g s is before the current time %.17g s", t_out, t_);
    throw std::invalid_argument(text);
  }
  sundials::WallClock clock(statistics_.wall_time);
  void* mem = cvode_.get();
  try {
    while (t_ < t_out) {
      diagnostics_.clear();
      diagnostics_.check(CVodeSetStopTime(mem, t_out), "CVodeSetStopTime", t_);
      double t_reached = t_;
      const int flag = CVode(mem, t_out, y_.get(), &t_reached, CV_NORMAL);
      if (flag < 0) {
        t_ = t_reached;  // CVODE returns its last successful step
        const int code = solve_accelerations(t_reached, y_.get());
        q_ = q_work_;
        v_ = v_work_;
        if (code == 0) a_ = a_work_;
        diagnostics_.fail(flag, "CVode", t_reached);
      }
      if (flag == CV_ROOT_RETURN) {
        copy_state(t_reached);
        if (handle_roots(t_reached)) break;
        continue;
      }
      // CV_SUCCESS or CV_TSTOP_RETURN: CVODE returns tret = tstop exactly, with y interpolated there.
      copy_state(t_out);
    }
  } catch (...) {
    refresh_statistics();
    throw;
  }
  refresh_statistics();
  problem_.accept_state(t_, q_, v_, a_);
}

// The problem's handler at located roots; true if it stopped the run.
bool CvodeIntegrator::handle_roots(double t_event) {
  std::vector<int> found(static_cast<size_t>(num_events_), 0);
  diagnostics_.check(CVodeGetRootInfo(cvode_.get(), found.data()), "CVodeGetRootInfo", t_event);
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

// State at t from y, with a(t, q, v).
void CvodeIntegrator::copy_state(double t) {
  if (solve_accelerations(t, y_.get()) != 0)
    throw diagnostics_.error("no accelerations at the output t = " + seconds(t), t);
  t_ = t;
  q_ = q_work_;
  v_ = v_work_;
  a_ = a_work_;
}

void CvodeIntegrator::add_finished_segment() {
  void* mem = cvode_.get();
  long count = 0;
  if (CVodeGetNumSteps(mem, &count) == CV_SUCCESS) finished_.steps += count;
  if (CVodeGetNumNonlinSolvIters(mem, &count) == CV_SUCCESS) finished_.newton_iterations += count;
  if (CVodeGetNumNonlinSolvConvFails(mem, &count) == CV_SUCCESS) finished_.newton_failures += count;
  if (CVodeGetNumErrTestFails(mem, &count) == CV_SUCCESS) finished_.error_test_failures += count;
}

void CvodeIntegrator::refresh_statistics() {
  SolverStatistics cvode = finished_;
  if (created_) {
    void* mem = cvode_.get();
    long count = 0;
    if (CVodeGetNumSteps(mem, &count) == CV_SUCCESS) cvode.steps += count;
    if (CVodeGetNumNonlinSolvIters(mem, &count) == CV_SUCCESS) cvode.newton_iterations += count;
    if (CVodeGetNumNonlinSolvConvFails(mem, &count) == CV_SUCCESS) cvode.newton_failures += count;
    if (CVodeGetNumErrTestFails(mem, &count) == CV_SUCCESS) cvode.error_test_failures += count;
  }
  statistics_.steps = cvode.steps;
  statistics_.newton_iterations = cvode.newton_iterations;
  statistics_.newton_failures = cvode.newton_failures;
  statistics_.error_test_failures = cvode.error_test_failures;
  statistics_.residual_evaluations = work_.residual_evaluations;
  statistics_.jacobian_evaluations = work_.jacobian_evaluations;
  // With the solves and factorisations of M inside the right-hand sides.
  statistics_.linear_solves = work_.linear_solves + reduced_->solves();
  statistics_.factorizations = work_.factorizations + reduced_->factorizations();
}

double CvodeIntegrator::last_step() const {
  double h = 0.0;
  if (created_ && CVodeGetLastStep(cvode_.get(), &h) != CV_SUCCESS) return 0.0;
  return h;
}

int CvodeIntegrator::current_order() const {
  int order = 0;
  if (created_ && CVodeGetCurrentOrder(cvode_.get(), &order) != CV_SUCCESS) return 0;
  return order;
}

// The Newton start for a(t) into a_work_. At the time of the last right-hand side (CVODE's Newton iterations
// of one step) that one's a; at a later time (a new step) the accelerations of the last distinct times
// extrapolated to t, which makes the first correction small enough for the carried rate to end the solve
// with one residual where the last a needed two (the change of a over a step is far above the solve's
// tolerance); at an earlier time (a step retried shorter) the last a, the history restarting. Which start
// changes the number of residuals, not the answer (Newton's tolerance).
void CvodeIntegrator::guess_accelerations(double t) {
  a_work_ = a_guess_;
  if (!settings_.extrapolate_acceleration_guess || !guess_known_ || t == guess_t_) return;
  if (t < guess_t_) {
    guess_predictor_.reset();
    previous_known_ = false;
    return;
  }
  if (previous_known_)  // the "step" previous_t_ -> guess_t_ scores the orders (the weighting's beta is moot)
    guess_predictor_.accept(previous_a_, a_guess_, q_guess_, guess_t_ - previous_t_, 0.25);
  previous_a_ = a_guess_;
  previous_t_ = guess_t_;
  previous_known_ = true;
  guess_predictor_.predict(a_guess_, t - guess_t_, a_work_);
}

// q, v from y and a(t, q, v) into the work vectors; the callback code.
int CvodeIntegrator::solve_accelerations(double t, N_Vector y) {
  const auto values_y = values(y);
  q_work_ = values_y.head(n_);
  v_work_ = values_y.tail(n_);
  guess_accelerations(t);
  const NewtonReport report = accelerations_.solve(t, q_work_, v_work_, a_work_, work_);
  if (!report.converged()) {
    diagnostics_.note_callback_failure(accelerations_.describe(report, t));
    // Not evaluable (the problem said so), no convergence or a singular M may be cured by a smaller step;
    // a non-finite residual or Jacobian, or a fatal status, is the problem's verdict.
    switch (report.outcome) {
      case NewtonOutcome::fatal:
      case NewtonOutcome::non_finite_residual:
      case NewtonOutcome::non_finite_jacobian:
        return -1;
      default:
        return 1;
    }
  }
  a_guess_ = a_work_;
  q_guess_ = q_work_;
  guess_t_ = t;
  guess_known_ = true;
  return 0;
}

// y' = [v; a(t, q, v)].
int CvodeIntegrator::right_hand_side(double t, N_Vector y, N_Vector ydot) {
  const int code = solve_accelerations(t, y);
  if (code != 0) return code;
  auto f = values(ydot);
  f.head(n_) = v_work_;
  f.tail(n_) = a_work_;
  return 0;
}

// The reduced Newton matrix M + gamma R_v + gamma^2 R_q, with R_q (1, 0, 0), R_v (0, 1, 0) and M (0, 0, 1)
// evaluated afresh unless CVODE says the last ones will do.
int CvodeIntegrator::linear_system(double t, N_Vector y, N_Vector fy, bool jacobian_ok, int* jacobian_current,
                                   double gamma) {
  if (!jacobian_ok || !blocks_current_) {
    blocks_current_ = false;
    const auto values_y = values(y);
    q_work_ = values_y.head(n_);
    v_work_ = values_y.tail(n_);
    a_work_ = values(fy).tail(n_);
    reduced_->zero();
    const double coefficients[3][3] = {{1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {0.0, 0.0, 1.0}};
    for (int k = 0; k < 3; ++k) {
      ++work_.jacobian_evaluations;
      const double* c = coefficients[k];
      const Status status = problem_.jacobian(t, q_work_, v_work_, a_work_, c[0], c[1], c[2], reduced_->block(k));
      if (status != Status::ok) return diagnostics_.note_status(status, "Jacobian", t, problem_);
      if (!finite_values(reduced_->block(k))) {
        diagnostics_.note_callback_failure("the problem's Jacobian is not finite at t = " + seconds(t));
        return -1;
      }
    }
    blocks_current_ = true;
    *jacobian_current = 1;
    accelerations_.refresh();  // M moved with the state: the right-hand sides take a fresh one too
  } else {
    *jacobian_current = 0;
  }
  reduced_->assemble(gamma);
  return 0;
}

int CvodeIntegrator::events(double t, N_Vector y, double* g) {
  if (solve_accelerations(t, y) != 0) return -1;  // CVODE has no recoverable failure of the event functions
  const Status status = problem_.events(t, q_work_, v_work_, a_work_, g_work_);
  if (status != Status::ok) {
    diagnostics_.note_status(status, "event functions", t, problem_);
    return -1;
  }
  std::copy(g_work_.data(), g_work_.data() + num_events_, g);
  return 0;
}

}  // namespace floatdyn
