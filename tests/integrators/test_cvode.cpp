#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "analytic_problems.hpp"
#include "failing_problems.hpp"
#include "integrators/cvode_integrator.hpp"
#include "integrators/reduced_linear_solver.hpp"
#include "integrators/sundials_support.hpp"

namespace floatdyn {
namespace {

using analytic::DampedOscillator;
using analytic::DuffingOscillator;
using analytic::NonlinearSpringChain;
using analytic::ParabolicFollower;
using analytic::StiffTwoDof;
using analytic::UndampedOscillator;
using analytic::VariableMassOscillator;
using failing::FatalAfter;
using failing::NanResidual;
using failing::RecoverableOnce;

constexpr double pi = 3.14159265358979323846;
const std::vector<double> tolerances = {1e-4, 1e-6, 1e-8};

Eigen::VectorXd vector_of(std::initializer_list<double> values) {
  Eigen::VectorXd x(static_cast<Index>(values.size()));
  Index i = 0;
  for (double value : values) x[i++] = value;
  return x;
}

// rtol with absolute tolerances a hundred times tighter at the given scales of q and v.
CvodeSettings cvode(double rtol, double q_scale = 1.0, double v_scale = 1.0) {
  CvodeSettings s;
  s.rtol = rtol;
  s.atol_q = {1e-2 * rtol * q_scale};
  s.atol_v = {1e-2 * rtol * v_scale};
  return s;
}

struct Outcome {
  Eigen::VectorXd q, v, a;
  SolverStatistics statistics;
};

Outcome run(SecondOrderProblem& problem, const CvodeSettings& settings, const Eigen::VectorXd& q0,
            const Eigen::VectorXd& v0, double t_end) {
  CvodeIntegrator integrator(problem, settings);
  integrator.initialise(0.0, q0, v0);
  integrator.advance_to(t_end);
  return {integrator.q(), integrator.v(), integrator.a(), integrator.statistics()};
}

// As for IDA (test_ida.cpp): the global error over a fixed horizon sums ~N local errors with
// N ~ rtol^(-1/(k+1)), k <= 5, so the multiple of rtol allowed grows from 20 at 1e-4 as (1e-4 / rtol)^(1/6).
double allowed_error(double rtol) { return 20.0 * rtol * std::pow(1e-4 / rtol, 1.0 / 6.0); }

void expect_tolerance_proportional(const std::string& what, const std::vector<double>& errors) {
  std::printf("[ accuracy ] %-30s", what.c_str());
  for (size_t i = 0; i < errors.size(); ++i) std::printf(" %.2e (%4.1f rtol)", errors[i], errors[i] / tolerances[i]);
  std::printf("\n");
  for (size_t i = 0; i < errors.size(); ++i)
    EXPECT_LT(errors[i], allowed_error(tolerances[i])) << what << ", rtol " << tolerances[i];
  for (size_t i = 0; i + 1 < errors.size(); ++i) EXPECT_LT(errors[i + 1], errors[i] / 10.0) << what;
}

// One period (t_end = 1 s, omega = 2 pi) from q0 = 1, v0 = 0.5; energy norm relative to the initial one.
double oscillator_error(DampedOscillator& problem, double rtol) {
  const double q0 = 1.0, v0 = 0.5, t_end = 1.0, w = problem.omega();
  const double scale = std::hypot(q0, v0 / w);
  const Outcome s = run(problem, cvode(rtol, scale, scale * w), vector_of({q0}), vector_of({v0}), t_end);
  const analytic::ExactState exact = problem.exact(q0, v0, t_end);
  return std::hypot(s.q[0] - exact.q, (s.v[0] - exact.v) / w) / scale;
}

// ---------------------------------------------------------------------------------------------------
// Accuracy against closed forms (and a tight reference for Duffing).

TEST(CvodeAccuracy, UndampedOscillator) {
  UndampedOscillator problem(2.0 * pi);
  std::vector<double> errors;
  for (double rtol : tolerances) errors.push_back(oscillator_error(problem, rtol));
  expect_tolerance_proportional("undamped oscillator", errors);
}

TEST(CvodeAccuracy, DampedOscillator) {
  DampedOscillator problem(2.0 * pi, 0.05);
  std::vector<double> errors;
  for (double rtol : tolerances) errors.push_back(oscillator_error(problem, rtol));
  expect_tolerance_proportional("damped oscillator", errors);
}

// Classic fourth-order Runge-Kutta on q' = v, v' = -R(t, q, v, 0) (valid for dR/da = 1), fixed step h.
Outcome runge_kutta(SecondOrderProblem& problem, double q0, double v0, double t_end, double h) {
  Eigen::VectorXd zero = vector_of({0.0}), r(1);
  const auto acceleration = [&](double t, double x, double u) {
    problem.residual(t, vector_of({x}), vector_of({u}), zero, r);
    return -r[0];
  };
  const long steps = std::lround(t_end / h);
  double x = q0, u = v0;
  for (long n = 0; n < steps; ++n) {
    const double t = n * h;
    const double k1x = u, k1u = acceleration(t, x, u);
    const double k2x = u + 0.5 * h * k1u, k2u = acceleration(t + 0.5 * h, x + 0.5 * h * k1x, u + 0.5 * h * k1u);
    const double k3x = u + 0.5 * h * k2u, k3u = acceleration(t + 0.5 * h, x + 0.5 * h * k2x, u + 0.5 * h * k2u);
    const double k4x = u + h * k3u, k4u = acceleration(t + h, x + h * k3x, u + h * k3u);
    x += h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
    u += h / 6.0 * (k1u + 2.0 * k2u + 2.0 * k3u + k4u);
  }
  return {vector_of({x}), vector_of({u}), {}, {}};
}

// Over one forcing period 2 pi / W, against RK4 with 50000 steps (error ~1e-14).
TEST(CvodeAccuracy, DuffingAgainstRungeKutta) {
  DuffingOscillator problem;
  const double t_end = 2.0 * pi / analytic::DuffingParameters{}.W;
  const Outcome reference = runge_kutta(problem, 1.0, 0.0, t_end, t_end / 50000.0);
  std::vector<double> errors;
  for (double rtol : tolerances) {
    const Outcome s = run(problem, cvode(rtol), vector_of({1.0}), vector_of({0.0}), t_end);
    errors.push_back(std::hypot(s.q[0] - reference.q[0], s.v[0] - reference.v[0]));
  }
  expect_tolerance_proportional("Duffing", errors);
}

double stiff_energy_norm(const StiffTwoDof& problem, const Eigen::Vector2d& dq, const Eigen::Vector2d& dv) {
  double e = dv.squaredNorm();
  for (int i = 0; i < 2; ++i) e += std::pow(problem.omega(i) * problem.modes().col(i).dot(dq), 2);
  return std::sqrt(e);
}

// Fast mode (141 rad/s) damped at zeta = 0.49, slow mode (0.71 rad/s) at 0.0025; one slow period.
TEST(CvodeAccuracy, StiffTwoDofWithADecayingFastMode) {
  StiffTwoDof problem(1.0, 1.0e4, 0.0, 7.0e-3);
  const Eigen::Vector2d q0(1.0, 1.01), v0(0.0, 0.3);
  const double t_end = 2.0 * pi / problem.omega(0);
  const auto [q_exact, v_exact] = problem.exact(q0, v0, t_end);
  const double scale = stiff_energy_norm(problem, q0, v0);
  std::vector<double> errors;
  for (double rtol : tolerances) {
    const Outcome s = run(problem, cvode(rtol), q0, v0, t_end);
    errors.push_back(stiff_energy_norm(problem, s.q - q_exact, s.v - v_exact) / scale);
  }
  expect_tolerance_proportional("stiff 2-DOF", errors);
}

// A position-dependent mass (M = 1 + q^2): no closed form, but the energy is conserved; a() solves R = 0. Three
// ways to start and end the right-hand sides' Newton for a: the last a and a second residual checking every
// correction; the last a with the carried rate (one correction may end a solve); and, the default, a new time's
// start extrapolated from the last distinct times with the carried rate. Each has the same energy bound; carried,
// a() is within the acceleration solve's tolerance, |da| <= tol (1 + |a|), so |R| <= M tol (1 + |a|); checked by a
// second residual, to rounding. The carried rate saves right-hand-side residuals, the extrapolated start more.
TEST(CvodeAccuracy, VariableMassConservesEnergy) {
  VariableMassOscillator problem(2.0 * pi);
  const double e0 = problem.energy(1.0, 0.5);
  struct Variant {
    bool carry, extrapolate;
  };
  const Variant variants[3] = {{false, false}, {true, false}, {true, true}};
  for (double rtol : tolerances) {
    long residuals[3] = {0, 0, 0};
    for (int k = 0; k < 3; ++k) {
      CvodeSettings settings = cvode(rtol, 1.0, 2.0 * pi);
      settings.carry_acceleration_rate = variants[k].carry;
      settings.extrapolate_acceleration_guess = variants[k].extrapolate;
      CvodeIntegrator integrator(problem, settings);
      integrator.initialise(0.0, vector_of({1.0}), vector_of({0.5}));
      integrator.advance_to(1.0);
      const double q = integrator.q()[0], v = integrator.v()[0], a = integrator.a()[0];
      const double drift = std::abs(problem.energy(q, v) - e0) / e0;
      residuals[k] = integrator.statistics().residual_evaluations;
      std::printf("[ accuracy ] variable mass, rtol %.0e, carried rate %d, extrapolated start %d: |E - E0| / E0 = "
                  "%.2e (%.1f rtol), steps %ld, residuals %ld\n", rtol, variants[k].carry, variants[k].extrapolate,
                  drift, drift / rtol, integrator.statistics().steps, residuals[k]);
      EXPECT_LT(drift, allowed_error(rtol)) << rtol;
      const double R = (1.0 + q * q) * a + q * v * v + 4.0 * pi * pi * q;
      const double bound =
          variants[k].carry ? (1.0 + q * q) * settings.acceleration_tolerance * (1.0 + std::abs(a)) : 1e-10;
      EXPECT_LE(std::abs(R), bound) << rtol << ", variant " << k;
    }
    EXPECT_LT(residuals[1], residuals[0]) << rtol;
    EXPECT_LT(residuals[2], residuals[1]) << rtol;
  }
}

// ---------------------------------------------------------------------------------------------------
// The reduced solve is the solve with CVODE's 2n x 2n Newton matrix I - gamma df/dy.

TEST(ReducedLinearSolver, CvodeFormSolvesTheFullNewtonSystem) {
  std::srand(11);
  NonlinearSpringChain chain(40);
  const Index n = chain.size();
  const Eigen::VectorXd q = 0.05 * Eigen::VectorXd::Random(n), v = Eigen::VectorXd::Random(n),
                        a = Eigen::VectorXd::Random(n);
  const sundials::Context context = sundials::make_context();
  ReducedLinearSolver solver(context.get(), chain.pattern(), ReducedLinearSolver::Form::cvode);
  solver.zero();
  chain.jacobian(0.3, q, v, a, 1.0, 0.0, 0.0, solver.block(0));
  chain.jacobian(0.3, q, v, a, 0.0, 1.0, 0.0, solver.block(1));
  chain.jacobian(0.3, q, v, a, 0.0, 0.0, 1.0, solver.block(2));
  // df/dy = [[0, I], [-M^-1 R_q, -M^-1 R_v]], assembled densely.
  const Eigen::MatrixXd M(solver.block(2)), Rq(solver.block(0)), Rv(solver.block(1));
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  J.topRightCorner(n, n) = Eigen::MatrixXd::Identity(n, n);
  J.bottomLeftCorner(n, n) = -M.partialPivLu().solve(Rq);
  J.bottomRightCorner(n, n) = -M.partialPivLu().solve(Rv);
  for (double gamma : {1e-4, 3e-3, 0.2}) {
    solver.assemble(gamma);
    ASSERT_EQ(SUNLinSolSetup(solver.solver(), solver.matrix()), SUNLS_SUCCESS);
    const sundials::Vector b = sundials::make_vector(2 * n, context.get());
    const sundials::Vector x = sundials::make_vector(2 * n, context.get());
    sundials::values(b.get()) = Eigen::VectorXd::Random(2 * n);
    ASSERT_EQ(SUNLinSolSolve(solver.solver(), solver.matrix(), x.get(), b.get(), 0.0), SUNLS_SUCCESS);
    const Eigen::MatrixXd A = Eigen::MatrixXd::Identity(2 * n, 2 * n) - gamma * J;
    const Eigen::VectorXd reference = A.partialPivLu().solve(Eigen::VectorXd(sundials::values(b.get())));
    const Eigen::VectorXd solution = sundials::values(x.get());
    EXPECT_LT((solution - reference).norm() / reference.norm(), 1e-12) << "gamma = " << gamma;
  }
}

// ---------------------------------------------------------------------------------------------------
// Output instants, accelerations, work, settings.

TEST(Cvode, OutputInstantsAreExact) {
  DampedOscillator problem(2.0 * pi, 0.05);
  CvodeIntegrator integrator(problem, cvode(1e-8));
  integrator.initialise(0.1, vector_of({1.0}), vector_of({0.5}));
  double worst = 0.0;
  for (int k = 1; k <= 30; ++k) {
    const double t = 0.1 + k / 7.0;
    integrator.advance_to(t);
    EXPECT_LE(std::abs(integrator.time() - t), 1e-14 * t) << k;
    const analytic::ExactState exact = problem.exact(1.0, 0.5, t - 0.1);
    worst = std::max(worst, std::abs(integrator.q()[0] - exact.q));
    // a() solves R(t, q, v, a) = 0 at the output.
    EXPECT_NEAR(integrator.a()[0], -0.2 * pi * integrator.v()[0] - 4.0 * pi * pi * integrator.q()[0], 1e-10);
  }
  EXPECT_LT(worst, allowed_error(1e-8));
  integrator.advance_to(integrator.time());
  EXPECT_THROW(integrator.advance_to(1.0), std::invalid_argument);
}

TEST(Cvode, ReportsStepOrderAndWork) {
  VariableMassOscillator problem(2.0 * pi);
  CvodeIntegrator integrator(problem, cvode(1e-6));
  EXPECT_EQ(integrator.name(), "CVODE");
  integrator.initialise(0.0, vector_of({1.0}), vector_of({0.0}));
  EXPECT_NEAR(integrator.a()[0], -4.0 * pi * pi / 2.0, 1e-12);
  integrator.advance_to(2.0);
  const SolverStatistics& s = integrator.statistics();
  std::printf("[ work     ] CVODE, variable mass: steps %ld, residuals %ld, Jacobians %ld, factorisations %ld, "
              "solves %ld, Newton %ld (failures %ld), error-test failures %ld\n",
              s.steps, s.residual_evaluations, s.jacobian_evaluations, s.factorizations, s.linear_solves,
              s.newton_iterations, s.newton_failures, s.error_test_failures);
  EXPECT_GT(s.steps, 10);
  // Each right-hand side solves R = 0 for a: at least two residuals (the step and its confirmation).
  EXPECT_GE(s.residual_evaluations, 2 * s.newton_iterations);
  EXPECT_GT(s.jacobian_evaluations, 0);
  EXPECT_GT(s.factorizations, 0);
  EXPECT_GE(s.linear_solves, s.residual_evaluations);
  EXPECT_GE(s.newton_iterations, s.steps);
  EXPECT_GT(s.wall_time, 0.0);
  EXPECT_GT(integrator.last_step(), 0.0);
  EXPECT_GE(integrator.current_order(), 1);
  EXPECT_LE(integrator.current_order(), 5);
}

TEST(Cvode, RefusesAlgebraicRows) {
  ParabolicFollower problem(1.0);
  try {
    CvodeIntegrator integrator(problem, CvodeSettings{});
    FAIL() << "CVODE accepted an algebraic row";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("algebraic rows (follower.y)"), std::string::npos) << what;
    EXPECT_NE(what.find("use IdaIntegrator"), std::string::npos) << what;
  }
}

TEST(Cvode, ValidatesItsSettings) {
  StiffTwoDof problem;
  const auto expect_rejected = [&](const CvodeSettings& s, const std::string& setting) {
    try {
      CvodeIntegrator integrator(problem, s);
      ADD_FAILURE() << setting << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(setting), std::string::npos) << e.what();
    }
  };
  CvodeSettings s;
  s.rtol = -1.0;
  expect_rejected(s, "CvodeSettings: rtol");
  s = CvodeSettings{};
  s.atol_v = {};
  expect_rejected(s, "atol_v must hold 1 or 2 values");
  s = CvodeSettings{};
  s.max_order = 0;
  expect_rejected(s, "max_order");
  s = CvodeSettings{};
  s.acceleration_tolerance = 0.0;
  expect_rejected(s, "acceleration_tolerance");
}

