#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "analytic_problems.hpp"
#include "failing_problems.hpp"
#include "integrators/ida_integrator.hpp"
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
using failing::FatalAfter;
using failing::NanResidual;
using failing::RecoverableOnce;

constexpr double pi = 3.14159265358979323846;
constexpr IdaLinearSolver both_modes[] = {IdaLinearSolver::full, IdaLinearSolver::reduced};
const std::vector<double> tolerances = {1e-4, 1e-6, 1e-8};

const char* mode_name(IdaLinearSolver mode) { return mode == IdaLinearSolver::full ? "full" : "reduced"; }

Eigen::VectorXd vector_of(std::initializer_list<double> values) {
  Eigen::VectorXd x(static_cast<Index>(values.size()));
  Index i = 0;
  for (double value : values) x[i++] = value;
  return x;
}

// rtol with absolute tolerances a hundred times tighter at the given scales of q and v.
IdaSettings ida(double rtol, IdaLinearSolver mode, double q_scale = 1.0, double v_scale = 1.0) {
  IdaSettings s;
  s.rtol = rtol;
  s.atol_q = {1e-2 * rtol * q_scale};
  s.atol_v = {1e-2 * rtol * v_scale};
  s.linear_solver = mode;
  return s;
}

struct Outcome {
  Eigen::VectorXd q, v;
  SolverStatistics statistics;
};

Outcome run(SecondOrderProblem& problem, const IdaSettings& settings, const Eigen::VectorXd& q0,
        const Eigen::VectorXd& v0, double t_end) {
  IdaIntegrator integrator(problem, settings);
  integrator.initialise(0.0, q0, v0);
  integrator.advance_to(t_end);
  return {integrator.q(), integrator.v(), integrator.statistics()};
}

// IDA controls the error of each step; over a fixed horizon the global error is about the sum of the N
// local errors, and N grows as rtol^(-1/(k+1)) for BDF order k <= 5. So the multiple of rtol allowed grows
// from 20 at rtol = 1e-4 as (1e-4 / rtol)^(1/6): 43 rtol at 1e-6, 93 rtol at 1e-8.
double allowed_error(double rtol) { return 20.0 * rtol * std::pow(1e-4 / rtol, 1.0 / 6.0); }

// Each error (relative to the solution's scale) within allowed_error, and falling by at least a decade for
// every two decades of rtol.
void expect_tolerance_proportional(const std::string& what, const std::vector<double>& errors) {
  std::printf("[ accuracy ] %-30s", what.c_str());
  for (size_t i = 0; i < errors.size(); ++i) std::printf(" %.2e (%4.1f rtol)", errors[i], errors[i] / tolerances[i]);
  std::printf("\n");
  for (size_t i = 0; i < errors.size(); ++i)
    EXPECT_LT(errors[i], allowed_error(tolerances[i])) << what << ", rtol " << tolerances[i];
  for (size_t i = 0; i + 1 < errors.size(); ++i) EXPECT_LT(errors[i + 1], errors[i] / 10.0) << what;
}

// Error after one period (t_end = 1 s, omega = 2 pi) of a 1-DOF oscillator from q0 = 1, v0 = 0.5, in the
// energy norm sqrt(omega^2 dq^2 + dv^2) relative to that of the initial state.
double oscillator_error(DampedOscillator& problem, double rtol, IdaLinearSolver mode) {
  const double q0 = 1.0, v0 = 0.5, t_end = 1.0, w = problem.omega();
  const double scale = std::hypot(q0, v0 / w);
  const Outcome s = run(problem, ida(rtol, mode, scale, scale * w), vector_of({q0}), vector_of({v0}), t_end);
  const analytic::ExactState exact = problem.exact(q0, v0, t_end);
  return std::hypot(s.q[0] - exact.q, (s.v[0] - exact.v) / w) / scale;
}

