#include "integrators/esdirk_integrator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include <arkode/arkode_butcher.h>
#include <arkode/arkode_butcher_dirk.h>

#include "integrators/initial_acceleration.hpp"
#include "integrators/sundials_support.hpp"

namespace floatdyn {

namespace {

constexpr double smallest_step_ratio = 1e-12;  // a step below this times max(1, |t|) s ends the run

using sundials::seconds;
using sundials::WallClock;

void require(bool condition, const char* setting, const char* rule, double value) {
  if (condition) return;
  char text[200];
  std::snprintf(text, sizeof text, "EsdirkSettings: %s %s (got %.10g)", setting, rule, value);
  throw std::invalid_argument(text);
}

// One value for every coordinate or one per coordinate, each positive and finite.
Eigen::VectorXd tolerances(const std::vector<double>& given, Index n, const char* setting) {
  if (given.size() != 1 && static_cast<Index>(given.size()) != n)
    throw std::invalid_argument(std::string("EsdirkSettings: ") + setting +
                                " must have one value or one per coordinate (" + std::to_string(n) + "), got " +
                                std::to_string(given.size()));
  Eigen::VectorXd out(n);
  for (Index i = 0; i < n; ++i) {
    const double value = given[given.size() == 1 ? 0 : static_cast<size_t>(i)];
    require(value > 0.0 && std::isfinite(value), setting, "must be positive and finite", value);
    out[i] = value;
  }
  return out;
}

// SUNDIALS 6.4's DIRK tables (arkode_butcher_dirk.h); only these names are passed to ARKODE, which prints an
// error of its own for a name it does not know.
constexpr const char* dirk_table_names[] = {
    "ARKODE_SDIRK_2_1_2",          "ARKODE_BILLINGTON_3_3_2",     "ARKODE_TRBDF2_3_3_2",
    "ARKODE_KVAERNO_4_2_3",        "ARKODE_ARK324L2SA_DIRK_4_2_3", "ARKODE_CASH_5_2_4",
    "ARKODE_CASH_5_3_4",           "ARKODE_SDIRK_5_3_4",          "ARKODE_KVAERNO_5_3_4",
    "ARKODE_ARK436L2SA_DIRK_6_3_4", "ARKODE_KVAERNO_7_4_5",        "ARKODE_ARK548L2SA_DIRK_8_4_5",
    "ARKODE_ARK437L2SA_DIRK_7_3_4", "ARKODE_ARK548L2SAb_DIRK_8_4_5", "ARKODE_ESDIRK324L2SA_4_2_3",
    "ARKODE_ESDIRK325L2SA_5_2_3",  "ARKODE_ESDIRK32I5L2SA_5_2_3", "ARKODE_ESDIRK436L2SA_6_3_4",
    "ARKODE_ESDIRK43I6L2SA_6_3_4", "ARKODE_QESDIRK436L2SA_6_3_4", "ARKODE_ESDIRK437L2SA_7_3_4",
    "ARKODE_ESDIRK547L2SA_7_4_5",  "ARKODE_ESDIRK547L2SA2_7_4_5"};

// ARKODE's table by name: "ESDIRK547L2SA2", "ARKODE_ESDIRK547L2SA2" or "ARKODE_ESDIRK547L2SA2_7_4_5" (with the
// stage and order suffix left out, the name that continues with it); null if there is none.
ARKodeButcherTable load_table(const std::string& method) {
  const std::string full = method.rfind("ARKODE_", 0) == 0 ? method : "ARKODE_" + method;
  for (const char* name : dirk_table_names)
    if (full == name || std::string(name).rfind(full + "_", 0) == 0) return ARKodeButcherTable_LoadDIRKByName(name);
  return nullptr;
}

}  // namespace

void EsdirkSettings::validate(Index n) const {
  require(rtol > 0.0 && std::isfinite(rtol), "rtol", "must be positive and finite", rtol);
  tolerances(atol_q, n, "atol_q");
  tolerances(atol_v, n, "atol_v");
  require(initial_step >= 0.0 && std::isfinite(initial_step), "initial_step", "must be >= 0 and finite", initial_step);
  require(max_step >= 0.0 && std::isfinite(max_step), "max_step", "must be >= 0 (0 = no limit) and finite", max_step);
  require(fixed_step >= 0.0 && std::isfinite(fixed_step), "fixed_step", "must be >= 0 (0 = adaptive) and finite",
          fixed_step);
  require(max_num_steps >= 1, "max_num_steps", "must be at least 1", static_cast<double>(max_num_steps));
  require(nonlinear_convergence > 0.0 && nonlinear_convergence <= 1.0, "nonlinear_convergence", "must be in (0, 1]",
          nonlinear_convergence);
  require(max_nonlinear_iterations >= 1, "max_nonlinear_iterations", "must be at least 1", max_nonlinear_iterations);
  require(jacobian_gamma_change > 0.0 && std::isfinite(jacobian_gamma_change), "jacobian_gamma_change",
          "must be positive and finite", jacobian_gamma_change);
  require(max_growth > 1.0 && std::isfinite(max_growth), "max_growth", "must be above 1 and finite", max_growth);
  require(growth_deadband >= 1.0 && growth_deadband <= max_growth, "growth_deadband", "must be in [1, max_growth]",
          growth_deadband);
}

// Stage i's equation R(t_i, Q, V, A) = 0 as a function of V (in units of the Newton scale w: x = V / w), with
// Q = qhat + h gamma V and A = (V - vhat) / (h gamma).
class EsdirkIntegrator::StageSystem final : public NonlinearSystem {
 public:
  StageSystem(SecondOrderProblem& problem, const Eigen::VectorXd& scale) : problem_(problem), scale_(scale) {
    const Index n = scale.size();
    x_.setZero(n);
    q_.setZero(n);
    v_.setZero(n);
    a_.setZero(n);
  }