// ---------------------------------------------------------------------------------------------------
// Failures.

TEST(CvodeFailure, ImpossibleToleranceIsAClearError) {
  UndampedOscillator problem(1.0);
  CvodeSettings s;
  s.rtol = 1e-30;
  s.atol_q = {1e-30};
  s.atol_v = {1e-30};
  CvodeIntegrator integrator(problem, s);
  integrator.initialise(0.0, vector_of({1.0}), vector_of({0.0}));
  try {
    integrator.advance_to(1.0);
    FAIL() << "rtol = 1e-30 was met";
  } catch (const IntegrationError& e) {
    const std::string what = e.what();
    std::printf("[ failure  ] %s\n", what.c_str());
    EXPECT_NE(what.find("CVODE: CVode failed at t = "), std::string::npos) << what;
    EXPECT_NE(what.find("CV_TOO_MUCH_ACC"), std::string::npos) << what;
  }
}

TEST(CvodeFailure, TooFewStepsIsAClearError) {
  UndampedOscillator problem(2.0 * pi);
  CvodeSettings s = cvode(1e-8);
  s.max_num_steps = 20;
  CvodeIntegrator integrator(problem, s);
  integrator.initialise(0.0, vector_of({1.0}), vector_of({0.0}));
  try {
    integrator.advance_to(10.0);
    FAIL() << "10 periods in 20 steps at rtol = 1e-8";
  } catch (const IntegrationError& e) {
    const std::string what = e.what();
    std::printf("[ failure  ] %s\n", what.c_str());
    EXPECT_NE(what.find("CV_TOO_MUCH_WORK"), std::string::npos) << what;
    EXPECT_GT(e.time(), 0.0);
    EXPECT_LT(e.time(), 10.0);
    EXPECT_EQ(integrator.time(), e.time());
  }
  EXPECT_EQ(integrator.statistics().steps, 20);
}