// Classic fourth-order Runge-Kutta on q' = v, v' = -R(t, q, v, 0) (valid for dR/da = 1), fixed step h.
Outcome runge_kutta(SecondOrderProblem& problem, double q0, double v0, double t_end, double h) {
  Eigen::VectorXd q = vector_of({q0}), v = vector_of({v0}), zero = vector_of({0.0}), r(1);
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
  return {vector_of({x}), vector_of({u}), {}};
}

// ---------------------------------------------------------------------------------------------------
// Accuracy against closed forms (and a tight reference for Duffing), both linear-solver modes.

TEST(IdaAccuracy, UndampedOscillator) {
  UndampedOscillator problem(2.0 * pi);
  for (IdaLinearSolver mode : both_modes) {
    std::vector<double> errors;
    for (double rtol : tolerances) errors.push_back(oscillator_error(problem, rtol, mode));
    expect_tolerance_proportional(std::string("undamped oscillator, ") + mode_name(mode), errors);
  }
}

TEST(IdaAccuracy, DampedOscillator) {
  DampedOscillator problem(2.0 * pi, 0.05);
  for (IdaLinearSolver mode : both_modes) {
    std::vector<double> errors;
    for (double rtol : tolerances) errors.push_back(oscillator_error(problem, rtol, mode));
    expect_tolerance_proportional(std::string("damped oscillator, ") + mode_name(mode), errors);
  }
}

// Over one forcing period 2 pi / W, against RK4 with h = 1e-4 s (error ~1e-14, far below the tightest rtol).
TEST(IdaAccuracy, DuffingAgainstRungeKutta) {
  DuffingOscillator problem;
  const double t_end = 2.0 * pi / analytic::DuffingParameters{}.W;
  const Outcome reference = runge_kutta(problem, 1.0, 0.0, t_end, t_end / 50000.0);
  for (IdaLinearSolver mode : both_modes) {
    std::vector<double> errors;
    for (double rtol : tolerances) {
      const Outcome s = run(problem, ida(rtol, mode), vector_of({1.0}), vector_of({0.0}), t_end);
      errors.push_back(std::hypot(s.q[0] - reference.q[0], s.v[0] - reference.v[0]));
    }
    expect_tolerance_proportional(std::string("Duffing, ") + mode_name(mode), errors);
  }
}

// jacobian_cj_change (IDASetDeltaCjLSetup): a J kept over larger changes of c_j = alpha_0 / h is re-formed less
// often; the error control keeps the accuracy (the same bound against the RK4 reference as at IDA's 0.25).
TEST(IdaAccuracy, KeepingTheJacobianOverLargerCjChangesFormsFewerAndKeepsTheAccuracy) {
  DuffingOscillator problem;
  const double t_end = 2.0 * pi / analytic::DuffingParameters{}.W;
  const Outcome reference = runge_kutta(problem, 1.0, 0.0, t_end, t_end / 50000.0);
  for (const double rtol : {1e-6, 1e-8}) {
    IdaSettings tight = ida(rtol, IdaLinearSolver::reduced), loose = tight;
    loose.jacobian_cj_change = 0.5;
    const Outcome a = run(problem, tight, vector_of({1.0}), vector_of({0.0}), t_end);
    const Outcome b = run(problem, loose, vector_of({1.0}), vector_of({0.0}), t_end);
    const double error = std::hypot(b.q[0] - reference.q[0], b.v[0] - reference.v[0]);
    std::printf("[ cj       ] Duffing rtol %.0e: Jacobians %ld (0.25) -> %ld (0.5), error %.2e (%.1f rtol)\n", rtol,
                a.statistics.jacobian_evaluations, b.statistics.jacobian_evaluations, error, error / rtol);
    EXPECT_LT(b.statistics.jacobian_evaluations, a.statistics.jacobian_evaluations) << rtol;
    EXPECT_LT(error, allowed_error(rtol)) << rtol;
  }
}

