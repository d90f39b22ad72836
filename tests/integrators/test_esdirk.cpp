#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "analytic_problems.hpp"
#include "failing_problems.hpp"
#include "integrators/esdirk_integrator.hpp"

namespace floatdyn {
namespace {

using analytic::DampedOscillator;
using analytic::NonlinearSpringChain;
using analytic::ParabolicFollower;
using analytic::StiffTwoDof;
using analytic::VariableMassOscillator;

constexpr double pi = 3.14159265358979323846;

Eigen::VectorXd vector_of(std::initializer_list<double> values) {
  Eigen::VectorXd x(static_cast<Index>(values.size()));
  Index i = 0;
  for (double value : values) x[i++] = value;
  return x;
}

EsdirkSettings adaptive(double rtol, double scale = 1.0) {
  EsdirkSettings s;
  s.rtol = rtol;
  s.atol_q = {rtol * scale};
  s.atol_v = {rtol * scale};
  return s;
}

// Fixed steps with Newton converged to near rounding, |dV| <= 1e-13 (|V| + 1) (the order is the table's, not the
// Newton tolerance's).
EsdirkSettings fixed(double h, const std::string& method) {
  EsdirkSettings s = adaptive(1e-12);
  s.fixed_step = h;
  s.max_nonlinear_iterations = 10;  // a fixed step cannot be retried shorter
  s.method = method;
  return s;
}

double log2_ratio(double coarse, double fine) { return std::log2(coarse / fine); }

// ---------------------------------------------------------------------------------------------------
// Observed order under step halving: the damped oscillator against its closed form, the variable-mass oscillator
// (nonlinear in q, v and a) against the conservation of its energy.

struct Method {
  std::string name;
  int order;
};
const Method methods[] = {{"ESDIRK547L2SA2", 5}, {"ESDIRK436L2SA", 4}, {"ESDIRK325L2SA", 3}};

TEST(EsdirkOrder, DampedOscillatorHasTheTablesOrder) {
  DampedOscillator problem(2.0 * pi, 0.05);
  for (const Method& method : methods) {
    std::vector<double> errors;
    for (int steps : {10, 20, 40, 80}) {
      EsdirkIntegrator integrator(problem, fixed(1.0 / steps, method.name));
      EXPECT_EQ(integrator.order(), method.order);
      integrator.initialise(0.0, vector_of({1.0}), vector_of({0.5}));
      integrator.advance_to(1.0);
      const analytic::ExactState exact = problem.exact(1.0, 0.5, 1.0);
      errors.push_back(std::hypot(integrator.q()[0] - exact.q, (integrator.v()[0] - exact.v) / (2.0 * pi)));
      EXPECT_EQ(integrator.statistics().steps, steps);
    }
    std::printf("[ orders   ] damped oscillator, %-16s", method.name.c_str());
    for (size_t i = 0; i + 1 < errors.size(); ++i) std::printf(" %.3f", log2_ratio(errors[i], errors[i + 1]));
    std::printf("  (errors %.2e .. %.2e)\n", errors.front(), errors.back());
    // The last halvings are in the asymptotic range.
    EXPECT_NEAR(log2_ratio(errors[2], errors[3]), method.order, 0.3) << method.name;
  }
}

TEST(EsdirkOrder, VariableMassEnergyDriftHasTheTablesOrder) {
  VariableMassOscillator problem(2.0 * pi);
  const double e0 = problem.energy(1.0, 0.5);
  for (const Method& method : methods) {
    std::vector<double> drifts;
    for (int steps : {20, 40, 80, 160}) {
      EsdirkIntegrator integrator(problem, fixed(1.0 / steps, method.name));
      integrator.initialise(0.0, vector_of({1.0}), vector_of({0.5}));
      integrator.advance_to(1.0);
      drifts.push_back(std::abs(problem.energy(integrator.q()[0], integrator.v()[0]) - e0) / e0);
    }
    std::printf("[ orders   ] variable-mass energy, %-16s", method.name.c_str());
    for (size_t i = 0; i + 1 < drifts.size(); ++i) std::printf(" %.3f", log2_ratio(drifts[i], drifts[i + 1]));
    std::printf("  (drift %.2e .. %.2e)\n", drifts.front(), drifts.back());
    // L-stable methods dissipate: the drift falls at the method's order, or faster.
    EXPECT_GT(log2_ratio(drifts[2], drifts[3]), method.order - 0.3) << method.name;
  }
}

// ---------------------------------------------------------------------------------------------------
// Adaptive accuracy: the error follows rtol.

TEST(EsdirkAccuracy, DampedOscillatorErrorFollowsTheTolerance) {
  DampedOscillator problem(2.0 * pi, 0.05);
  double previous = 1.0;
  for (double rtol : {1e-4, 1e-6, 1e-8}) {
    EsdirkIntegrator integrator(problem, adaptive(rtol));
    integrator.initialise(0.0, vector_of({1.0}), vector_of({0.5}));
    integrator.advance_to(3.0);
    const analytic::ExactState exact = problem.exact(1.0, 0.5, 3.0);
    const double error = std::hypot(integrator.q()[0] - exact.q, (integrator.v()[0] - exact.v) / (2.0 * pi));
    std::printf("[ accuracy ] damped oscillator, rtol %.0e: error %.2e (%.1f rtol), %ld steps\n", rtol, error,
                error / rtol, integrator.statistics().steps);
    EXPECT_LT(error, 50.0 * rtol) << rtol;
    EXPECT_LT(error, previous / 10.0) << rtol;
    previous = error;
  }
}

// An undamped fast mode (omega_fast = 14,142 rad/s, 1e8 times stiffer than the slow one) that carries next to
// nothing (a velocity amplitude of 1.4e-9 m/s, below the tolerance; a line's element axial modes): BDF orders 3-5
// must keep omega_fast h inside their stability region, or that mode grows until the error test sees it, so IDA's
// step is bounded by ~1 / omega_fast; the L-stable ESDIRK takes its steps from the slow mode (0.71 rad/s) and damps
// the fast one. The slow mode is exact to the tolerance; the fast one's energy does not grow.
TEST(EsdirkStability, AnUndampedFastModeDoesNotBoundTheStep) {
  StiffTwoDof problem(1.0, 1.0e8);
  const Eigen::Vector2d slow = problem.modes().col(0), fast = problem.modes().col(1);
  const Eigen::Vector2d q0 = slow + 1e-13 * fast, v0 = 0.3 * slow;
  const double t_end = 2.0 * pi / problem.omega(0);
  EsdirkIntegrator integrator(problem, adaptive(1e-7));
  integrator.initialise(0.0, q0, v0);
  integrator.advance_to(t_end);
  const auto [q_exact, v_exact] = problem.exact(q0, v0, t_end);
  const double slow_error = std::hypot(slow.dot(integrator.q() - q_exact), slow.dot(integrator.v() - v_exact));
  const double fast_energy_0 = std::pow(problem.omega(1) * 1e-13, 2);
  const double fast_energy = std::pow(fast.dot(integrator.v()), 2) + std::pow(problem.omega(1) * fast.dot(integrator.q()), 2);
  std::printf("[ stability] undamped fast mode, omega h up to %.0f: %ld steps, slow-mode error %.2e, fast energy "
              "%.2e of its start\n", problem.omega(1) * integrator.next_step(), integrator.statistics().steps, slow_error,
              fast_energy / fast_energy_0);
  EXPECT_LT(integrator.statistics().steps, 400);  // one step per 1 / omega_fast would be 125,000
  EXPECT_LT(slow_error, 1e-5);
  EXPECT_LE(fast_energy, fast_energy_0);
}

// A nonlinear chain with a tridiagonal pattern and varying masses: the energy of the undamped chain is conserved to
// the tolerance.
TEST(EsdirkAccuracy, NonlinearChainConservesEnergyToTheTolerance) {
  NonlinearSpringChain problem(12, 1.0e4, 1.0e6, 0.0);
  const Eigen::VectorXd q0 = problem.arch(0.1), v0 = Eigen::VectorXd::Zero(12);
  const double e0 = problem.energy(q0, v0);
  for (double rtol : {1e-5, 1e-7}) {
    EsdirkIntegrator integrator(problem, adaptive(rtol, 0.1));
    integrator.initialise(0.0, q0, v0);
    integrator.advance_to(2.0);
    const double drift = std::abs(problem.energy(integrator.q(), integrator.v()) - e0) / e0;
    std::printf("[ accuracy ] nonlinear chain, rtol %.0e: |E - E0| / E0 = %.2e, %ld steps, %ld residuals\n", rtol, drift,
                integrator.statistics().steps, integrator.statistics().residual_evaluations);
    EXPECT_LT(drift, 100.0 * rtol) << rtol;
  }
}

// ---------------------------------------------------------------------------------------------------
// Interface.

TEST(Esdirk, OutputInstantsAreExactAndTheEndSolvesTheEquation) {
  DampedOscillator problem(2.0 * pi, 0.05);
  EsdirkIntegrator integrator(problem, adaptive(1e-8));
  EXPECT_EQ(integrator.name(), "ESDIRK");
  EXPECT_EQ(integrator.stages(), 7);
  integrator.initialise(0.1, vector_of({1.0}), vector_of({0.5}));
  double worst = 0.0;
  for (int k = 1; k <= 30; ++k) {
    const double t = 0.1 + k / 7.0;
    integrator.advance_to(t);
    EXPECT_EQ(integrator.time(), t) << k;
    const analytic::ExactState exact = problem.exact(1.0, 0.5, t - 0.1);
    worst = std::max(worst, std::abs(integrator.q()[0] - exact.q));
    // Stiffly accurate: the step's end is its last stage, where R = 0 (to the Newton tolerance).
    EXPECT_NEAR(integrator.a()[0], -0.2 * pi * integrator.v()[0] - 4.0 * pi * pi * integrator.q()[0], 1e-6) << k;
  }
  EXPECT_LT(worst, 1e-6);
  const SolverStatistics& s = integrator.statistics();
  EXPECT_GT(s.steps, 0);
  EXPECT_GE(s.newton_iterations, 6 * s.steps);  // six implicit stages a step
  EXPECT_GT(s.jacobian_evaluations, 0);
  EXPECT_LT(s.jacobian_evaluations, s.steps);  // one iteration matrix serves many stages and steps
  integrator.advance_to(integrator.time());
  EXPECT_THROW(integrator.advance_to(1.0), std::invalid_argument);
}

class OscillatorWithAnEvent : public DampedOscillator {
 public:
  OscillatorWithAnEvent() : DampedOscillator(1.0, 0.0) {}
  int num_events() const override { return 1; }
};

TEST(Esdirk, RefusesEventsAndAlgebraicRows) {
  const auto message = [](SecondOrderProblem& problem) {
    try {
      EsdirkIntegrator integrator(problem, EsdirkSettings{});
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  ParabolicFollower algebraic(1.0);
  EXPECT_NE(message(algebraic).find("algebraic rows"), std::string::npos) << message(algebraic);
  OscillatorWithAnEvent events;
  EXPECT_NE(message(events).find("does not locate events"), std::string::npos) << message(events);
}

TEST(Esdirk, ValidatesItsSettingsAndTable) {
  DampedOscillator problem(1.0, 0.1);
  const auto expect_rejected = [&](const EsdirkSettings& s, const std::string& text) {
    try {
      EsdirkIntegrator integrator(problem, s);
      ADD_FAILURE() << text << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
    }
  };
  EsdirkSettings s;
  s.rtol = 0.0;
  expect_rejected(s, "EsdirkSettings: rtol");
  s = EsdirkSettings{};
  s.atol_q = {1e-6, 1e-6};
  expect_rejected(s, "atol_q must have one value or one per coordinate");
  s = EsdirkSettings{};
  s.method = "ESDIRK999";
  expect_rejected(s, "is not one of SUNDIALS ARKODE's DIRK tables");
  s.method = "ARKODE_SDIRK_5_3_4";  // a DIRK with an implicit first stage
  expect_rejected(s, "is not a stiffly accurate ESDIRK");
  s = EsdirkSettings{};
  s.growth_deadband = 10.0;
  expect_rejected(s, "growth_deadband");
  s = EsdirkSettings{};
  s.method = "ARKODE_ESDIRK436L2SA_6_3_4";  // the full name works too
  EsdirkIntegrator full(problem, s);
  EXPECT_EQ(full.order(), 4);
}

// ---------------------------------------------------------------------------------------------------
// Failures: each a clear error, or a retry with a smaller step.

std::string failure_of(SecondOrderProblem& problem, const EsdirkSettings& settings, double t_end, double* time = nullptr) {
  EsdirkIntegrator integrator(problem, settings);
  integrator.initialise(0.0, vector_of({1.0}), vector_of({0.0}));
  try {
    integrator.advance_to(t_end);
  } catch (const IntegrationError& e) {
    std::printf("[ failure  ] %s\n", e.what());
    if (time != nullptr) *time = e.time();
    EXPECT_EQ(integrator.time(), e.time()) << "the state is the last accepted step's";
    return e.what();
  }
  return "no failure";
}

TEST(EsdirkFailure, NanResidualIsAClearError) {
  failing::NanResidual problem(0.25);
  double when = 0.0;
  const std::string what = failure_of(problem, adaptive(1e-6), 1.0, &when);
  EXPECT_NE(what.find("ESDIRK: the step fell below"), std::string::npos) << what;
  EXPECT_NE(what.find("the stages' Newton does not converge"), std::string::npos) << what;
  EXPECT_NE(what.find("not finite"), std::string::npos) << what;
  EXPECT_NE(what.find("platform.heave"), std::string::npos) << what;
  EXPECT_LE(when, 0.25);
  EXPECT_GT(when, 0.2);
}

TEST(EsdirkFailure, FatalStatusStopsWithTheProblemsExplanation) {
  failing::FatalAfter problem;
  const std::string what = failure_of(problem, adaptive(1e-6), 1.0);
  EXPECT_NE(what.find("ESDIRK: "), std::string::npos) << what;
  EXPECT_NE(what.find("mooring line 3 broke"), std::string::npos) << what;
}

TEST(EsdirkFailure, TooFewStepsIsAClearError) {
  analytic::UndampedOscillator problem(2.0 * pi);
  EsdirkSettings s = adaptive(1e-8);
  s.max_num_steps = 20;
  double when = 0.0;
  const std::string what = failure_of(problem, s, 10.0, &when);
  EXPECT_NE(what.find("more than max_num_steps (20) steps before t = 10 s"), std::string::npos) << what;
  EXPECT_GT(when, 0.0);
  EXPECT_LT(when, 10.0);
}

TEST(EsdirkFailure, RecoverableFailureIsRetriedWithASmallerStep) {
  failing::RecoverableOnce problem(0.3, 0.6);
  EsdirkIntegrator integrator(problem, adaptive(1e-8));
  integrator.initialise(0.0, vector_of({1.0}), vector_of({0.0}));
  integrator.advance_to(2.0);
  EXPECT_EQ(problem.refused(), 1);
  EXPECT_GE(integrator.statistics().newton_failures, 1);
  EXPECT_NEAR(integrator.q()[0], std::cos(2.0), 1e-6);
  EXPECT_NEAR(integrator.v()[0], -std::sin(2.0), 1e-6);
}

}  // namespace
}  // namespace floatdyn
