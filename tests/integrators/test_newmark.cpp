#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Dense>

#include "analytic_problems.hpp"
#include "integrators/newmark.hpp"
#include "integrators/newton_solver.hpp"

namespace floatdyn {
namespace {

using analytic::DampedOscillator;
using analytic::DuffingOscillator;
using analytic::StiffTwoDof;
using analytic::UndampedOscillator;

constexpr double pi = 3.14159265358979323846;

Eigen::VectorXd vector_of(std::initializer_list<double> values) {
  Eigen::VectorXd x(static_cast<Index>(values.size()));
  Index i = 0;
  for (double value : values) x[i++] = value;
  return x;
}

NewmarkSettings newmark(double step, double beta = 0.25, double gamma = 0.5) {
  NewmarkSettings s;
  s.step = step;
  s.beta = beta;
  s.gamma = gamma;
  return s;
}

NewmarkSettings with_step(NewmarkSettings s, double step) {
  s.step = step;
  return s;
}

struct State {
  Eigen::VectorXd q;
  Eigen::VectorXd v;
};

State run(SecondOrderProblem& problem, const NewmarkSettings& settings, const Eigen::VectorXd& q0,
          const Eigen::VectorXd& v0, double t_end) {
  NewmarkIntegrator integrator(problem, settings);
  integrator.initialise(0.0, q0, v0);
  integrator.advance_to(t_end);
  return {integrator.q(), integrator.v()};
}

// log2 of the ratios of successive errors under step halving.
std::vector<double> observed_orders(const std::vector<double>& errors) {
  std::vector<double> orders;
  for (size_t i = 0; i + 1 < errors.size(); ++i) orders.push_back(std::log2(errors[i] / errors[i + 1]));
  return orders;
}

void print_orders(const std::string& what, const std::vector<double>& errors) {
  std::printf("[ orders   ] %-44s", what.c_str());
  for (double p : observed_orders(errors)) std::printf(" %.4f", p);
  std::printf("   (errors %.3e .. %.3e)\n", errors.front(), errors.back());
}

// Error at t_end of a 1-DOF linear oscillator against its closed form, in the state norm
// sqrt(dq^2 + (dv / omega)^2), for steps h0, h0/2, ...
std::vector<double> oscillator_errors(DampedOscillator& problem, const NewmarkSettings& settings, double h0,
                                      int levels, double t_end) {
  const double q0 = 1.0, v0 = 0.5;
  const analytic::ExactState exact = problem.exact(q0, v0, t_end);
  std::vector<double> errors;
  double h = h0;
  for (int level = 0; level < levels; ++level, h /= 2.0) {
    const State s = run(problem, with_step(settings, h), vector_of({q0}), vector_of({v0}), t_end);
    errors.push_back(std::hypot(s.q[0] - exact.q, (s.v[0] - exact.v) / problem.omega()));
  }
  return errors;
}

struct Scheme {
  std::string name;
  NewmarkSettings settings;
};

std::vector<Scheme> second_order_schemes() {
  return {{"Newmark(1/4, 1/2)", newmark(0.01)},
          {"HHT(alpha = -0.1)", NewmarkSettings::hht(-0.1, 0.01)},
          {"HHT(alpha = -0.3)", NewmarkSettings::hht(-0.3, 0.01)}};
}

// ---------------------------------------------------------------------------------------------------
// Observed order of accuracy under step halving (closed forms).

TEST(NewmarkOrder, UndampedOscillatorIsSecondOrder) {
  UndampedOscillator problem(2.0 * pi);
  for (const Scheme& scheme : second_order_schemes()) {
    const std::vector<double> errors = oscillator_errors(problem, scheme.settings, 0.01, 4, 2.3);
    print_orders("undamped oscillator, " + scheme.name, errors);
    for (double p : observed_orders(errors)) EXPECT_NEAR(p, 2.0, 0.05) << scheme.name;
  }
}

TEST(NewmarkOrder, DampedOscillatorIsSecondOrder) {
  DampedOscillator problem(2.0 * pi, 0.05);
  for (const Scheme& scheme : second_order_schemes()) {
    const std::vector<double> errors = oscillator_errors(problem, scheme.settings, 0.01, 4, 2.3);
    print_orders("damped oscillator, " + scheme.name, errors);
    for (double p : observed_orders(errors)) EXPECT_NEAR(p, 2.0, 0.05) << scheme.name;
  }
}

TEST(NewmarkOrder, GammaAboveOneHalfIsFirstOrder) {
  const double gamma = 0.6;
  const NewmarkSettings settings = newmark(0.01, (gamma + 0.5) * (gamma + 0.5) / 4.0, gamma);
  UndampedOscillator undamped(2.0 * pi);
  DampedOscillator damped(2.0 * pi, 0.05);
  for (DampedOscillator* problem : {static_cast<DampedOscillator*>(&undamped), &damped}) {
    const std::vector<double> errors = oscillator_errors(*problem, settings, 0.01, 4, 2.3);
    print_orders("zeta = " + std::to_string(problem->zeta()) + ", Newmark(0.3025, 0.6)", errors);
    for (double p : observed_orders(errors)) {
      EXPECT_GE(p, 0.9);
      EXPECT_LE(p, 1.1);
    }
  }
}

// Duffing has no closed form: errors of h, h/2, h/4 against a reference run with h/64.
TEST(NewmarkOrder, DuffingOscillatorIsSecondOrderByRichardson) {
  DuffingOscillator problem;
  const double t_end = 5.0, h0 = 0.02;
  const Eigen::VectorXd q0 = vector_of({1.0}), v0 = vector_of({0.0});
  for (const Scheme& scheme : second_order_schemes()) {
    const State reference = run(problem, with_step(scheme.settings, h0 / 64.0), q0, v0, t_end);
    std::vector<double> errors;
    for (double h : {h0, h0 / 2.0, h0 / 4.0}) {
      const State s = run(problem, with_step(scheme.settings, h), q0, v0, t_end);
      errors.push_back(std::hypot(s.q[0] - reference.q[0], s.v[0] - reference.v[0]));
    }
    print_orders("Duffing, " + scheme.name, errors);
    for (double p : observed_orders(errors)) EXPECT_NEAR(p, 2.0, 0.05) << scheme.name;
  }
}

// Two masses with an off-diagonal (non-trivial) pattern and a resolved fast mode, against the modal
// closed form; every Newton iteration refactors the 2 x 2 matrix with KLU.
TEST(NewmarkOrder, StiffTwoDofIsSecondOrder) {
  StiffTwoDof problem(1.0, 1.0e4, 0.02, 1.0e-5);
  const Eigen::Vector2d q0(1.0, 1.01), v0(0.0, 0.3);
  const double t_end = 0.5;
  const auto [q_exact, v_exact] = problem.exact(q0, v0, t_end);
  for (const Scheme& scheme : second_order_schemes()) {
    std::vector<double> errors;
    for (double h : {1e-3, 5e-4, 2.5e-4, 1.25e-4}) {
      const State s = run(problem, with_step(scheme.settings, h), q0, v0, t_end);
      errors.push_back(std::sqrt((s.q - q_exact).squaredNorm() +
                                 (s.v - v_exact).squaredNorm() / (problem.omega(1) * problem.omega(1))));
    }
    print_orders("stiff 2-DOF, " + scheme.name, errors);
    for (double p : observed_orders(errors)) EXPECT_NEAR(p, 2.0, 0.05) << scheme.name;
  }
}

// ---------------------------------------------------------------------------------------------------
// Energy and numerical dissipation.

TEST(NewmarkEnergy, AverageAccelerationConservesTheEnergyOfALinearOscillator) {
  UndampedOscillator problem(2.0 * pi);
  NewmarkIntegrator integrator(problem, newmark(0.01));
  integrator.initialise(0.0, vector_of({1.0}), vector_of({0.5}));
  const double e0 = problem.energy(integrator.q()[0], integrator.v()[0]);
  double worst = 0.0;
  for (int n = 1; n <= 1000; ++n) {
    integrator.advance_to(n * 0.01);
    worst = std::max(worst, std::abs(problem.energy(integrator.q()[0], integrator.v()[0]) - e0) / e0);
  }
  std::printf("[ energy   ] Newmark(1/4, 1/2): max |E - E0| / E0 over 1000 steps = %.2e\n", worst);
  EXPECT_LT(worst, 1e-13);
}

// HHT's energy E = v^2 / 2 + omega^2 q^2 / 2 is not monotone from step to step (about half the steps of
// this run raise it by ~1e-6 relative: a1 satisfies the equation at the alpha instant, not at t1), but
// sampled once per period (100 steps) it decreases strictly.
TEST(NewmarkEnergy, HhtDissipatesMonotonicallyPeriodByPeriod) {
  UndampedOscillator problem(2.0 * pi);
  NewmarkIntegrator integrator(problem, NewmarkSettings::hht(-0.3, 0.01));
  integrator.initialise(0.0, vector_of({1.0}), vector_of({0.5}));
  const double e0 = problem.energy(integrator.q()[0], integrator.v()[0]);
  double previous = e0;
  for (int period = 1; period <= 10; ++period) {
    integrator.advance_to(period * 1.0);
    const double e = problem.energy(integrator.q()[0], integrator.v()[0]);
    EXPECT_LT(e, previous) << "period " << period;
    previous = e;
  }
  std::printf("[ energy   ] HHT(alpha = -0.3): E / E0 after 1000 steps = %.6f\n", previous / e0);
  EXPECT_LT(previous, e0 * (1.0 - 1e-4));  // far beyond round-off (Newmark above: ~1e-14)
}

// Energy of the fast mode of the stiff chain, E = (x'^2 + omega^2 x^2) / 2 with x = phi_fast^T q.
double fast_mode_energy(const StiffTwoDof& problem, const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  const Eigen::Vector2d phi = problem.modes().col(1);
  const double x = phi.dot(Eigen::Vector2d(q[0], q[1]));
  const double xd = phi.dot(Eigen::Vector2d(v[0], v[1]));
  return 0.5 * (xd * xd + problem.omega(1) * problem.omega(1) * x * x);
}

// An unresolved fast mode of the stiff chain: average acceleration keeps its energy exactly.
TEST(NewmarkEnergy, AverageAccelerationKeepsAnUnresolvedFastMode) {
  StiffTwoDof problem(1.0, 1.0e4);
  const double h = 70.0 / problem.omega(1);
  const Eigen::VectorXd q0 = problem.modes().col(1);
  const Eigen::VectorXd v0 = Eigen::VectorXd::Zero(2);
  NewmarkIntegrator integrator(problem, newmark(h));
  integrator.initialise(0.0, q0, v0);
  integrator.advance_to(40 * h);
  EXPECT_NEAR(fast_mode_energy(problem, integrator.q(), integrator.v()) / fast_mode_energy(problem, q0, v0), 1.0,
              1e-10);
}

// HHT damps a mode with omega h -> infinity at its spectral radius rho_inf = (1 + alpha) / (1 - alpha)
// (Hilber, Hughes & Taylor 1977). On a linear mode the one-step map is a 3 x 3 matrix (q, v, a), so
// by Cayley-Hamilton the modal coordinates x_n obey x_{n+1} = c1 x_n + c2 x_{n-1} + c3 x_{n-2}; the
// c's fitted to six steps give the characteristic polynomial and its largest root. At omega h = 1e4
// (two roots almost coalesced near -rho_inf) it must be rho_inf.
TEST(NewmarkEnergy, HhtSpectralRadiusOfAnUnresolvedModeIsRhoInfinity) {
  StiffTwoDof problem(1.0, 1.0e4);
  const double h = 1.0e4 / problem.omega(1);
  const Eigen::Vector2d phi = problem.modes().col(1);
  for (double alpha : {-0.1, -0.3}) {
    NewmarkIntegrator integrator(problem, NewmarkSettings::hht(alpha, h));
    integrator.initialise(0.0, phi, Eigen::VectorXd::Zero(2));
    double x[6];
    x[0] = phi.dot(Eigen::Vector2d(integrator.q()[0], integrator.q()[1]));
    for (int n = 1; n < 6; ++n) {
      integrator.advance_to(n * h);
      x[n] = phi.dot(Eigen::Vector2d(integrator.q()[0], integrator.q()[1]));
    }
    Eigen::Matrix3d hankel;
    hankel << x[2], x[1], x[0], x[3], x[2], x[1], x[4], x[3], x[2];
    const Eigen::Vector3d c = hankel.fullPivLu().solve(Eigen::Vector3d(x[3], x[4], x[5]));
    Eigen::Matrix3d companion;
    companion << c[0], c[1], c[2], 1.0, 0.0, 0.0, 0.0, 1.0, 0.0;
    const double radius = companion.eigenvalues().cwiseAbs().maxCoeff();
    const double rho_inf = (1.0 + alpha) / (1.0 - alpha);
    std::printf("[ damping  ] HHT(alpha = %.1f), omega h = 1e4: spectral radius %.6f, rho_inf %.6f\n", alpha,
                radius, rho_inf);
    EXPECT_NEAR(radius, rho_inf, 1e-4 * rho_inf);
  }
}

// ---------------------------------------------------------------------------------------------------
// Initial acceleration, time keeping, statistics.

TEST(Newmark, InitialAccelerationComesFromEquilibrium) {
  const double omega = 3.0, zeta = 0.1;
  DampedOscillator problem(omega, zeta);
  NewmarkIntegrator integrator(problem, newmark(0.01));
  integrator.initialise(0.0, vector_of({2.0}), vector_of({-1.0}));
  EXPECT_NEAR(integrator.a()[0], -2.0 * zeta * omega * (-1.0) - omega * omega * 2.0, 1e-12);
  EXPECT_EQ(integrator.time(), 0.0);
}

// An oscillator that records the blended instants (problem.hpp) its residual and Jacobian are asked at.
class InstantRecordingOscillator final : public DampedOscillator {
 public:
  InstantRecordingOscillator() : DampedOscillator(2.0, 0.1) {}
  Status blended_residual(const BlendedInstant& instant, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                          const Eigen::VectorXd& a, Eigen::VectorXd& r) override {
    instants.push_back(instant);
    return DampedOscillator::blended_residual(instant, q, v, a, r);
  }
  Status blended_jacobian(const BlendedInstant& instant, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                          const Eigen::VectorXd& a, double c_q, double c_v, double c_a, SparseMatrix& J) override {
    instants.push_back(instant);
    return DampedOscillator::blended_jacobian(instant, q, v, a, c_q, c_v, c_a, J);
  }
  std::vector<BlendedInstant> instants;
};

// Each step tells the problem how it blends: from t0 = the step's start, h, and w = 1 + alpha (1 for Newmark), so
// a problem with prescribed inputs can blend them as the state (HHT's R at t0 + w h with (1 - w) x0 + w x1).
TEST(Newmark, StepsPassTheirBlendedInstantToTheProblem) {
  for (double alpha : {0.0, -0.2}) {
    InstantRecordingOscillator problem;
    NewmarkIntegrator integrator(problem, NewmarkSettings::hht(alpha, 0.25));
    integrator.initialise(0.0, vector_of({1.0}), vector_of({0.0}));
    integrator.advance_to(0.5);
    ASSERT_FALSE(problem.instants.empty());
    for (const BlendedInstant& instant : problem.instants) {
      EXPECT_TRUE(instant.start == 0.0 || instant.start == 0.25) << instant.start;
      EXPECT_EQ(instant.step, 0.25);
      EXPECT_EQ(instant.weight, 1.0 + alpha);
      EXPECT_EQ(instant.time(), instant.start + (1.0 + alpha) * 0.25);
    }
    EXPECT_EQ(problem.instants.back().start, 0.25);
  }
}

TEST(Newmark, KeepsTimeAsT0PlusNStepsWithoutDrift) {
  UndampedOscillator problem(1.0);
  NewmarkIntegrator integrator(problem, newmark(0.001));
  integrator.initialise(0.0, vector_of({1.0}), vector_of({0.0}));
  double summed = 0.0;
  for (int n = 1; n <= 1000; ++n) {
    integrator.advance_to(n * 0.001);
    summed += 0.001;
  }
  EXPECT_NE(summed, 1.0);  // summing h drifts ...
  EXPECT_EQ(integrator.time(), 1.0);  // ... t0 + n h does not
  EXPECT_EQ(integrator.statistics().steps, 1000);
}

TEST(Newmark, RejectsAnOutputTimeThatIsNotAMultipleOfTheStep) {
  UndampedOscillator problem(1.0);
  NewmarkIntegrator integrator(problem, newmark(0.01));
  integrator.initialise(0.5, vector_of({1.0}), vector_of({0.0}));
  try {
    integrator.advance_to(0.515);
    FAIL() << "t_out = 0.515 accepted with h = 0.01 from t0 = 0.5";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("multiple"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(integrator.advance_to(0.6));
  EXPECT_DOUBLE_EQ(integrator.time(), 0.6);
  EXPECT_THROW(integrator.advance_to(0.5), std::invalid_argument);
}

// t_out / h = 2e301 steps used to be converted to a long (undefined behaviour; in practice no step at all and
// a "complete" run): a step count beyond exact double integers is refused before any step.
TEST(Newmark, RejectsAStepCountNoIntegerHolds) {
  UndampedOscillator problem(1.0);
  NewmarkIntegrator integrator(problem, newmark(0.05));
  integrator.initialise(0.0, vector_of({1.0}), vector_of({0.0}));
  try {
    integrator.advance_to(1e300);
    FAIL() << "t_out = 1e300 accepted with h = 0.05";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("step count"), std::string::npos) << e.what();
  }
  EXPECT_EQ(integrator.statistics().steps, 0);
  EXPECT_DOUBLE_EQ(integrator.time(), 0.0);
}

TEST(Newmark, ValidatesItsSettings) {
  UndampedOscillator problem(1.0);
  const auto expect_rejected = [&](NewmarkSettings s, const std::string& setting) {
    try {
      NewmarkIntegrator integrator(problem, s);
      ADD_FAILURE() << setting << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(setting), std::string::npos) << e.what();
    }
  };
  NewmarkSettings s = newmark(0.01);
  s.beta = 0.0;
  expect_rejected(s, "beta");
  s = newmark(0.01, 0.25, 0.45);
  expect_rejected(s, "gamma");
  expect_rejected(NewmarkSettings::hht(-0.4, 0.01), "alpha");
  expect_rejected(NewmarkSettings::hht(0.1, 0.01), "alpha");
  expect_rejected(newmark(0.0), "step");
  s = newmark(0.01);
  s.newton_tolerance = 0.0;
  expect_rejected(s, "newton_tolerance");
  s = newmark(0.01);
  s.max_newton_iterations = 0;
  expect_rejected(s, "max_newton_iterations");
  s = newmark(0.01);
  s.jacobian_max_rate = 0.6;
  expect_rejected(s, "jacobian_max_rate");
  s.jacobian_max_rate = 0.0;
  expect_rejected(s, "jacobian_max_rate");
  s = newmark(0.01);
  s.jacobian_max_age = 0;
  expect_rejected(s, "jacobian_max_age");
  EXPECT_NO_THROW(NewmarkIntegrator(problem, NewmarkSettings::hht(-1.0 / 3.0, 0.01)));
}

// Newton on a linear problem with the exact iteration matrix (c_q, c_v, c_a of the scheme) converges in
// one correction and confirms it with a second, tiny one; a wrong coefficient would need more.
TEST(Newmark, CountsTheWorkOfFullNewton) {
  DampedOscillator problem(2.0 * pi, 0.05);
  for (Scheme scheme : second_order_schemes()) {
    scheme.settings.reuse_jacobian = false;
    NewmarkIntegrator integrator(problem, scheme.settings);
    integrator.initialise(0.0, vector_of({1.0}), vector_of({0.5}));
    integrator.advance_to(1.0);
    const SolverStatistics& s = integrator.statistics();
    const long solves = 100 + 1;  // steps and the initial acceleration
    EXPECT_EQ(s.steps, 100) << scheme.name;
    EXPECT_EQ(s.newton_iterations, 2 * solves) << scheme.name;
    EXPECT_EQ(s.residual_evaluations, 2 * solves) << scheme.name;
    EXPECT_EQ(s.jacobian_evaluations, 2 * solves) << scheme.name;
    EXPECT_EQ(s.factorizations, 2 * solves) << scheme.name;
    EXPECT_EQ(s.linear_solves, 2 * solves) << scheme.name;
    EXPECT_EQ(s.newton_failures, 0) << scheme.name;
    EXPECT_EQ(s.error_test_failures, 0) << scheme.name;
    EXPECT_GT(s.wall_time, 0.0) << scheme.name;
  }
}

// The predictor extrapolates the acceleration linearly from the last step: on the oscillator (omega = 2 pi,
// h = 0.01, amplitude 1) its error in q1 is about beta h^4 omega^4 = 4e-7, against beta h^3 omega^3 = 6e-5 for
// a1 = a0. With the Newton tolerance 1e-5 the first correction then passes the test at every step: one
// residual per step (the first step, from a1 = a0 with the exact initial acceleration, passes too); with
// a1 = a0 at every step the same run takes 178 to 181. The answer is full Newton's within the tolerance.
TEST(Newmark, ExtrapolatingPredictorConvergesInOneIteration) {
  DampedOscillator problem(2.0 * pi, 0.05);
  for (Scheme scheme : second_order_schemes()) {
    scheme.settings.newton_tolerance = 1e-5;
    NewmarkIntegrator integrator(problem, scheme.settings);
    integrator.initialise(0.0, vector_of({1.0}), vector_of({0.5}));
    const long initial = integrator.statistics().residual_evaluations;
    integrator.advance_to(1.0);
    const SolverStatistics& s = integrator.statistics();
    EXPECT_EQ(s.steps, 100) << scheme.name;
    EXPECT_EQ(s.residual_evaluations - initial, 100) << scheme.name;
    EXPECT_EQ(s.newton_failures, 0) << scheme.name;
  }
}

// Modified Newton (the default) on the same linear problem: J is formed for the initial acceleration (other
// coefficients), at the first step, and again every jacobian_max_age = 20 steps: 1 + 100 / 20 evaluations
// for 100 steps. Without the carried rate every solve takes the same two iterations as full Newton. With it
// (the default), the first two solves of each J take two (the fresh J's own solve, then the first that
// keeps it, which measures its rate: ~0, J being exact for a linear problem, so the floor 0.01 holds), and
// the others one where the first correction is at most 99 tolerance units and at most twice the previous
// step's (the exact counts of that test are in NewtonSolver.CarriedRate...).
TEST(Newmark, ModifiedNewtonFormsTheJacobianOncePerMaxAge) {
  DampedOscillator problem(2.0 * pi, 0.05);
  for (const bool carry : {false, true}) {
    for (Scheme scheme : second_order_schemes()) {
      ASSERT_TRUE(scheme.settings.reuse_jacobian);
      ASSERT_TRUE(scheme.settings.carry_newton_rate);
      ASSERT_EQ(scheme.settings.jacobian_max_age, 20);
      scheme.settings.carry_newton_rate = carry;
      NewmarkIntegrator integrator(problem, scheme.settings);
      integrator.initialise(0.0, vector_of({1.0}), vector_of({0.5}));
      integrator.advance_to(1.0);
      const SolverStatistics& s = integrator.statistics();
      const long solves = 100 + 1, jacobians = 1 + 100 / 20;
      EXPECT_EQ(s.steps, 100) << scheme.name;
      if (carry) {
        EXPECT_GE(s.newton_iterations, solves + 2 * (jacobians - 1)) << scheme.name;
        EXPECT_LT(s.newton_iterations, 2 * solves - 20) << scheme.name;
      } else {
        EXPECT_EQ(s.newton_iterations, 2 * solves) << scheme.name;
      }
      EXPECT_EQ(s.residual_evaluations, s.newton_iterations) << scheme.name;
      EXPECT_EQ(s.linear_solves, s.newton_iterations) << scheme.name;
      EXPECT_EQ(s.jacobian_evaluations, jacobians) << scheme.name;
      EXPECT_EQ(s.factorizations, jacobians) << scheme.name;
      EXPECT_EQ(s.newton_failures, 0) << scheme.name;
    }
  }
}

// The iteration matrix of a linear problem is constant for a fixed step, so modified Newton that keeps
// it across all steps needs one factorisation for the run (plus one for the initial acceleration) and
// reaches the same solution as full Newton.
TEST(Newmark, ModifiedNewtonKeepsTheJacobianAcrossSteps) {
  StiffTwoDof problem(1.0, 1.0e4, 0.02, 1.0e-5);
  const Eigen::Vector2d q0(1.0, 1.01), v0(0.0, 0.3);
  NewmarkSettings settings = NewmarkSettings::hht(-0.1, 1e-3);
  settings.reuse_jacobian = false;
  const State full = run(problem, settings, q0, v0, 0.5);
  settings.reuse_jacobian = true;
  settings.jacobian_max_age = 1000000;
  NewmarkIntegrator integrator(problem, settings);
  integrator.initialise(0.0, q0, v0);
  integrator.advance_to(0.5);
  EXPECT_EQ(integrator.statistics().factorizations, 2);
  EXPECT_EQ(integrator.statistics().jacobian_evaluations, 2);
  EXPECT_LT((integrator.q() - full.q).lpNorm<Eigen::Infinity>(), 1e-12);
  EXPECT_LT((integrator.v() - full.v).lpNorm<Eigen::Infinity>(), 1e-9);
}

// Largest |x_i - y_i| / (1 + |y_i|): differences in the units of the Newton test, per unit tolerance.
double weighted_difference(const Eigen::VectorXd& x, const Eigen::VectorXd& y) {
  return ((x - y).cwiseAbs().array() / (1.0 + y.cwiseAbs().array())).maxCoeff();
}

// A smooth nonlinear problem (Duffing, q'' + q + q^3 = 0, amplitude 1: the cubic term changes the
// stiffness by up to 300 % over a period): the kept J converges linearly at a small rate, so far fewer
// Jacobians than steps are formed, and the solution is that of full Newton (reuse off) to within the
// Newton tolerance, accumulated over the 500 steps (each step's error is at most tol (1 + |q|)).
TEST(Newmark, ModifiedNewtonOnDuffingMatchesFullNewton) {
  DuffingOscillator problem;
  const Eigen::VectorXd q0 = vector_of({1.0}), v0 = vector_of({0.0});
  for (Scheme scheme : second_order_schemes()) {
    NewmarkSettings& settings = scheme.settings;
    settings.newton_tolerance = 1e-10;
    settings.reuse_jacobian = false;
    const State full = run(problem, settings, q0, v0, 5.0);
    settings.reuse_jacobian = true;
    NewmarkIntegrator integrator(problem, settings);
    integrator.initialise(0.0, q0, v0);
    integrator.advance_to(5.0);
    const SolverStatistics& s = integrator.statistics();
    std::printf("[ reuse    ] Duffing, %s: %ld steps, %ld Jacobians, %ld residuals, |q - q_full|_w = %.2e\n",
                scheme.name.c_str(), s.steps, s.jacobian_evaluations, s.residual_evaluations,
                weighted_difference(integrator.q(), full.q));
    EXPECT_EQ(s.newton_failures, 0) << scheme.name;
    EXPECT_LE(s.jacobian_evaluations, s.steps / 10) << scheme.name;
    EXPECT_LT(weighted_difference(integrator.q(), full.q), 500 * settings.newton_tolerance) << scheme.name;
    EXPECT_LT(weighted_difference(integrator.v(), full.v), 500 * settings.newton_tolerance / settings.step)
        << scheme.name;
  }
}

// q'' + q = 0 against a stiff wall at q = gap: R = a + q + k_wall max(0, q - gap) (m/s^2), dR/dq jumps
// by k_wall when the mass touches. A J kept from free flight (or from contact) contracts at
// rho = k_wall / (c_a + k_wall) with c_a = 1 / (beta h^2); at omega_wall h = 5 that is 0.86, far too slow
// to reach the tolerance in max_newton_iterations.
class WallContact : public analytic::OneDofProblem {
 public:
  WallContact(double gap, double k_wall) : OneDofProblem("contact.q"), gap_(gap), k_wall_(k_wall) {}
  Status residual(double /*t*/, const Eigen::VectorXd& q, const Eigen::VectorXd& /*v*/, const Eigen::VectorXd& a,
                  Eigen::VectorXd& r) override {
    r[0] = a[0] + q[0] + k_wall_ * std::max(0.0, q[0] - gap_);
    return Status::ok;
  }
  Status jacobian(double /*t*/, const Eigen::VectorXd& q, const Eigen::VectorXd& /*v*/, const Eigen::VectorXd& /*a*/,
                  double c_q, double /*c_v*/, double c_a, SparseMatrix& J) override {
    J.coeffRef(0, 0) += c_q * (1.0 + (q[0] > gap_ ? k_wall_ : 0.0)) + c_a;
    return Status::ok;
  }

