#include "integrators/newmark.hpp"

#include "integrators/initial_acceleration.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace floatdyn {

namespace {

// Step counts are exact in a double up to 2^53, and fit a long.
constexpr double max_step_count = 9.0e15;

// Adds the wall time of a scope to a counter, also when the scope is left by an exception.
class WallClock {
 public:
  explicit WallClock(double& total) : total_(total), start_(std::chrono::steady_clock::now()) {}
  ~WallClock() { total_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }
  WallClock(const WallClock&) = delete;
  WallClock& operator=(const WallClock&) = delete;

 private:
  double& total_;
  std::chrono::steady_clock::time_point start_;
};

std::string seconds(double t) {
  char text[64];
  std::snprintf(text, sizeof text, "%.10g s", t);
  return text;
}

void require(bool condition, const char* setting, const char* rule, double value) {
  if (condition) return;
  char text[200];
  std::snprintf(text, sizeof text, "NewmarkSettings: %s %s (got %.10g)", setting, rule, value);
  throw std::invalid_argument(text);
}

NewtonSettings newton_settings(const NewmarkSettings& s) {
  NewtonSettings settings;
  settings.tolerance = s.newton_tolerance;
  settings.max_iterations = s.max_newton_iterations;
  settings.jacobian_update_interval = s.reuse_jacobian ? std::numeric_limits<int>::max() : 1;
  settings.reuse = {s.reuse_jacobian, s.jacobian_max_rate, s.jacobian_max_age, s.carry_newton_rate};
  settings.direct_solver = s.direct_solver;
  return settings;
}

// Advice on what a user can change, for the failures of a time step that a setting may cure.
std::string hint(const NewtonReport& report) {
  switch (report.outcome) {
    case NewtonOutcome::not_converged:
    case NewtonOutcome::non_finite_correction:
      return "; try a smaller simulation.dt or a looser newton_tolerance";
    case NewtonOutcome::recoverable:
      return "; the step was halved as often as max_step_halvings allows";
    default:
      return {};
  }
}

// A failed solve that began with a J kept from an earlier step deserves a retry with a fresh J, unless
// it failed for good (fatal) or before the J was used (the residual at the predictor).
bool kept_jacobian_may_be_to_blame(const NewtonReport& report) {
  if (!report.jacobian_reused || report.outcome == NewtonOutcome::fatal) return false;
  const bool predictor_failed = report.iterations == 1 && (report.outcome == NewtonOutcome::non_finite_residual ||
                                                           report.outcome == NewtonOutcome::recoverable);
  return !predictor_failed;
}

}  // namespace

NewmarkSettings NewmarkSettings::hht(double alpha, double step) {
  NewmarkSettings s;
  s.step = step;
  s.alpha = alpha;
  s.gamma = 0.5 - alpha;
  s.beta = 0.25 * (1.0 - alpha) * (1.0 - alpha);
  return s;
}

void NewmarkSettings::validate() const {
  require(alpha >= -1.0 / 3.0 - 1e-12 && alpha <= 0.0, "alpha", "must be in [-1/3, 0]", alpha);
  require(step > 0.0 && std::isfinite(step), "step", "must be positive and finite", step);
  require(beta > 0.0 && std::isfinite(beta), "beta", "must be positive and finite", beta);
  require(gamma >= 0.5 && std::isfinite(gamma), "gamma", "must be at least 1/2", gamma);
  require(newton_tolerance > 0.0 && std::isfinite(newton_tolerance), "newton_tolerance",
          "must be positive and finite", newton_tolerance);
  require(max_newton_iterations >= 1, "max_newton_iterations", "must be at least 1", max_newton_iterations);
  require(jacobian_max_rate > 0.0 && jacobian_max_rate <= 0.5, "jacobian_max_rate", "must be in (0, 1/2]",
          jacobian_max_rate);
  require(jacobian_max_age >= 1, "jacobian_max_age", "must be at least 1", jacobian_max_age);
  require(max_step_halvings >= 0, "max_step_halvings", "must not be negative", max_step_halvings);
  require(predictor_max_order >= 0 && predictor_max_order <= AccelerationPredictor::max_order,
          "predictor_max_order", "must be in [0, 3]", predictor_max_order);
}

