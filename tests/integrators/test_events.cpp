#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "analytic_problems.hpp"
#include "integrators/cvode_integrator.hpp"
#include "integrators/ida_integrator.hpp"

namespace floatdyn {
namespace {

using analytic::BouncingMass;
using analytic::ParabolicFollower;
using analytic::UndampedOscillator;

constexpr double pi = 3.14159265358979323846;

Eigen::VectorXd vector_of(std::initializer_list<double> values) {
  Eigen::VectorXd x(static_cast<Index>(values.size()));
  Index i = 0;
  for (double value : values) x[i++] = value;
  return x;
}

// As in test_ida.cpp: the global error allowed grows from 20 rtol at rtol = 1e-4 as (1e-4 / rtol)^(1/6).
double allowed_error(double rtol) { return 20.0 * rtol * std::pow(1e-4 / rtol, 1.0 / 6.0); }

// An integrator under test, made for a problem with rtol and absolute tolerances at the scales of q and v.
struct Method {
  std::string name;
  std::function<std::unique_ptr<TimeIntegrator>(SecondOrderProblem&, double rtol, double q_scale, double v_scale)>
      make;
};

std::vector<Method> methods() {
  const auto ida = [](IdaLinearSolver mode) {
    return [mode](SecondOrderProblem& problem, double rtol, double q_scale, double v_scale) {
      IdaSettings s;
      s.rtol = rtol;
      s.atol_q = {1e-2 * rtol * q_scale};
      s.atol_v = {1e-2 * rtol * v_scale};
      s.linear_solver = mode;
      return std::unique_ptr<TimeIntegrator>(std::make_unique<IdaIntegrator>(problem, s));
    };
  };
  const auto cvode = [](SecondOrderProblem& problem, double rtol, double q_scale, double v_scale) {
    CvodeSettings s;
    s.rtol = rtol;
    s.atol_q = {1e-2 * rtol * q_scale};
    s.atol_v = {1e-2 * rtol * v_scale};
    return std::unique_ptr<TimeIntegrator>(std::make_unique<CvodeIntegrator>(problem, s));
  };
  return {{"IDA full", ida(IdaLinearSolver::full)}, {"IDA reduced", ida(IdaLinearSolver::reduced)}, {"CVODE", cvode}};
}

bool stopped(const TimeIntegrator& integrator) {
  if (const auto* ida = dynamic_cast<const IdaIntegrator*>(&integrator)) return ida->stopped();
  return dynamic_cast<const CvodeIntegrator&>(integrator).stopped();
}

// ---------------------------------------------------------------------------------------------------
// A bouncing mass: reinitialise at each touchdown, stop at the tenth.

TEST(Events, BouncingMassTouchdownTimesFollowTheGeometricSeries) {
  const double g = 9.81, e = 0.8, h = 1.0, rtol = 1e-8;
  const int bounces = 10;
  for (const Method& method : methods()) {
    BouncingMass problem(g, e, bounces);
    const double u1 = std::sqrt(2.0 * g * h);
    auto integrator = method.make(problem, rtol, h, u1);
    integrator->initialise(0.0, vector_of({h}), vector_of({0.0}));
    integrator->advance_to(10.0);  // beyond the last bounce
    ASSERT_EQ(problem.touchdowns().size(), static_cast<size_t>(bounces)) << method.name;
    double worst_time = 0.0, worst_speed = 0.0;
    for (int k = 1; k <= bounces; ++k) {
      const double exact = problem.touchdown(h, k);
      const double speed = u1 * std::pow(e, k - 1);
      worst_time = std::max(worst_time, std::abs(problem.touchdowns()[k - 1] - exact) / exact);
      worst_speed = std::max(worst_speed, std::abs(problem.impact_speeds()[k - 1] - speed) / u1);
      EXPECT_NEAR(problem.touchdowns()[k - 1], exact, allowed_error(rtol) * exact) << method.name << ", bounce " << k;
      EXPECT_NEAR(problem.impact_speeds()[k - 1], speed, allowed_error(rtol) * u1) << method.name << ", bounce " << k;
    }
    std::printf("[ events   ] %-11s: 10 touchdowns, max relative error of t_k %.2e (%.1f rtol), of impact speed "
                "%.2e; steps %ld, Newton %ld\n",
                method.name.c_str(), worst_time, worst_time / rtol, worst_speed, integrator->statistics().steps,
                integrator->statistics().newton_iterations);
    // The tenth handler asked to stop: the run ends at that touchdown, on the support.
    EXPECT_TRUE(stopped(*integrator)) << method.name;
    EXPECT_EQ(integrator->time(), problem.touchdowns().back()) << method.name;
    EXPECT_NEAR(integrator->q()[0], 0.0, 1e-6) << method.name;
    EXPECT_THROW(integrator->advance_to(11.0), std::logic_error) << method.name;
  }
}

// Outputs every 0.05 s between bounces stay exact, the mass never goes through the support, and the work
// counters keep growing across the restarts (IDAReInit / CVodeReInit reset SUNDIALS' own).
TEST(Events, OutputsBetweenEventsAreExactAndCountersAccumulate) {
  const double g = 9.81, e = 0.8, h = 1.0, rtol = 1e-6;
  for (const Method& method : methods()) {
    BouncingMass problem(g, e, 1000);
    auto integrator = method.make(problem, rtol, h, std::sqrt(2.0 * g * h));
    integrator->initialise(0.0, vector_of({h}), vector_of({0.0}));
    long steps = 0;
    for (int k = 1; k <= 60; ++k) {  // to 3 s
      const double t = 0.05 * k;
      integrator->advance_to(t);
      EXPECT_EQ(integrator->time(), t) << method.name;
      EXPECT_GT(integrator->q()[0], -1e-6) << method.name << " at t = " << t;
      EXPECT_GE(integrator->statistics().steps, steps) << method.name;
      steps = integrator->statistics().steps;
    }
    int n = 0;  // touchdowns before 3 s
    while (problem.touchdown(h, n + 1) <= 3.0) ++n;
    EXPECT_EQ(problem.touchdowns().size(), static_cast<size_t>(n)) << method.name;
    // Height at 3 s: in flight since touchdown n, launched at e^n u1.
    const double tau = 3.0 - problem.touchdown(h, n), launch = std::pow(e, n) * std::sqrt(2.0 * g * h);
    EXPECT_NEAR(integrator->q()[0], launch * tau - 0.5 * g * tau * tau, allowed_error(rtol) * h) << method.name;
    EXPECT_GT(steps, n) << method.name;
  }
}

// ---------------------------------------------------------------------------------------------------
// Events that only observe: zero crossings of an oscillator, located without disturbing it.

class CrossingObserver : public UndampedOscillator {
 public:
  explicit CrossingObserver(double omega) : UndampedOscillator(omega) {}
  int num_events() const override { return 1; }
  Status events(double, const Eigen::VectorXd& q, const Eigen::VectorXd&, const Eigen::VectorXd&,
                Eigen::VectorXd& g) override {
    g[0] = q[0];
    return Status::ok;
  }
  EventAction handle_events(double t, const std::vector<int>&, const std::vector<int>& direction, Eigen::VectorXd&,
                            Eigen::VectorXd&) override {
    crossings_.push_back(t);
    directions_.push_back(direction[0]);
    return EventAction::continue_integration;
  }
  std::vector<double> crossings_;
  std::vector<int> directions_;
};

TEST(Events, ObservedZeroCrossingsAreLocatedAndLeaveTheSolutionAlone) {
  const double omega = 2.0 * pi, rtol = 1e-8;
  for (const Method& method : methods()) {
    CrossingObserver problem(omega);
    auto integrator = method.make(problem, rtol, 1.0, omega);
    integrator->initialise(0.0, vector_of({1.0}), vector_of({0.0}));
    integrator->advance_to(1.1);
    // q = cos(omega t) crosses zero at t_k = (k - 1/2) / 2, falling first.
    ASSERT_EQ(problem.crossings_.size(), 2u) << method.name;
    for (int k = 1; k <= 2; ++k) {
      EXPECT_NEAR(problem.crossings_[k - 1], (k - 0.5) / 2.0, allowed_error(rtol)) << method.name;
      EXPECT_EQ(problem.directions_[k - 1], k == 1 ? -1 : 1) << method.name;
    }
    EXPECT_NEAR(integrator->q()[0], std::cos(omega * 1.1), allowed_error(rtol)) << method.name;
    EXPECT_FALSE(stopped(*integrator));
  }
}

// ---------------------------------------------------------------------------------------------------
// A restart with an algebraic row (IDA): at the first zero crossing of q0 the handler halves v0, which
// makes v1 = 2 q0 v0 inconsistent only in principle (q0 = 0 there) but forces IDAReInit + IDACalcIC.

class KickedFollower : public ParabolicFollower {
 public:
  explicit KickedFollower(double omega) : ParabolicFollower(omega) {}
  int num_events() const override { return 1; }
  Status events(double, const Eigen::VectorXd& q, const Eigen::VectorXd&, const Eigen::VectorXd&,
                Eigen::VectorXd& g) override {
    g[0] = q[0];
    return Status::ok;
  }
  EventAction handle_events(double t, const std::vector<int>&, const std::vector<int>&, Eigen::VectorXd& q,
                            Eigen::VectorXd& v) override {
    if (kicked_at_ >= 0.0) return EventAction::continue_integration;
    kicked_at_ = t;
    q[0] = 0.0;
    v[0] *= 0.5;
    v[1] = 3.0;  // inconsistent on purpose: IDACalcIC must restore v1 = 2 q0 v0 = 0
    return EventAction::reinitialise;
  }
  double kicked_at_ = -1.0;
};

TEST(Events, ReinitialisationWithAnAlgebraicRowIsConsistent) {
  const double omega = 2.0 * pi, rtol = 1e-8, x0 = 0.8, y0 = 0.1;
  for (IdaLinearSolver mode : {IdaLinearSolver::full, IdaLinearSolver::reduced}) {
    KickedFollower problem(omega);
    IdaSettings s;
    s.rtol = rtol;
    s.atol_q = {1e-2 * rtol};
    s.atol_v = {1e-2 * rtol * omega};
    s.linear_solver = mode;
    IdaIntegrator integrator(problem, s);
    integrator.initialise(0.0, Eigen::Vector2d(x0, y0), Eigen::Vector2d(0.0, 0.0));
    integrator.advance_to(0.6);
    // q0 = x0 cos(omega t) first crosses zero at a quarter period, moving at -x0 omega; then at half speed.
    ASSERT_NEAR(problem.kicked_at_, 0.25, allowed_error(rtol));
    const double tau = 0.6 - problem.kicked_at_;
    const double q0 = -0.5 * x0 * std::sin(omega * tau), v0 = -0.5 * x0 * omega * std::cos(omega * tau);
    EXPECT_NEAR(integrator.q()[0], q0, allowed_error(rtol)) << static_cast<int>(mode);
    EXPECT_NEAR(integrator.v()[0], v0, allowed_error(rtol) * omega) << static_cast<int>(mode);
    EXPECT_NEAR(integrator.v()[1], 2.0 * integrator.q()[0] * integrator.v()[0], allowed_error(rtol) * omega);
    // q1 - q0^2 keeps its initial value y0 - x0^2 through the restart.
    EXPECT_NEAR(integrator.q()[1] - q0 * q0, y0 - x0 * x0, allowed_error(rtol)) << static_cast<int>(mode);
  }
}

}  // namespace
}  // namespace floatdyn