 private:
  double gap_, k_wall_;
};

// Each touch and release makes the kept J poor: the rate test must re-form it within the step (no failed
// solve, no retry), while between contacts J is still kept. Over two bounces (8 s) the solution is full
// Newton's to within the tolerance (later bounces amplify tolerance-level differences, as any impact does).
TEST(Newmark, ModifiedNewtonReformsTheJacobianAtAContactSwitch) {
  const double h = 0.01, omega_wall = 5.0 / h, t_end = 8.0;
  WallContact problem(0.5, omega_wall * omega_wall);
  const Eigen::VectorXd q0 = vector_of({0.0}), v0 = vector_of({1.0});
  for (Scheme scheme : second_order_schemes()) {
    NewmarkSettings& settings = scheme.settings;
    settings.step = h;
    settings.reuse_jacobian = false;
    const State full = run(problem, settings, q0, v0, t_end);
    settings.reuse_jacobian = true;
    NewmarkIntegrator integrator(problem, settings);
    integrator.initialise(0.0, q0, v0);
    integrator.advance_to(t_end);
    const SolverStatistics& s = integrator.statistics();
    std::printf("[ reuse    ] wall contact, %s: %ld steps, %ld Jacobians, %ld iterations, %ld failures, "
                "|q - q_full|_w = %.2e, |v - v_full|_w = %.2e\n",
                scheme.name.c_str(), s.steps, s.jacobian_evaluations, s.newton_iterations, s.newton_failures,
                weighted_difference(integrator.q(), full.q), weighted_difference(integrator.v(), full.v));
    EXPECT_EQ(s.newton_failures, 0) << scheme.name;
    EXPECT_LT(s.jacobian_evaluations, s.steps / 10) << scheme.name;
    EXPECT_LT(weighted_difference(integrator.q(), full.q), 10 * settings.newton_tolerance) << scheme.name;
    EXPECT_LT(weighted_difference(integrator.v(), full.v), 10 * settings.newton_tolerance) << scheme.name;
  }
}

// ---------------------------------------------------------------------------------------------------
// Failures.

// The oscillator q'' + q = 0 whose residual becomes NaN from t_bad on.
class NanResidual : public UndampedOscillator {
 public:
  explicit NanResidual(double t_bad) : UndampedOscillator(1.0, "platform.heave"), t_bad_(t_bad) {}
  Status residual(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& a,
                  Eigen::VectorXd& r) override {
    UndampedOscillator::residual(t, q, v, a, r);
    if (t >= t_bad_ - 1e-12) r[0] = std::numeric_limits<double>::quiet_NaN();
    return Status::ok;
  }