// The residual of one step as a function of q1, with v1 and a1 tied to q1 by the Newmark relations
// (d a1 / d q1 = 1 / (beta h^2), d v1 / d q1 = gamma / (beta h)), evaluated at the HHT instant.
class NewmarkIntegrator::StepSystem final : public NonlinearSystem {
 public:
  StepSystem(SecondOrderProblem& problem, const NewmarkSettings& settings, const Eigen::VectorXd& q0,
             const Eigen::VectorXd& v0, const Eigen::VectorXd& a0, Eigen::VectorXd& q1, Eigen::VectorXd& v1,
             Eigen::VectorXd& a1)
      : problem_(problem),
        beta_(settings.beta),
        gamma_(settings.gamma),
        alpha_(settings.alpha),
        q0_(q0),
        v0_(v0),
        a0_(a0),
        q1_(q1),
        v1_(v1),
        a1_(a1),
        q_alpha_(q0.size()),
        v_alpha_(q0.size()) {}

  // Predictor: a1 extrapolated from the last steps' accelerations (acceleration_predictor.hpp: the order,
  // 0 to 3, that predicted the recent steps best); q1 and v1 follow from the Newmark relations. Against
  // a1 = a0 the first correction is omega h times smaller with linear extrapolation and more steps converge
  // in one iteration (OC4 at h = 0.1 s: 12,474 residuals for 6,000 steps against 14,987); a higher order
  // helps where the motion is resolved (the tank deck at h = 5 ms: 1.73 residuals a step against 1.89 with
  // linear extrapolation). Newton's answer, within its tolerance, does not depend on it.
  void predict(double t_start, double h, const AccelerationPredictor& predictor) {
    t_start_ = t_start;
    h_ = h;
    predictor.predict(a0_, h, a1_);
    v1_ = v0_ + h * ((1.0 - gamma_) * a0_ + gamma_ * a1_);
    q1_ = q0_ + h * v0_ + (h * h) * ((0.5 - beta_) * a0_ + beta_ * a1_);
  }

  // R(t0 + (1 + alpha) h, (1 + alpha) q1 - alpha q0, (1 + alpha) v1 - alpha v0, a1), as a BlendedInstant so
  // that the problem blends its prescribed inputs as the state is blended.
  Status residual(Eigen::VectorXd& r) override {
    update_alpha_state();
    return problem_.blended_residual(instant(), q_alpha_, v_alpha_, a1_, r);
  }

  // dR/dq1 = (1 + alpha) dR/dq + (1 + alpha) gamma / (beta h) dR/dv + 1 / (beta h^2) dR/da.
  Status jacobian(SparseMatrix& J) override {
    update_alpha_state();
    return problem_.blended_jacobian(instant(), q_alpha_, v_alpha_, a1_, c_q(), c_v(), c_a(), J);
  }
  Status residual_and_jacobian(Eigen::VectorXd& r, SparseMatrix& J) override {
    update_alpha_state();
    return problem_.blended_residual_and_jacobian(instant(), q_alpha_, v_alpha_, a1_, c_q(), c_v(), c_a(), r, J);
  }

  void correct(const Eigen::VectorXd& dq) override {
    q1_ += dq;
    v1_ += (gamma_ / (beta_ * h_)) * dq;
    a1_ += (1.0 / (beta_ * h_ * h_)) * dq;
  }

  const Eigen::VectorXd& unknowns() const override { return q1_; }
  std::string coordinate_name(Index i) const override { return problem_.coordinate_name(static_cast<int>(i)); }
  std::string last_error() const override { return problem_.last_error(); }

 private:
  BlendedInstant instant() const { return {t_start_, h_, 1.0 + alpha_}; }
  double c_q() const { return 1.0 + alpha_; }
  double c_v() const { return (1.0 + alpha_) * gamma_ / (beta_ * h_); }
  double c_a() const { return 1.0 / (beta_ * h_ * h_); }
  void update_alpha_state() {
    q_alpha_ = (1.0 + alpha_) * q1_ - alpha_ * q0_;
    v_alpha_ = (1.0 + alpha_) * v1_ - alpha_ * v0_;
  }

  SecondOrderProblem& problem_;
  double beta_, gamma_, alpha_;
  double t_start_ = 0.0, h_ = 0.0;
  const Eigen::VectorXd &q0_, &v0_, &a0_;
  Eigen::VectorXd &q1_, &v1_, &a1_;
  Eigen::VectorXd q_alpha_, v_alpha_;
};

NewmarkIntegrator::NewmarkIntegrator(SecondOrderProblem& problem, const NewmarkSettings& settings)
    : problem_(problem), settings_(settings) {
  settings_.validate();
  predictor_ = AccelerationPredictor(settings_.predictor_max_order);
}

NewmarkIntegrator::~NewmarkIntegrator() = default;

std::string NewmarkIntegrator::name() const { return settings_.alpha == 0.0 ? "Newmark" : "HHT-alpha"; }