// Energy norm sqrt(sum_i omega_i^2 (phi_i . dq)^2 + |dv|^2) of the stiff chain, relative to the initial one.
double stiff_energy_norm(const StiffTwoDof& problem, const Eigen::Vector2d& dq, const Eigen::Vector2d& dv) {
  double e = dv.squaredNorm();
  for (int i = 0; i < 2; ++i) e += std::pow(problem.omega(i) * problem.modes().col(i).dot(dq), 2);
  return std::sqrt(e);
}

// The stiff chain with a fast mode (omega = 141 rad/s) damped at zeta = 0.49 and a slow one (0.71 rad/s)
// at zeta = 0.0025, both excited: the fast transient is resolved, then steps grow to the slow scale. Over
// one slow period.
TEST(IdaAccuracy, StiffTwoDofWithADecayingFastMode) {
  StiffTwoDof problem(1.0, 1.0e4, 0.0, 7.0e-3);
  const Eigen::Vector2d q0(1.0, 1.01), v0(0.0, 0.3);
  const double t_end = 2.0 * pi / problem.omega(0);
  const auto [q_exact, v_exact] = problem.exact(q0, v0, t_end);
  const double scale = stiff_energy_norm(problem, q0, v0);
  for (IdaLinearSolver mode : both_modes) {
    std::vector<double> errors;
    for (double rtol : tolerances) {
      const Outcome s = run(problem, ida(rtol, mode), q0, v0, t_end);
      errors.push_back(stiff_energy_norm(problem, s.q - q_exact, s.v - v_exact) / scale);
    }
    expect_tolerance_proportional(std::string("stiff 2-DOF, ") + mode_name(mode), errors);
  }
}

// ---------------------------------------------------------------------------------------------------
// The reduced solve is the full 2n x 2n solve.

// [[c I, -I], [R_q, R_v + c R_a]] assembled densely from three separate problem Jacobians.
Eigen::MatrixXd full_ida_matrix(SecondOrderProblem& problem, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                const Eigen::VectorXd& a, double c) {
  const Index n = problem.size();
  SparseMatrix dq = problem.pattern().make_matrix(), dv = dq, da = dq;
  problem.jacobian(0.3, q, v, a, 1.0, 0.0, 0.0, dq);
  problem.jacobian(0.3, q, v, a, 0.0, 1.0, 0.0, dv);
  problem.jacobian(0.3, q, v, a, 0.0, 0.0, 1.0, da);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  A.topLeftCorner(n, n) = c * Eigen::MatrixXd::Identity(n, n);
  A.topRightCorner(n, n) = -Eigen::MatrixXd::Identity(n, n);
  A.bottomLeftCorner(n, n) = Eigen::MatrixXd(dq);
  A.bottomRightCorner(n, n) = Eigen::MatrixXd(dv) + c * Eigen::MatrixXd(da);
  return A;
}