 private:
  double t_bad_;
};

TEST(NewmarkFailure, NanResidualNamesTimeAndCoordinate) {
  NanResidual problem(0.25);
  NewmarkIntegrator integrator(problem, newmark(0.05));
  integrator.initialise(0.0, vector_of({1.0}), vector_of({0.0}));
  try {
    integrator.advance_to(1.0);
    FAIL() << "a NaN residual went unnoticed";
  } catch (const IntegrationError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("not finite"), std::string::npos) << what;
    EXPECT_NE(what.find("t = 0.25 s"), std::string::npos) << what;
    EXPECT_NE(what.find("platform.heave"), std::string::npos) << what;
    EXPECT_NEAR(e.time(), 0.25, 1e-12);
  }
  EXPECT_NEAR(integrator.time(), 0.2, 1e-12);  // the last accepted step
  EXPECT_EQ(integrator.statistics().newton_failures, 1);
}

// From t_fail on, R = (a - 1/2)^2 + 1, which has no real root: Newton wanders (it is the doubling map
// in disguise, x = cot(theta) -> cot(2 theta)) until max_newton_iterations. Before t_fail, R = a + q.
class NoSolution : public analytic::OneDofProblem {
 public:
  explicit NoSolution(double t_fail) : OneDofProblem("platform.pitch"), t_fail_(t_fail) {}
  Status residual(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& /*v*/, const Eigen::VectorXd& a,
                  Eigen::VectorXd& r) override {
    r[0] = t < t_fail_ - 1e-12 ? a[0] + q[0] : (a[0] - 0.5) * (a[0] - 0.5) + 1.0;
    return Status::ok;
  }
  Status jacobian(double t, const Eigen::VectorXd& /*q*/, const Eigen::VectorXd& /*v*/, const Eigen::VectorXd& a,
                  double c_q, double /*c_v*/, double c_a, SparseMatrix& J) override {
    J.coeffRef(0, 0) += t < t_fail_ - 1e-12 ? c_q + c_a : c_a * 2.0 * (a[0] - 0.5);
    return Status::ok;
  }