TEST(CvodeFailure, NanResidualIsAClearError) {
  NanResidual problem(0.25);
  CvodeIntegrator integrator(problem, cvode(1e-6));
  integrator.initialise(0.0, vector_of({1.0}), vector_of({0.0}));
  try {
    integrator.advance_to(1.0);
    FAIL() << "a NaN residual went unnoticed";
  } catch (const IntegrationError& e) {
    const std::string what = e.what();
    std::printf("[ failure  ] %s\n", what.c_str());
    EXPECT_NE(what.find("CVode failed at t = "), std::string::npos) << what;
    EXPECT_NE(what.find("CV_RHSFUNC_FAIL"), std::string::npos) << what;
    EXPECT_NE(what.find("the residual is not finite at t = "), std::string::npos) << what;
    EXPECT_NE(what.find("platform.heave"), std::string::npos) << what;
    EXPECT_LT(e.time(), 0.25);
  }
}

TEST(CvodeFailure, RecoverableFailureIsRetriedWithASmallerStep) {
  RecoverableOnce problem(0.3, 0.6);
  const double rtol = 1e-8;
  CvodeIntegrator integrator(problem, cvode(rtol));
  integrator.initialise(0.0, vector_of({1.0}), vector_of({0.0}));
  integrator.advance_to(2.0);
  EXPECT_EQ(problem.refused(), 1);
  // (CVODE does not count a recoverable right-hand-side failure as a nonlinear convergence failure.)
  EXPECT_NEAR(integrator.q()[0], std::cos(2.0), allowed_error(rtol));
  EXPECT_NEAR(integrator.v()[0], -std::sin(2.0), allowed_error(rtol));
}