TEST(ReducedLinearSolver, IdaFormSolvesTheFullNewtonSystem) {
  std::srand(7);
  NonlinearSpringChain chain(40);
  const Index n = chain.size();
  const Eigen::VectorXd q = 0.05 * Eigen::VectorXd::Random(n), v = Eigen::VectorXd::Random(n),
                        a = Eigen::VectorXd::Random(n);
  const sundials::Context context = sundials::make_context();
  ReducedLinearSolver solver(context.get(), chain.pattern(), ReducedLinearSolver::Form::ida);
  for (double c : {0.5, 37.5, 4.0e3}) {
    ASSERT_EQ(SUNMatZero(solver.matrix()), 0);
    chain.jacobian(0.3, q, v, a, 1.0, 0.0, 0.0, solver.block(0));
    chain.jacobian(0.3, q, v, a, 0.0, 1.0, c, solver.block(1));
    solver.assemble(c);
    ASSERT_EQ(SUNLinSolSetup(solver.solver(), solver.matrix()), SUNLS_SUCCESS);
    const sundials::Vector b = sundials::make_vector(2 * n, context.get());
    const sundials::Vector x = sundials::make_vector(2 * n, context.get());
    sundials::values(b.get()) = Eigen::VectorXd::Random(2 * n);
    ASSERT_EQ(SUNLinSolSolve(solver.solver(), solver.matrix(), x.get(), b.get(), 0.0), SUNLS_SUCCESS);
    const Eigen::MatrixXd A = full_ida_matrix(chain, q, v, a, c);
    const Eigen::VectorXd reference = A.partialPivLu().solve(Eigen::VectorXd(sundials::values(b.get())));
    const Eigen::VectorXd solution = sundials::values(x.get());
    EXPECT_LT((solution - reference).norm() / reference.norm(), 1e-12) << "c_j = " << c;
    // In place (x = b) too.
    ASSERT_EQ(SUNLinSolSolve(solver.solver(), solver.matrix(), b.get(), b.get(), 0.0), SUNLS_SUCCESS);
    EXPECT_LT((Eigen::VectorXd(sundials::values(b.get())) - reference).norm() / reference.norm(), 1e-12);
  }
  EXPECT_EQ(solver.factorizations(), 3);
  EXPECT_EQ(solver.solves(), 6);
}

// ---------------------------------------------------------------------------------------------------
// Both modes: the same solution and the same work; which is faster on a 300-mass chain.

// The two modes solve the same Newton systems up to rounding, so IDA takes the same steps: on a strongly
// nonlinear 60-mass chain for 0.5 s (788 steps; later the chaotic dynamics amplify the rounding
// differences until step choices differ).
TEST(IdaModes, FullAndReducedTakeTheSameStepsOnANonlinearChain) {
  NonlinearSpringChain chain(60);
  const Eigen::VectorXd q0 = chain.arch(2.0), v0 = Eigen::VectorXd::Zero(60);
  const double rtol = 1e-6;
  IdaSettings s = ida(rtol, IdaLinearSolver::full, 2.0, 2.0);
  s.calc_ic = true;  // no solves outside IDA's Newton iterations
  // Both through KLU, so that they differ only by the elimination (the chain's tridiagonal n x n matrix would
  // otherwise go to the block tridiagonal LU, whose rounding differs from KLU's; test_block_tridiagonal_solver.cpp).
  s.direct_solver = DirectSolverChoice::klu;
  const Outcome full = run(chain, s, q0, v0, 0.5);
  s.linear_solver = IdaLinearSolver::reduced;
  const Outcome reduced = run(chain, s, q0, v0, 0.5);
  const double v_scale = full.v.lpNorm<Eigen::Infinity>();
  std::printf("[ modes    ] chain n = 60, 0.5 s: steps %ld / %ld, Newton %ld / %ld, max |dq| = %.2e, max |dv| = %.2e\n",
              full.statistics.steps, reduced.statistics.steps, full.statistics.newton_iterations,
              reduced.statistics.newton_iterations, (full.q - reduced.q).lpNorm<Eigen::Infinity>(),
              (full.v - reduced.v).lpNorm<Eigen::Infinity>());
  EXPECT_EQ(full.statistics.steps, reduced.statistics.steps);
  EXPECT_EQ(full.statistics.newton_iterations, reduced.statistics.newton_iterations);
  EXPECT_EQ(full.statistics.factorizations, reduced.statistics.factorizations);
  EXPECT_LT((full.q - reduced.q).lpNorm<Eigen::Infinity>(), 1e-3 * rtol * q0.lpNorm<Eigen::Infinity>());
  EXPECT_LT((full.v - reduced.v).lpNorm<Eigen::Infinity>(), 1e-3 * rtol * v_scale);
  // Solves counted by the reduced solver and by the counting wrapper of SUNLinSol_KLU: one per Newton
  // iteration of a step, more in IDACalcIC (whose first solve and line search IDA does not count).
  EXPECT_EQ(full.statistics.linear_solves, reduced.statistics.linear_solves);
  EXPECT_GT(reduced.statistics.linear_solves, reduced.statistics.newton_iterations);
  EXPECT_LT(reduced.statistics.linear_solves, reduced.statistics.newton_iterations + 10);
  // Each IDA setup is two problem Jacobians and one factorisation.
  EXPECT_EQ(reduced.statistics.jacobian_evaluations, 2 * reduced.statistics.factorizations);
  EXPECT_EQ(full.statistics.jacobian_evaluations, 2 * full.statistics.factorizations);
}