 private:
  double t_fail_;
};

TEST(NewmarkFailure, ResidualWithoutSolutionStopsAfterMaxIterations) {
  {
    NoSolution problem(0.0);
    NewmarkIntegrator integrator(problem, newmark(0.1));
    try {
      integrator.initialise(0.0, vector_of({1.0}), vector_of({0.0}));
      FAIL() << "an initial acceleration was found for R = (a - 1/2)^2 + 1";
    } catch (const IntegrationError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("did not converge at t = 0 s after 25 iterations"), std::string::npos) << what;
      EXPECT_NE(what.find("worst platform.pitch"), std::string::npos) << what;
    }
    EXPECT_EQ(integrator.statistics().newton_iterations, 25);
    EXPECT_EQ(integrator.statistics().newton_failures, 1);
    EXPECT_THROW(integrator.advance_to(1.0), std::logic_error);
  }
  {
    NoSolution problem(0.3);
    NewmarkSettings settings = newmark(0.1);
    settings.max_newton_iterations = 12;
    NewmarkIntegrator integrator(problem, settings);
    integrator.initialise(0.0, vector_of({1.0}), vector_of({0.0}));
    try {
      integrator.advance_to(1.0);
      FAIL() << "a step was taken for R = (a - 1/2)^2 + 1";
    } catch (const IntegrationError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("Newmark: Newton did not converge at t = 0.3 s after 12 iterations: |R| = "),
                std::string::npos)
          << what;
      EXPECT_NE(what.find("worst platform.pitch (R = "), std::string::npos) << what;
      EXPECT_NE(what.find("try a smaller simulation.dt or a looser newton_tolerance"), std::string::npos) << what;
      EXPECT_NEAR(e.time(), 0.3, 1e-12);
    }
  }
}