  // The stage at t_n + c h with the known parts qhat, vhat and the first guess a_guess of A.
  void set(double t_n, double c_h, double h_gamma, const Eigen::VectorXd& q_hat, const Eigen::VectorXd& v_hat,
           const Eigen::VectorXd& a_guess) {
    instant_ = {t_n, c_h, 1.0};
    h_gamma_ = h_gamma;
    q_hat_ = &q_hat;
    v_hat_ = &v_hat;
    v_ = v_hat + h_gamma * a_guess;
    x_ = v_.cwiseQuotient(scale_);
    update_state();
  }

  Status residual(Eigen::VectorXd& r) override { return problem_.blended_residual(instant_, q_, v_, a_, r); }
  Status jacobian(SparseMatrix& J) override {
    const Status s = problem_.blended_jacobian(instant_, q_, v_, a_, h_gamma_, 1.0, 1.0 / h_gamma_, J);
    scale_columns(J);
    return s;
  }
  Status residual_and_jacobian(Eigen::VectorXd& r, SparseMatrix& J) override {
    const Status s =
        problem_.blended_residual_and_jacobian(instant_, q_, v_, a_, h_gamma_, 1.0, 1.0 / h_gamma_, r, J);
    scale_columns(J);
    return s;
  }
  void correct(const Eigen::VectorXd& dx) override {
    x_ += dx;
    v_ += dx.cwiseProduct(scale_);
    update_state();
  }
  const Eigen::VectorXd& unknowns() const override { return x_; }
  std::string coordinate_name(Index i) const override { return problem_.coordinate_name(static_cast<int>(i)); }
  std::string last_error() const override { return problem_.last_error(); }

  const Eigen::VectorXd& q() const { return q_; }
  const Eigen::VectorXd& v() const { return v_; }
  const Eigen::VectorXd& a() const { return a_; }

 private:
  void update_state() {
    q_ = *q_hat_ + h_gamma_ * v_;
    a_ = (v_ - *v_hat_) / h_gamma_;
  }
  // dR/dx = dR/dV diag(w).
  void scale_columns(SparseMatrix& J) const {
    for (Index k = 0; k < J.outerSize(); ++k)
      for (SparseMatrix::InnerIterator it(J, k); it; ++it) it.valueRef() *= scale_[k];
  }