TEST(IdaModes, WallTimeOnA300MassChain) {
  NonlinearSpringChain chain(300);
  const Eigen::VectorXd q0 = chain.arch(5.0), v0 = Eigen::VectorXd::Zero(300);
  const double rtol = 1e-6, t_end = 10.0;
  Outcome best[2];
  double fastest[2] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  for (int repeat = 0; repeat < 3; ++repeat)
    for (int m = 0; m < 2; ++m) {
      const Outcome s = run(chain, ida(rtol, both_modes[m], 5.0, 5.0), q0, v0, t_end);
      if (s.statistics.wall_time < fastest[m]) {
        fastest[m] = s.statistics.wall_time;
        best[m] = s;
      }
    }
  for (int m = 0; m < 2; ++m) {
    const SolverStatistics& s = best[m].statistics;
    std::printf("[ timing   ] chain n = 300, %-7s: %.4f s, steps %ld, residuals %ld, Jacobians %ld, "
                "factorisations %ld, solves %ld, Newton %ld (failures %ld), error-test failures %ld\n",
                mode_name(both_modes[m]), s.wall_time, s.steps, s.residual_evaluations, s.jacobian_evaluations,
                s.factorizations, s.linear_solves, s.newton_iterations, s.newton_failures, s.error_test_failures);
  }
  std::printf("[ timing   ] full / reduced wall time = %.2f, max |dq| = %.2e\n", fastest[0] / fastest[1],
              (best[0].q - best[1].q).lpNorm<Eigen::Infinity>());
  // Both modes: two problem Jacobians per IDA setup, one factorisation each, and the initial accelerations
  // one Jacobian and one factorisation.
  for (int m = 0; m < 2; ++m)
    EXPECT_EQ(best[m].statistics.jacobian_evaluations, 2 * best[m].statistics.factorizations - 1) << m;
}

// ---------------------------------------------------------------------------------------------------
// Output instants, initial values, statistics, settings.

TEST(Ida, OutputInstantsAreExact) {
  DampedOscillator problem(2.0 * pi, 0.05);
  for (IdaLinearSolver mode : both_modes) {
    IdaIntegrator integrator(problem, ida(1e-8, mode));
    integrator.initialise(0.1, vector_of({1.0}), vector_of({0.5}));
    double worst = 0.0;
    for (int k = 1; k <= 30; ++k) {
      const double t = 0.1 + k / 7.0;
      integrator.advance_to(t);
      EXPECT_LE(std::abs(integrator.time() - t), 1e-14 * t) << k;
      const analytic::ExactState exact = problem.exact(1.0, 0.5, t - 0.1);
      worst = std::max(worst, std::abs(integrator.q()[0] - exact.q));
    }
    EXPECT_LT(worst, allowed_error(1e-8)) << mode_name(mode);
    integrator.advance_to(integrator.time());  // a zero-length interval is no step
    EXPECT_THROW(integrator.advance_to(1.0), std::invalid_argument);
  }
}