// The oscillator q'' + q = 0 that says "recoverable" at evaluation times in (t_from, t_to]: either
// once (the first such call) or always. last_error() explains.
class RecoverableWindow : public UndampedOscillator {
 public:
  RecoverableWindow(double t_from, double t_to, bool once)
      : UndampedOscillator(1.0), t_from_(t_from), t_to_(t_to), once_(once) {}
  Status residual(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& a,
                  Eigen::VectorXd& r) override {
    if (t > t_from_ + 1e-12 && t <= t_to_ + 1e-12 && !(once_ && refused_ > 0)) {
      ++refused_;
      return Status::recoverable;
    }
    return UndampedOscillator::residual(t, q, v, a, r);
  }
  std::string last_error() const override { return "fairlead outside the line's reach"; }
  int refused() const { return refused_; }

 private:
  double t_from_, t_to_;
  bool once_;
  int refused_ = 0;
};

// One refused step from 0.3 to 0.4 is taken as two halves; the result equals integrating with h to
// 0.3, with h / 2 to 0.4 and with h again to 1.0 (Newmark with alpha = 0 keeps R(t, q, v, a) = 0 at
// every step, so restarting from (q, v) with equilibrium accelerations continues the same solution).
TEST(NewmarkFailure, RecoverableFailureHalvesTheStep) {
  const double h = 0.1;
  RecoverableWindow problem(0.3, 0.4, true);
  NewmarkIntegrator integrator(problem, newmark(h));
  integrator.initialise(0.0, vector_of({1.0}), vector_of({0.0}));
  integrator.advance_to(1.0);
  EXPECT_EQ(problem.refused(), 1);
  EXPECT_EQ(integrator.statistics().newton_failures, 1);
  EXPECT_EQ(integrator.statistics().steps, 11);
  EXPECT_DOUBLE_EQ(integrator.time(), 1.0);

  UndampedOscillator plain(1.0);
  NewmarkIntegrator first(plain, newmark(h));
  first.initialise(0.0, vector_of({1.0}), vector_of({0.0}));
  first.advance_to(0.3);
  NewmarkIntegrator halves(plain, newmark(h / 2.0));
  halves.initialise(first.time(), first.q(), first.v());
  halves.advance_to(0.4);
  NewmarkIntegrator rest(plain, newmark(h));
  rest.initialise(halves.time(), halves.q(), halves.v());
  rest.advance_to(1.0);
  EXPECT_NEAR(integrator.q()[0], rest.q()[0], 1e-10);
  EXPECT_NEAR(integrator.v()[0], rest.v()[0], 1e-10);
}