void NewmarkIntegrator::initialise(double t0, const Eigen::VectorXd& q0, const Eigen::VectorXd& v0) {
  WallClock clock(statistics_.wall_time);
  const Index n = problem_.size();
  if (q0.size() != n || v0.size() != n || problem_.pattern().size() != n)
    throw std::invalid_argument(name() + ": q0, v0 and the pattern must have the problem's size " +
                                std::to_string(n));
  if (!std::isfinite(t0)) throw std::invalid_argument(name() + ": t0 must be finite");
  initialised_ = false;
  if (!newton_ || q_.size() != n) {
    newton_ = std::make_unique<NewtonSolver>(problem_.pattern(), newton_settings(settings_));
    q1_.setZero(n);
    v1_.setZero(n);
    a1_.setZero(n);
    q_.resize(n);
    v_.resize(n);
    a_.resize(n);
    step_system_ = std::make_unique<StepSystem>(problem_, settings_, q_, v_, a_, q1_, v1_, a1_);
  }
  q_ = q0;
  v_ = v0;
  a_.setZero();
  predictor_.reset();
  t0_ = t0;
  t_ = t0;
  step_count_ = 0;

  newton_->invalidate_jacobian();
  InitialAccelerationSystem system(problem_, t0, q_, v_, a_);
  const NewtonReport report = newton_->solve(system, statistics_);
  newton_->invalidate_jacobian();
  jacobian_h_ = 0.0;
  if (!report.converged())
    throw IntegrationError(name() + ": initial acceleration from equilibrium: " +
                               describe_failure(report, system, "at t = " + seconds(t0)),
                           t0);
  initialised_ = true;
  problem_.accept_state(t_, q_, v_, a_);
}

void NewmarkIntegrator::advance_to(double t_out) {
  if (!initialised_) throw std::logic_error(name() + ": advance_to before a successful initialise");
  WallClock clock(statistics_.wall_time);
  const double h = settings_.step;
  const double steps = (t_out - t0_) / h;
  const double target = std::round(steps);
  if (!std::isfinite(steps) || std::abs(steps - target) > 1e-9) {
    char text[240];
    std::snprintf(text, sizeof text, "%s: t_out = %.17g s is not a multiple of the step h = %.10g s from t0 = %.10g s",
                  name().c_str(), t_out, h, t0_);
    throw std::invalid_argument(text);
  }
  if (target > max_step_count)
    throw std::invalid_argument(name() + ": t_out = " + seconds(t_out) + " is more steps away than a step count holds");
  if (target < static_cast<double>(step_count_))
    throw std::invalid_argument(name() + ": t_out = " + seconds(t_out) + " is before the current time " +
                                seconds(t_));
  const long last = static_cast<long>(target);
  while (step_count_ < last) {
    take_step(t_, h, 0);
    ++step_count_;
    t_ = t0_ + static_cast<double>(step_count_) * h;
  }
}

void NewmarkIntegrator::take_step(double t_start, double h, int depth) {
  const NewtonReport report = try_step(t_start, h);
  if (report.converged()) {
    accept_step(h);
    t_ = t_start + h;
    problem_.accept_state(t_, q_, v_, a_);
    return;
  }
  if (report.outcome == NewtonOutcome::recoverable && depth < settings_.max_step_halvings) {
    take_step(t_start, 0.5 * h, depth + 1);
    take_step(t_start + 0.5 * h, 0.5 * h, depth + 1);
    return;
  }
  const double t_end = t_start + h;
  throw IntegrationError(
      name() + ": " + describe_failure(report, *step_system_, "at t = " + seconds(t_end)) + hint(report), t_end);
}

NewtonReport NewmarkIntegrator::try_step(double t_start, double h) {
  if (h != jacobian_h_) {
    newton_->invalidate_jacobian();
    jacobian_h_ = h;
  }
  step_system_->predict(t_start, h, predictor_);
  NewtonReport report = newton_->solve(*step_system_, statistics_);
  if (!report.converged() && kept_jacobian_may_be_to_blame(report)) {
    // again, with a fresh Jacobian (the failed solve dropped the old one)
    step_system_->predict(t_start, h, predictor_);
    report = newton_->solve(*step_system_, statistics_);
  }
  return report;
}

void NewmarkIntegrator::accept_step(double h) {
  predictor_.accept(a_, a1_, q1_, h, settings_.beta);
  q_.swap(q1_);
  v_.swap(v1_);
  a_.swap(a1_);
  ++statistics_.steps;
}

}  // namespace floatdyn