TEST(Ida, InitialAccelerationsFromEquilibriumOrFromIdaCalcIc) {
  const double omega = 3.0, zeta = 0.1, q0 = 2.0, v0 = -1.0;
  const double expected = -2.0 * zeta * omega * v0 - omega * omega * q0;
  DampedOscillator problem(omega, zeta);
  for (IdaLinearSolver mode : both_modes) {
    IdaSettings s = ida(1e-8, mode);
    IdaIntegrator newton(problem, s);
    newton.initialise(0.0, vector_of({q0}), vector_of({v0}));
    EXPECT_NEAR(newton.a()[0], expected, 1e-12 * std::abs(expected));
    s.calc_ic = true;
    IdaIntegrator calc_ic(problem, s);
    calc_ic.initialise(0.0, vector_of({q0}), vector_of({v0}));
    EXPECT_NEAR(calc_ic.a()[0], expected, s.rtol * std::abs(expected)) << mode_name(mode);
    EXPECT_EQ(calc_ic.q()[0], q0);
    EXPECT_EQ(calc_ic.v()[0], v0);
  }
}

// v1 is algebraic: IDACalcIC replaces the inconsistent v1(0) = 0 by 2 q0 v0; the run follows the closed form.
TEST(Ida, AlgebraicRowGetsConsistentInitialValuesAndFollowsTheClosedForm) {
  ParabolicFollower problem(2.0 * pi);
  const Eigen::Vector2d q0(0.8, 0.1);
  const double u0 = 1.5, rtol = 1e-8, t_end = 1.0;  // one period
  for (IdaLinearSolver mode : both_modes) {
    IdaIntegrator integrator(problem, ida(rtol, mode));
    integrator.initialise(0.0, q0, Eigen::Vector2d(u0, 0.0));
    EXPECT_NEAR(integrator.v()[1], 2.0 * q0[0] * u0, 1e-3 * rtol) << mode_name(mode);
    EXPECT_NEAR(integrator.a()[0], -problem.omega() * problem.omega() * q0[0], 1e-6) << mode_name(mode);
    EXPECT_EQ(integrator.q()[0], q0[0]);
    EXPECT_EQ(integrator.q()[1], q0[1]);
    EXPECT_EQ(integrator.v()[0], u0);
    double worst_invariant = 0.0;
    for (int k = 1; k <= 10; ++k) {
      integrator.advance_to(0.1 * k);
      const Eigen::VectorXd& q = integrator.q();
      worst_invariant = std::max(worst_invariant, std::abs(q[1] - q[0] * q[0] - (q0[1] - q0[0] * q0[0])));
    }
    const auto [q_exact, v_exact] = problem.exact(q0, u0, t_end);
    const double scale = std::hypot(q0[0], u0 / problem.omega());
    std::printf("[ algebraic] %-7s: |dq| = %.2e, |dv| / omega = %.2e, max |q1 - q0^2 - c| = %.2e, steps %ld\n",
                mode_name(mode), (integrator.q() - q_exact).norm(), (integrator.v() - v_exact).norm() / problem.omega(),
                worst_invariant, integrator.statistics().steps);
    EXPECT_LT((integrator.q() - q_exact).norm(), allowed_error(rtol) * scale) << mode_name(mode);
    EXPECT_LT((integrator.v() - v_exact).norm() / problem.omega(), allowed_error(rtol) * scale) << mode_name(mode);
    EXPECT_LT(worst_invariant, allowed_error(rtol) * scale) << mode_name(mode);
  }
}

TEST(Ida, ReportsStepOrderAndWork) {
  DuffingOscillator problem;
  for (IdaLinearSolver mode : both_modes) {
    IdaIntegrator integrator(problem, ida(1e-6, mode));
    EXPECT_EQ(integrator.name(), "IDA");
    integrator.initialise(0.0, vector_of({1.0}), vector_of({0.0}));
    integrator.advance_to(5.0);
    const SolverStatistics& s = integrator.statistics();
    EXPECT_GT(s.steps, 10) << mode_name(mode);
    EXPECT_GT(s.residual_evaluations, s.steps);
    EXPECT_GT(s.jacobian_evaluations, 0);
    EXPECT_GT(s.factorizations, 0);
    EXPECT_GE(s.newton_iterations, s.steps);
    EXPECT_GT(s.wall_time, 0.0);
    EXPECT_GT(integrator.last_step(), 0.0);
    EXPECT_GE(integrator.current_order(), 1);
    EXPECT_LE(integrator.current_order(), 5);
  }
}