TEST(NewmarkFailure, PersistentRecoverableFailureGivesUpAfterMaxHalvings) {
  RecoverableWindow problem(0.3, 1.0, false);
  NewmarkSettings settings = newmark(0.1);
  settings.max_step_halvings = 4;
  NewmarkIntegrator integrator(problem, settings);
  integrator.initialise(0.0, vector_of({1.0}), vector_of({0.0}));
  try {
    integrator.advance_to(1.0);
    FAIL() << "a refused step was accepted";
  } catch (const IntegrationError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("t = 0.30625 s"), std::string::npos) << what;  // 0.3 + 0.1 / 2^4
    EXPECT_NE(what.find("recoverable"), std::string::npos) << what;
    EXPECT_NE(what.find("fairlead outside the line's reach"), std::string::npos) << what;
  }
  EXPECT_EQ(integrator.statistics().newton_failures, settings.max_step_halvings + 1);
  EXPECT_EQ(problem.refused(), settings.max_step_halvings + 1);
}

// A problem that fails for good from t = 0.2 on.
class FatalAfter : public UndampedOscillator {
 public:
  FatalAfter() : UndampedOscillator(1.0) {}
  Status residual(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& a,
                  Eigen::VectorXd& r) override {
    if (t > 0.2 - 1e-12) return Status::fatal;
    return UndampedOscillator::residual(t, q, v, a, r);
  }
  std::string last_error() const override { return "mooring line 3 broke"; }
};