TEST(CvodeFailure, FatalStatusStopsWithTheProblemsExplanation) {
  FatalAfter problem;
  CvodeIntegrator integrator(problem, cvode(1e-6));
  integrator.initialise(0.0, vector_of({1.0}), vector_of({0.0}));
  try {
    integrator.advance_to(1.0);
    FAIL() << "a fatal status was ignored";
  } catch (const IntegrationError& e) {
    const std::string what = e.what();
    std::printf("[ failure  ] %s\n", what.c_str());
    EXPECT_NE(what.find("CV_RHSFUNC_FAIL"), std::string::npos) << what;
    EXPECT_NE(what.find("mooring line 3 broke"), std::string::npos) << what;
    EXPECT_LE(e.time(), 0.2);
  }
}

// No initial accelerations when dR/da = 0: a clear error from initialise.
class MasslessResidual : public UndampedOscillator {
 public:
  MasslessResidual() : UndampedOscillator(1.0, "tower.top.x") {}
  Status residual(double, const Eigen::VectorXd& q, const Eigen::VectorXd&, const Eigen::VectorXd&,
                  Eigen::VectorXd& r) override {
    r[0] = q[0];
    return Status::ok;
  }
  Status jacobian(double, const Eigen::VectorXd&, const Eigen::VectorXd&, const Eigen::VectorXd&, double c_q, double,
                  double, SparseMatrix& J) override {
    J.coeffRef(0, 0) += c_q;
    return Status::ok;
  }
};

TEST(CvodeFailure, SingularMassIsReportedAtInitialisation) {
  MasslessResidual problem;
  CvodeIntegrator integrator(problem, cvode(1e-6));
  try {
    integrator.initialise(0.0, vector_of({1.0}), vector_of({0.0}));
    FAIL() << "a zero dR/da was factored";
  } catch (const IntegrationError& e) {
    const std::string what = e.what();
    std::printf("[ failure  ] %s\n", what.c_str());
    EXPECT_NE(what.find("no initial accelerations at t = 0 s"), std::string::npos) << what;
    EXPECT_NE(what.find("singular"), std::string::npos) << what;
    EXPECT_NE(what.find("tower.top.x"), std::string::npos) << what;
  }
  EXPECT_THROW(integrator.advance_to(1.0), std::logic_error);
}

}  // namespace
}  // namespace floatdyn