  SecondOrderProblem& problem_;
  const Eigen::VectorXd& scale_;
  BlendedInstant instant_;
  double h_gamma_ = 1.0;
  const Eigen::VectorXd* q_hat_ = nullptr;
  const Eigen::VectorXd* v_hat_ = nullptr;
  Eigen::VectorXd x_, q_, v_, a_;
};

EsdirkIntegrator::EsdirkIntegrator(SecondOrderProblem& problem, const EsdirkSettings& settings)
    : problem_(problem), settings_(settings), n_(problem.size()) {
  if (n_ <= 0 || problem_.pattern().size() != n_)
    throw std::invalid_argument("ESDIRK: the problem's size and its pattern's must agree and be positive");
  settings_.validate(n_);
  if (problem_.num_events() != 0)
    throw std::invalid_argument("ESDIRK does not locate events (this problem has " +
                                std::to_string(problem_.num_events()) + "): use IDA or CVODE");
  for (const bool algebraic : problem_.algebraic_rows())
    if (algebraic) throw std::invalid_argument("ESDIRK cannot integrate a problem with algebraic rows: use IDA");

  ARKodeButcherTable table = load_table(settings_.method);
  if (table == nullptr)
    throw std::invalid_argument("EsdirkSettings: method \"" + settings_.method +
                                "\" is not one of SUNDIALS ARKODE's DIRK tables (e.g. ESDIRK547L2SA2, ESDIRK436L2SA)");
  stages_ = table->stages;
  order_ = table->q;
  embedded_order_ = table->p;
  A_.resize(stages_, stages_);
  b_.resize(stages_);
  c_.resize(stages_);
  d_.resize(stages_);
  for (int i = 0; i < stages_; ++i) {
    for (int j = 0; j < stages_; ++j) A_(i, j) = table->A[i][j];
    b_[i] = table->b[i];
    c_[i] = table->c[i];
    d_[i] = table->d != nullptr ? table->d[i] : 0.0;
  }
  const bool embedded = table->d != nullptr;
  ARKodeButcherTable_Free(table);
  // The form above needs: an explicit first stage, one diagonal, nothing above it, b the last row, an embedding.
  bool esdirk = embedded && stages_ >= 2 && A_(0, 0) == 0.0 && A_(1, 1) > 0.0;
  gamma_ = stages_ >= 2 ? A_(1, 1) : 0.0;
  for (int i = 0; i < stages_ && esdirk; ++i)
    for (int j = 0; j < stages_; ++j) {
      if (j > i && A_(i, j) != 0.0) esdirk = false;
      if (i > 0 && j == i && std::abs(A_(i, i) - gamma_) > 1e-14) esdirk = false;
    }
  for (int j = 0; j < stages_ && esdirk; ++j)
    if (std::abs(b_[j] - A_(stages_ - 1, j)) > 1e-14) esdirk = false;
  if (!esdirk)
    throw std::invalid_argument("EsdirkSettings: method \"" + settings_.method +
                                "\" is not a stiffly accurate ESDIRK with an embedding (explicit first stage, one "
                                "diagonal, b = the last row of A)");

  atol_q_ = tolerances(settings_.atol_q, n_, "atol_q");
  atol_v_ = tolerances(settings_.atol_v, n_, "atol_v");
  newton_scale_ = atol_v_ / settings_.rtol;
  NewtonSettings newton;
  newton.tolerance = settings_.nonlinear_convergence * settings_.rtol;
  newton.max_iterations = settings_.max_nonlinear_iterations;
  newton.jacobian_update_interval = std::numeric_limits<int>::max();
  newton.reuse = {true, 0.25, 20 * stages_, true};
  newton.norm = NewtonNorm::rms;  // the error test's norm (error_norm)
  newton.direct_solver = settings_.direct_solver;
  newton_ = std::make_unique<NewtonSolver>(problem_.pattern(), newton);
  stage_system_ = std::make_unique<StageSystem>(problem_, newton_scale_);
  stage_v_.assign(static_cast<size_t>(stages_), Eigen::VectorXd::Zero(n_));
  stage_a_.assign(static_cast<size_t>(stages_), Eigen::VectorXd::Zero(n_));
  q_.setZero(n_);
  v_.setZero(n_);
  a_.setZero(n_);
  q_end_.setZero(n_);
}

EsdirkIntegrator::~EsdirkIntegrator() = default;

void EsdirkIntegrator::initialise(double t0, const Eigen::VectorXd& q0, const Eigen::VectorXd& v0) {
  WallClock clock(statistics_.wall_time);
  if (q0.size() != n_ || v0.size() != n_)
    throw std::invalid_argument("ESDIRK: q0 and v0 must have the problem's size " + std::to_string(n_));
  if (!std::isfinite(t0) || !q0.allFinite() || !v0.allFinite())
    throw std::invalid_argument("ESDIRK: t0, q0 and v0 must be finite");
  initialised_ = false;
  q_ = q0;
  v_ = v0;
  a_.setZero();
  t_ = t0;
  previous_known_ = false;
  newton_->invalidate_jacobian();
  InitialAccelerationSystem system(problem_, t0, q_, v_, a_);
  const NewtonReport report = newton_->solve(system, statistics_);
  newton_->invalidate_jacobian();
  jacobian_h_gamma_ = 0.0;
  if (!report.converged())
    throw IntegrationError("ESDIRK: initial acceleration from equilibrium: " +
                               describe_failure(report, system, "at t = " + seconds(t0)),
                           t0);
  h_next_ = first_step();
  initialised_ = true;
  problem_.accept_state(t_, q_, v_, a_);
}

double EsdirkIntegrator::first_step() const {
  double h = settings_.fixed_step > 0.0 ? settings_.fixed_step : settings_.initial_step > 0.0 ? settings_.initial_step : 1e-3;
  if (settings_.max_step > 0.0) h = std::min(h, settings_.max_step);
  return h;
}

void EsdirkIntegrator::advance_to(double t_out) {
  if (!initialised_) throw std::logic_error("ESDIRK: advance_to before a successful initialise");
  if (!(t_out >= t_) || !std::isfinite(t_out)) {
    char text[160];
    std::snprintf(text, sizeof text, "ESDIRK: t_out = %.17g s is before the current time %.17g s", t_out, t_);
    throw std::invalid_argument(text);
  }
  WallClock clock(statistics_.wall_time);
  const bool fixed = settings_.fixed_step > 0.0;
  const double exponent = -1.0 / (embedded_order_ + 1.0);
  long steps = 0;
  while (t_ < t_out) {
    const double remaining = t_out - t_;
    double h = h_next_;
    bool cut = false;  // the step was shortened to end at t_out (or to halve what is left)
    if (h >= remaining * (1.0 - 1e-12)) {
      h = remaining;
      cut = true;
    } else if (2.0 * h > remaining && !fixed) {
      h = 0.5 * remaining;
      cut = true;
    }
    double error = 0.0;
    for (;;) {
      const Attempt attempt = try_step(h, error);
      if (attempt == Attempt::accepted || fixed) {
        if (attempt == Attempt::newton_failed)
          throw IntegrationError("ESDIRK: " + last_failure_ + " with the fixed step; try a smaller fixed_step", t_);
        break;
      }
      if (attempt == Attempt::error_test_failed) {
        ++statistics_.error_test_failures;
        h *= std::clamp(0.9 * std::pow(error, exponent), 0.1, 0.9);
      } else {
        h *= 0.25;
      }
      cut = false;
      h_next_ = h;
      if (h < smallest_step_ratio * std::max(1.0, std::abs(t_)))
        throw IntegrationError("ESDIRK: the step fell below " + seconds(h) + " at t = " + seconds(t_) +
                                   (attempt == Attempt::newton_failed ? " (the stages' Newton does not converge; the last: " +
                                                                            last_failure_ + ")"
                                                                      : " (the local error test keeps failing)"),
                               t_);
    }
    const bool reaches_output = cut && h == remaining;
    accept_step();
    t_ = reaches_output ? t_out : t_ + h;
    problem_.accept_state(t_, q_, v_, a_);
    if (++steps > settings_.max_num_steps)
      throw IntegrationError("ESDIRK: more than max_num_steps (" + std::to_string(settings_.max_num_steps) +
                                 ") steps before t = " + seconds(t_out),
                             t_);
    if (fixed) continue;
    const double proposal =
        h * (error > 0.0 ? std::clamp(0.9 * std::pow(error, exponent), 0.2, settings_.max_growth) : settings_.max_growth);
    // A step cut short to end at an output says to shrink when even it was too long, and to grow past the step
    // it was cut from when its error allows (else, with outputs closer than two steps, every step would be cut
    // and the step would never grow: OC4 regular, output every 0.4 s, rtol 1e-3: 3001 steps of 0.2 s in 600 s).
    const double base = cut ? h_next_ : h;
    if (cut && proposal < base && proposal >= h) {
      // keep h_next_: the cut step neither needed shrinking nor allows more than h_next_
    } else {
      const double ratio = proposal / base;
      h_next_ = ratio >= 1.0 && ratio < settings_.growth_deadband ? base : proposal;
    }
    if (settings_.max_step > 0.0) h_next_ = std::min(h_next_, settings_.max_step);
  }
}

// The initial guess of stage i's acceleration: the values at the last three distinct times among the previous
// step's start, this step's start and stages 1..i-1, extrapolated (Lagrange) to t_n + c_i h.
void EsdirkIntegrator::guess_stage_acceleration(int i, double h, Eigen::VectorXd& a_guess) const {
  double times[3];
  const Eigen::VectorXd* values[3];
  int count = 0;
  for (int j = i - 1; j >= -1 && count < 3; --j) {
    const double t = j >= 0 ? t_ + c_[j] * h : previous_t_;
    if (j < 0 && !previous_known_) break;
    bool distinct = true;
    for (int k = 0; k < count; ++k)
      if (std::abs(t - times[k]) <= 1e-12 * h) distinct = false;
    if (!distinct) continue;
    times[count] = t;
    values[count] = j >= 0 ? &stage_a_[static_cast<size_t>(j)] : &previous_a_;
    ++count;
  }
  const double target = t_ + c_[i] * h;
  a_guess.setZero(n_);
  for (int k = 0; k < count; ++k) {
    double weight = 1.0;
    for (int m = 0; m < count; ++m)
      if (m != k) weight *= (target - times[m]) / (times[k] - times[m]);
    a_guess += weight * *values[k];
  }
}

EsdirkIntegrator::Attempt EsdirkIntegrator::try_step(double h, double& error) {
  const double h_gamma = h * gamma_;
  if (jacobian_h_gamma_ == 0.0 || std::abs(h_gamma / jacobian_h_gamma_ - 1.0) > settings_.jacobian_gamma_change) {
    newton_->invalidate_jacobian();
    jacobian_h_gamma_ = h_gamma;
  }
  stage_v_[0] = v_;
  stage_a_[0] = a_;
  Eigen::VectorXd a_guess(n_);
  for (int i = 1; i < stages_; ++i) {
    q_hat_ = q_;
    v_hat_ = v_;
    for (int j = 0; j < i; ++j) {
      if (A_(i, j) == 0.0) continue;
      q_hat_ += (h * A_(i, j)) * stage_v_[static_cast<size_t>(j)];
      v_hat_ += (h * A_(i, j)) * stage_a_[static_cast<size_t>(j)];
    }
    guess_stage_acceleration(i, h, a_guess);
    stage_system_->set(t_, c_[i] * h, h_gamma, q_hat_, v_hat_, a_guess);
    NewtonReport report = newton_->solve(*stage_system_, statistics_);
    if (!report.converged() && report.jacobian_reused && report.outcome != NewtonOutcome::fatal) {
      stage_system_->set(t_, c_[i] * h, h_gamma, q_hat_, v_hat_, a_guess);  // again with a fresh J
      jacobian_h_gamma_ = h_gamma;
      report = newton_->solve(*stage_system_, statistics_);
    }
    if (!report.converged()) {
      last_failure_ = describe_failure(report, *stage_system_, "at t = " + seconds(t_ + c_[i] * h));
      if (report.outcome == NewtonOutcome::fatal)  // the state stays the last accepted step's, at t_
        throw IntegrationError("ESDIRK: " + last_failure_ + " (in the step from t = " + seconds(t_) + ")", t_);
      newton_->invalidate_jacobian();
      jacobian_h_gamma_ = 0.0;
      return Attempt::newton_failed;
    }
    stage_v_[static_cast<size_t>(i)] = stage_system_->v();
    stage_a_[static_cast<size_t>(i)] = stage_system_->a();
  }
  q_end_ = stage_system_->q();
  error_q_.setZero(n_);
  error_v_.setZero(n_);
  for (int j = 0; j < stages_; ++j) {
    const double w = h * (b_[j] - d_[j]);
    if (w == 0.0) continue;
    error_q_ += w * stage_v_[static_cast<size_t>(j)];
    error_v_ += w * stage_a_[static_cast<size_t>(j)];
  }
  error = error_norm();
  return error <= 1.0 ? Attempt::accepted : Attempt::error_test_failed;
}

// WRMS norm of the error estimate over [q; v] with the weights 1 / (rtol max(|y_n|, |y_n+1|) + atol).
double EsdirkIntegrator::error_norm() const {
  const Eigen::VectorXd& v_end = stage_v_.back();
  const auto wq = (settings_.rtol * q_.cwiseAbs().cwiseMax(q_end_.cwiseAbs()) + atol_q_).array();
  const auto wv = (settings_.rtol * v_.cwiseAbs().cwiseMax(v_end.cwiseAbs()) + atol_v_).array();
  const double sum = (error_q_.array() / wq).square().sum() + (error_v_.array() / wv).square().sum();
  return std::sqrt(sum / (2.0 * static_cast<double>(n_)));
}

void EsdirkIntegrator::accept_step() {
  previous_a_ = a_;
  previous_t_ = t_;
  previous_known_ = true;
  q_.swap(q_end_);
  v_ = stage_v_.back();
  a_ = stage_a_.back();
  ++statistics_.steps;
}

}  // namespace floatdyn