TEST(NewmarkFailure, FatalStatusStopsWithTheProblemsExplanation) {
  FatalAfter problem;
  NewmarkIntegrator integrator(problem, NewmarkSettings::hht(-0.2, 0.05));
  integrator.initialise(0.0, vector_of({1.0}), vector_of({0.0}));
  try {
    integrator.advance_to(1.0);
    FAIL() << "a fatal status was ignored";
  } catch (const IntegrationError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("HHT-alpha: "), std::string::npos) << what;
    EXPECT_NE(what.find("mooring line 3 broke"), std::string::npos) << what;
  }
}

// A Jacobian that forgets dR/da: the matrix of the initial-acceleration solve is zero.
class ForgetfulJacobian : public UndampedOscillator {
 public:
  ForgetfulJacobian() : UndampedOscillator(1.0, "tower.top.x") {}
  Status jacobian(double, const Eigen::VectorXd&, const Eigen::VectorXd&, const Eigen::VectorXd&, double,
                  double, double, SparseMatrix&) override {
    return Status::ok;
  }
};

TEST(NewmarkFailure, SingularIterationMatrixIsReported) {
  ForgetfulJacobian problem;
  NewmarkIntegrator integrator(problem, newmark(0.01));
  try {
    integrator.initialise(0.0, vector_of({1.0}), vector_of({0.0}));
    FAIL() << "a zero iteration matrix was factored";
  } catch (const IntegrationError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("singular"), std::string::npos) << what;
    EXPECT_NE(what.find("tower.top.x"), std::string::npos) << what;
  }
}

// ---------------------------------------------------------------------------------------------------
// The Newton solver on its own (a static solve): x^2 + y^2 = 4, x = y has the root x = y = sqrt(2).

class CircleAndDiagonal : public NonlinearSystem {
 public:
  CircleAndDiagonal() : x_(Eigen::Vector2d(1.0, 0.5)) {}
  Status residual(Eigen::VectorXd& r) override {
    r[0] = x_[0] * x_[0] + x_[1] * x_[1] - 4.0;
    r[1] = x_[0] - x_[1];
    return Status::ok;
  }
  Status jacobian(SparseMatrix& J) override {
    add_to_pattern(J, 0, 0, 2.0 * x_[0]);
    add_to_pattern(J, 0, 1, 2.0 * x_[1]);
    add_to_pattern(J, 1, 0, 1.0);
    add_to_pattern(J, 1, 1, -1.0);
    return Status::ok;
  }
  void correct(const Eigen::VectorXd& dx) override { x_ += dx; }
  const Eigen::VectorXd& unknowns() const override { return x_; }

 private:
  Eigen::VectorXd x_;
};

TEST(NewtonSolver, SolvesAStaticNonlinearSystem) {
  CircleAndDiagonal system;
  SolverStatistics statistics;
  const NewtonReport report = solve_newton(system, SparsePattern::dense(2), NewtonSettings{}, &statistics);
  ASSERT_TRUE(report.converged()) << describe_failure(report, system, "in the test");
  EXPECT_NEAR(system.unknowns()[0], std::sqrt(2.0), 1e-14);
  EXPECT_NEAR(system.unknowns()[1], std::sqrt(2.0), 1e-14);
  EXPECT_LE(report.iterations, 7);  // quadratic convergence from |x - x*| ~ 0.6
  EXPECT_EQ(statistics.newton_iterations, report.iterations);
  EXPECT_EQ(statistics.factorizations, report.iterations);

  CircleAndDiagonal slow;
  NewtonSettings two_iterations;
  two_iterations.max_iterations = 2;
  const NewtonReport failed = solve_newton(slow, SparsePattern::dense(2), two_iterations);
  EXPECT_EQ(failed.outcome, NewtonOutcome::not_converged);
  EXPECT_EQ(failed.iterations, 2);
  EXPECT_NE(describe_failure(failed, slow, "here").find("worst x["), std::string::npos);
}