TEST(Ida, ValidatesItsSettings) {
  StiffTwoDof problem;
  const auto expect_rejected = [&](const IdaSettings& s, const std::string& setting) {
    try {
      IdaIntegrator integrator(problem, s);
      ADD_FAILURE() << setting << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(setting), std::string::npos) << e.what();
    }
  };
  IdaSettings s;
  s.rtol = 0.0;
  expect_rejected(s, "rtol");
  s = IdaSettings{};
  s.atol_q = {1e-8, 1e-8, 1e-8};
  expect_rejected(s, "atol_q must hold 1 or 2 values");
  s = IdaSettings{};
  s.atol_v = {1e-8, -1.0};
  expect_rejected(s, "atol_v[1]");
  s = IdaSettings{};
  s.max_order = 6;
  expect_rejected(s, "max_order");
  s = IdaSettings{};
  s.max_num_steps = 0;
  expect_rejected(s, "max_num_steps");
  s = IdaSettings{};
  s.max_step = -1.0;
  expect_rejected(s, "max_step");
  for (const double dcj : {0.0, 1.0, -0.1}) {
    s = IdaSettings{};
    s.jacobian_cj_change = dcj;
    expect_rejected(s, "jacobian_cj_change");
  }
  s = IdaSettings{};
  s.atol_q = {1e-6, 1e-9};  // one per coordinate is fine
  EXPECT_NO_THROW(IdaIntegrator(problem, s));
}

// ---------------------------------------------------------------------------------------------------
// Failures.

TEST(IdaFailure, ImpossibleToleranceIsAClearError) {
  UndampedOscillator problem(1.0, "platform.surge");
  IdaSettings s;
  s.rtol = 1e-30;
  s.atol_q = {1e-30};
  s.atol_v = {1e-30};
  IdaIntegrator integrator(problem, s);
  integrator.initialise(0.0, vector_of({1.0}), vector_of({0.0}));
  try {
    integrator.advance_to(1.0);
    FAIL() << "rtol = 1e-30 was met";
  } catch (const IntegrationError& e) {
    const std::string what = e.what();
    std::printf("[ failure  ] %s\n", what.c_str());
    EXPECT_NE(what.find("IDA: IDASolve failed at t = "), std::string::npos) << what;
    EXPECT_NE(what.find("IDA_TOO_MUCH_ACC"), std::string::npos) << what;
  }
}

TEST(IdaFailure, TooFewStepsIsAClearError) {
  UndampedOscillator problem(2.0 * pi);
  IdaSettings s = ida(1e-8, IdaLinearSolver::reduced);
  s.max_num_steps = 20;
  IdaIntegrator integrator(problem, s);
  integrator.initialise(0.0, vector_of({1.0}), vector_of({0.0}));
  try {
    integrator.advance_to(10.0);
    FAIL() << "10 periods in 20 steps at rtol = 1e-8";
  } catch (const IntegrationError& e) {
    const std::string what = e.what();
    std::printf("[ failure  ] %s\n", what.c_str());
    EXPECT_NE(what.find("IDASolve failed at t = "), std::string::npos) << what;
    EXPECT_NE(what.find("IDA_TOO_MUCH_WORK"), std::string::npos) << what;
    EXPECT_GT(e.time(), 0.0);
    EXPECT_LT(e.time(), 10.0);
    EXPECT_EQ(integrator.time(), e.time());  // the state of IDA's last step
  }
  EXPECT_EQ(integrator.statistics().steps, 20);
}