// F(x) = x - b with an iteration matrix 1.25 in place of F' = 1: every correction is dx = -0.8 e (e = x - b),
// so the corrections contract at exactly rho = 0.2 and the error after the first one is 0.25 |dx_1|. The
// root b is known, so the error each test leaves can be checked against the tolerance directly.
class ScaledJacobianLine : public NonlinearSystem {
 public:
  Status residual(Eigen::VectorXd& r) override {
    r[0] = x_[0] - b;
    return Status::ok;
  }
  Status jacobian(SparseMatrix& J) override {
    add_to_pattern(J, 0, 0, 1.25);
    return Status::ok;
  }
  void correct(const Eigen::VectorXd& dx) override { x_ += dx; }
  const Eigen::VectorXd& unknowns() const override { return x_; }
  // Starts the next solve from the root minus an error whose first correction is `weighted` tolerance units.
  void start(double root, double weighted, double tolerance) {
    b = root;
    x_[0] = b - weighted * tolerance * (1.0 + std::abs(b)) / 0.8;
  }
  double b = 0.0;

 private:
  Eigen::VectorXd x_ = Eigen::VectorXd::Zero(1);
};

// JacobianReuse::carry_rate (issue 11): the k = 1 test uses the rate the kept J showed in an earlier solve,
// rho / (1 - rho) |dx_1|_w <= 1; a fresh J's own solve does not count, and the error it leaves stays within
// the tolerance of the root.
TEST(NewtonSolver, CarriedRateEndsASolveAfterOneCorrectionWithinTheTolerance) {
  for (const bool carry : {false, true}) {
    NewtonSettings settings;
    settings.tolerance = 1e-8;
    settings.jacobian_update_interval = 1 << 30;
    settings.reuse = {true, 0.5, 100, carry};
    NewtonSolver solver(SparsePattern::dense(1), settings);
    ScaledJacobianLine line;
    SolverStatistics statistics;
    std::vector<int> iterations;
    const double weighted[] = {3.0, 3.0, 3.0, 3.0, 5.0};  // |dx_1|_w of each solve
    for (int n = 0; n < 5; ++n) {
      line.start(1.0 + n, weighted[n], settings.tolerance);
      const NewtonReport report = solver.solve(line, statistics);
      ASSERT_TRUE(report.converged()) << "solve " << n;
      iterations.push_back(report.iterations);
      const double error = std::abs(line.unknowns()[0] - line.b) / (settings.tolerance * (1.0 + line.b));
      EXPECT_LE(error, 1.0) << "solve " << n << ", carry " << carry;
    }
    EXPECT_EQ(statistics.jacobian_evaluations, 1);
    // Solve 0 forms J; solve 1 is the first with the kept J: no carried rate yet, so two corrections and a
    // rate of 0.2 measured. With it, 0.25 x 3 <= 1 ends solves 2 and 3 after one correction; 0.25 x 5 does not.
    const std::vector<int> expected = carry ? std::vector<int>{2, 2, 1, 1, 2} : std::vector<int>{2, 2, 2, 2, 2};
    EXPECT_EQ(iterations, expected) << "carry " << carry;
  }
}

// NewtonNorm::rms: F(x) = x - b on 16 components with J = 1.25 I (corrections dx = -0.8 e, rate 0.2), the error
// in one component only. Its first correction is 3 tolerance units in the max-norm and 3 / sqrt(16) = 0.75 in
// the root mean square: the max-norm test needs a second correction, the RMS test ends after the first, and the
// error it leaves (0.2 of the first, in one component) is within the tolerance in that norm.
class ScaledJacobianDiagonal : public NonlinearSystem {
 public:
  explicit ScaledJacobianDiagonal(double first_correction, double tolerance) : x_(b_) {
    x_[5] = b_[5] - first_correction * tolerance * (1.0 + std::abs(b_[5])) / 0.8;
  }
  Status residual(Eigen::VectorXd& r) override {
    r = x_ - b_;
    return Status::ok;
  }
  Status jacobian(SparseMatrix& J) override {
    for (Index i = 0; i < 16; ++i) add_to_pattern(J, i, i, 1.25);
    return Status::ok;
  }
  void correct(const Eigen::VectorXd& dx) override { x_ += dx; }
  const Eigen::VectorXd& unknowns() const override { return x_; }
  const Eigen::VectorXd& root() const { return b_; }

 private:
  Eigen::VectorXd b_ = Eigen::VectorXd::LinSpaced(16, 1.0, 4.0);
  Eigen::VectorXd x_;
};

TEST(NewtonSolver, RmsNormMeasuresTheCorrectionsRootMeanSquare) {
  for (const NewtonNorm norm : {NewtonNorm::max, NewtonNorm::rms}) {
    NewtonSettings settings;
    settings.tolerance = 1e-8;
    settings.jacobian_update_interval = 1 << 30;
    settings.reuse = {true, 0.5, 100, false};
    settings.norm = norm;
    ScaledJacobianDiagonal system(3.0, settings.tolerance);
    const NewtonReport report = solve_newton(system, SparsePattern::dense(16), settings);
    ASSERT_TRUE(report.converged());
    EXPECT_EQ(report.iterations, norm == NewtonNorm::rms ? 1 : 2);
    const Eigen::ArrayXd error = (system.unknowns() - system.root()).array().abs() /
                                 (settings.tolerance * (1.0 + system.root().array().abs()));
    EXPECT_LE(norm == NewtonNorm::rms ? std::sqrt(error.square().mean()) : error.maxCoeff(), 1.0);
    EXPECT_GT(error.maxCoeff(), norm == NewtonNorm::rms ? 0.5 : 0.1);  // the error of 1 and of 2 corrections
  }
}

}  // namespace
}  // namespace floatdyn