// q'' + q = 0 whose residual is NaN from t_bad on.
TEST(IdaFailure, NanResidualIsAClearError) {
  for (IdaLinearSolver mode : both_modes) {
    NanResidual problem(0.25);
    IdaIntegrator integrator(problem, ida(1e-6, mode));
    integrator.initialise(0.0, vector_of({1.0}), vector_of({0.0}));
    try {
      integrator.advance_to(1.0);
      FAIL() << "a NaN residual went unnoticed";
    } catch (const IntegrationError& e) {
      const std::string what = e.what();
      std::printf("[ failure  ] %s\n", what.c_str());
      EXPECT_NE(what.find("IDASolve failed at t = "), std::string::npos) << what;
      EXPECT_NE(what.find("IDA_RES_FAIL"), std::string::npos) << what;
      EXPECT_NE(what.find("the residual of platform.heave is not finite (nan) at t = "), std::string::npos) << what;
      EXPECT_LT(e.time(), 0.25);
      EXPECT_GT(e.time(), 0.0);
    }
  }
}

TEST(IdaFailure, RecoverableFailureIsRetriedWithASmallerStep) {
  for (IdaLinearSolver mode : both_modes) {
    RecoverableOnce problem(0.3, 0.6);
    const double rtol = 1e-8;
    IdaIntegrator integrator(problem, ida(rtol, mode));
    integrator.initialise(0.0, vector_of({1.0}), vector_of({0.0}));
    integrator.advance_to(2.0);
    EXPECT_EQ(problem.refused(), 1);
    EXPECT_GE(integrator.statistics().newton_failures, 1) << mode_name(mode);
    EXPECT_NEAR(integrator.q()[0], std::cos(2.0), allowed_error(rtol)) << mode_name(mode);
    EXPECT_NEAR(integrator.v()[0], -std::sin(2.0), allowed_error(rtol)) << mode_name(mode);
  }
}

TEST(IdaFailure, FatalStatusStopsWithTheProblemsExplanation) {
  FatalAfter problem;
  IdaIntegrator integrator(problem, ida(1e-6, IdaLinearSolver::reduced));
  integrator.initialise(0.0, vector_of({1.0}), vector_of({0.0}));
  try {
    integrator.advance_to(1.0);
    FAIL() << "a fatal status was ignored";
  } catch (const IntegrationError& e) {
    const std::string what = e.what();
    std::printf("[ failure  ] %s\n", what.c_str());
    EXPECT_NE(what.find("IDA_RES_FAIL"), std::string::npos) << what;
    EXPECT_NE(what.find("mooring line 3 broke"), std::string::npos) << what;
    EXPECT_LE(e.time(), 0.2);
  }
}

// An exception thrown by the problem inside a callback does not cross IDA: it becomes an IntegrationError.
// (Only IDA's Jacobians throw, not the one of the initial accelerations, c_q = 0.)
class ThrowingJacobian : public UndampedOscillator {
 public:
  ThrowingJacobian() : UndampedOscillator(1.0) {}
  Status jacobian(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& a, double c_q,
                  double c_v, double c_a, SparseMatrix& J) override {
    if (c_q != 0.0) throw std::runtime_error("dual-number overflow");
    return UndampedOscillator::jacobian(t, q, v, a, c_q, c_v, c_a, J);
  }
};

TEST(IdaFailure, ExceptionInACallbackBecomesAnIntegrationError) {
  ThrowingJacobian problem;
  IdaIntegrator integrator(problem, ida(1e-6, IdaLinearSolver::full));
  integrator.initialise(0.0, vector_of({1.0}), vector_of({0.0}));
  try {
    integrator.advance_to(1.0);
    FAIL() << "the exception vanished";
  } catch (const IntegrationError& e) {
    const std::string what = e.what();
    std::printf("[ failure  ] %s\n", what.c_str());
    EXPECT_NE(what.find("IDA_LSETUP_FAIL"), std::string::npos) << what;
    EXPECT_NE(what.find("the Jacobian callback threw at t = "), std::string::npos) << what;
    EXPECT_NE(what.find(": dual-number overflow"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace floatdyn
