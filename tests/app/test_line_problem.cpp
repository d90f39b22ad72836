// Dynamic mooring lines driven by prescribed fairlead motions (LineProblem): prescribed motions
// against their closed forms; the Jacobian of the assembled problem; static OC4 line against the
// elastic catenary of MODEL §7; energy conservation under Newmark; a line lowered onto the seabed;
// harmonic fairlead surge on the OC4 line.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "integrators/ida_integrator.hpp"
#include "integrators/newmark.hpp"
#include "tests/support/oc4_line.hpp"
#include "models/mooring/catenary.hpp"
#include "src/system/line_problem.hpp"
#include "src/system/static_equilibrium.hpp"
#include "tests/support/finite_difference.hpp"
#include "tests/support/hanging_catenary.hpp"
#include "tests/support/sea_states.hpp"

namespace floatdyn {
namespace {

using testing::central_difference;
using testing::hanging_elastic_catenary;
using testing::HangingLine;
using testing::relative_difference;

constexpr double pi = std::numbers::pi;
constexpr double rho = 1025.0;
constexpr double g = 9.80665;

// OC4 DeepCwind line 1 (MODEL §6, §7): span 796.732 m, height 186 m.
using testing::oc4_anchor;
using testing::oc4_fairlead;

using testing::oc4_type;

// With the line hydrodynamics of MODEL §4 / Table 4 (C_M = 2, i.e. Can = 1; Cdn = 1.2).
LineType oc4_wet_type() {
  LineType t = oc4_type();
  t.added_mass_normal = 1.0;
  t.drag_normal = 1.2;
  return t;
}

double oc4_weight() { return oc4_type().weight_in_water(rho, g); }

using testing::still_water;

Seabed oc4_penalty(double penetration = 0.005, double damping_ratio = 1.0) {
  return Seabed::penalty(SeabedPlane::flat(200.0),
                         SeabedPenalty::for_line(oc4_weight(), oc4_type().mass_per_length, penetration, damping_ratio));
}

LineProblem oc4_problem(int elements, Seabed seabed, PrescribedMotion motion = PrescribedMotion::fixed(oc4_fairlead),
                        LineType type = oc4_type()) {
  std::vector<DrivenLine> lines;
  lines.push_back({"line1", DynamicLine({LineSection{type, 835.5, elements}}, oc4_anchor, seabed), motion});
  return LineProblem(std::move(lines), still_water());
}

// ---------------------------------------------------------------------------------------------------
// Prescribed motion

TEST(PrescribedMotion, HarmonicHasItsDerivatives) {
  const Vector3 mean(1.0, 2.0, -3.0), amplitude(10.0, 0.0, 2.0);
  const double period = 50.0, phase = 0.3;
  const PrescribedMotion plain = PrescribedMotion::harmonic(mean, amplitude, period, phase);
  const double w = 2 * pi / period;
  for (double t : {0.0, 7.3, 31.0}) {
    const PointMotion<double> p = plain.at(t);
    EXPECT_LT((p.position - (mean + std::sin(w * t + phase) * amplitude)).norm(), 1e-12);
    EXPECT_LT((p.velocity - w * std::cos(w * t + phase) * amplitude).norm(), 1e-12);
    EXPECT_LT((p.acceleration + w * w * std::sin(w * t + phase) * amplitude).norm(), 1e-12);
  }
  // With a ramp: starts at rest at the mean, and r', r'' are the derivatives of r (central differences).
  const PrescribedMotion ramped = PrescribedMotion::harmonic(mean, amplitude, period, 0.0, 20.0);
  EXPECT_LT((ramped.at(0.0).position - mean).norm(), 1e-15);
  EXPECT_LT(ramped.at(0.0).velocity.norm(), 1e-15);
  const double h = 1e-4;
  for (double t : {3.0, 12.5, 19.99, 25.0}) {
    const PointMotion<double> p = ramped.at(t);
    const Vector3 dr = (ramped.at(t + h).position - ramped.at(t - h).position) / (2 * h);
    const Vector3 ddr = (ramped.at(t + h).velocity - ramped.at(t - h).velocity) / (2 * h);
    EXPECT_LT((p.velocity - dr).norm(), 1e-7) << t;
    EXPECT_LT((p.acceleration - ddr).norm(), 1e-7) << t;
  }
  EXPECT_LT((ramped.at(40.0).position - (mean + std::sin(w * 40.0) * amplitude)).norm(), 1e-12);  // after the ramp
  EXPECT_THROW(PrescribedMotion::harmonic(mean, amplitude, 0.0), std::invalid_argument);
}

// A natural cubic spline reproduces a straight line exactly, and interpolates r(t) = sin t on [0, 2 pi]
// (whose second derivative vanishes at both ends, as the natural spline's does) with errors of order
// h^4 in position, h^3 in velocity and h^2 in acceleration.
TEST(PrescribedMotion, TableIsANaturalCubicSpline) {
  const PrescribedMotion line = PrescribedMotion::table({0.0, 1.0, 3.0, 4.5}, {Vector3(0, 0, 0), Vector3(2, 1, -1),
                                                                              Vector3(6, 3, -3), Vector3(9, 4.5, -4.5)});
  const PointMotion<double> p = line.at(2.2);
  EXPECT_LT((p.position - Vector3(4.4, 2.2, -2.2)).norm(), 1e-12);
  EXPECT_LT((p.velocity - Vector3(2, 1, -1)).norm(), 1e-12);
  EXPECT_LT(p.acceleration.norm(), 1e-12);
  std::vector<double> errors[3];
  for (int n : {16, 32, 64}) {
    std::vector<double> times;
    std::vector<Vector3> positions;
    for (int k = 0; k <= n; ++k) {
      times.push_back(2 * pi * k / n);
      positions.push_back(Vector3(std::sin(times.back()), 0.0, 0.0));
    }
    const PrescribedMotion table = PrescribedMotion::table(times, positions);
    double e[3] = {0, 0, 0};
    for (int k = 0; k <= 997; ++k) {
      const double t = 2 * pi * k / 997;
      const PointMotion<double> m = table.at(t);
      e[0] = std::max(e[0], std::abs(m.position.x() - std::sin(t)));
      e[1] = std::max(e[1], std::abs(m.velocity.x() - std::cos(t)));
      e[2] = std::max(e[2], std::abs(m.acceleration.x() + std::sin(t)));
    }
    for (int d = 0; d < 3; ++d) errors[d].push_back(e[d]);
  }
  for (int d = 0; d < 3; ++d) {
    const double order = std::log2(errors[d][1] / errors[d][2]);
    std::printf("[ spline   ] derivative %d: errors %.3e %.3e %.3e, observed order %.2f\n", d, errors[d][0],
                errors[d][1], errors[d][2], order);
    EXPECT_NEAR(order, 4.0 - d, 0.3);
  }
  EXPECT_THROW(line.at(4.6), std::out_of_range);
  EXPECT_THROW(PrescribedMotion::table({0.0, 0.0}, {Vector3::Zero(), Vector3::Zero()}), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------------
// The assembled problem

TEST(LineProblem, NamesPatternAndJacobianOfTwoLines) {
  LineType wet = oc4_wet_type();
  wet.drag_tangential = 0.4;
  wet.friction_axial = 0.5;
  wet.friction_transverse = 0.8;
  wet.axial_damping = 1e7;
  std::vector<DrivenLine> lines;
  lines.push_back({"", DynamicLine({LineSection{wet, 835.5, 6}}, oc4_anchor, oc4_penalty(0.01)),
                   PrescribedMotion::harmonic(oc4_fairlead, Vector3(10, 0, 0), 50.0)});
  const Vector3 anchor2(-837.6, 0.0, -200.0), fairlead2(-40.868, 0.0, -14.0);
  lines.push_back({"", DynamicLine({LineSection{wet, 835.5, 5}}, anchor2, oc4_penalty(0.01)),
                   PrescribedMotion::harmonic(fairlead2, Vector3(10, 0, 0), 50.0)});
  WaveSettings settings;
  settings.depth = 200.0;
  SeaState sea;
  sea.waves = WaveField::regular(settings, 4.0, 10.0);
  LineProblem problem(std::move(lines), sea);
  EXPECT_EQ(problem.size(), 3 * 5 + 3 * 4);
  EXPECT_EQ(problem.offset(1), 15);
  EXPECT_EQ(problem.coordinate_name(0), "line1.node1.x");
  EXPECT_EQ(problem.coordinate_name(14), "line1.node5.z");
  EXPECT_EQ(problem.coordinate_name(17), "line2.node1.z");
  EXPECT_TRUE(problem.algebraic_rows().empty());
  EXPECT_EQ(problem.num_events(), 0);
  // Lines do not couple: no entry between them.
  EXPECT_FALSE(problem.pattern().contains(14, 15));
  EXPECT_TRUE(problem.pattern().contains(15, 18));

  const double t = 6.0;
  Eigen::VectorXd q = problem.catenary_positions(t);
  const int n = problem.size();
  Eigen::VectorXd v(n), a(n);
  for (int i = 0; i < n; ++i) {
    v[i] = 0.2 * std::sin(i + 0.5);
    a[i] = 0.1 * std::cos(1.3 * i);
    if (q[i] < -199.99 && i % 3 == 2) q[i] = -200.0 - 0.003;  // into the seabed
  }
  const auto residual_of = [&](const Eigen::VectorXd& qq, const Eigen::VectorXd& vv, const Eigen::VectorXd& aa) {
    Eigen::VectorXd r(n);
    EXPECT_EQ(problem.residual(t, qq, vv, aa, r), Status::ok);
    return r;
  };
  // Position steps of ~2e-7 m, small against the penalty smoothing eps = 0.5 mm (softplus curvature).
  const Eigen::MatrixXd fd = central_difference([&](const Eigen::VectorXd& x) { return residual_of(x, v, a); }, q, 1e-9) +
                             30.0 * central_difference([&](const Eigen::VectorXd& x) { return residual_of(q, x, a); }, v, 1e-7) +
                             900.0 * central_difference([&](const Eigen::VectorXd& x) { return residual_of(q, v, x); }, a, 1e-2);
  SparseMatrix J = problem.pattern().make_matrix();
  ASSERT_EQ(problem.jacobian(t, q, v, a, 1.0, 30.0, 900.0, J), Status::ok);
  std::printf("[ jacobian ] LineProblem relative difference to central differences %.2e\n",
              relative_difference(Eigen::MatrixXd(J), fd));
  EXPECT_LT(relative_difference(Eigen::MatrixXd(J), fd), 1e-7);
  // One evaluation for both (the Newton iterations that form a fresh J): the same residual and Jacobian as the
  // two calls (waves: the flow is sampled with its gradients, whose values are the plain samples').
  Eigen::VectorXd r_both(n);
  SparseMatrix J_both = problem.pattern().make_matrix();
  ASSERT_EQ(problem.blended_residual_and_jacobian({t, 0.0, 1.0}, q, v, a, 1.0, 30.0, 900.0, r_both, J_both), Status::ok);
  EXPECT_LT((r_both - residual_of(q, v, a)).cwiseAbs().maxCoeff(), 1e-12 * residual_of(q, v, a).cwiseAbs().maxCoeff());
  EXPECT_EQ((Eigen::MatrixXd(J_both) - Eigen::MatrixXd(J)).cwiseAbs().maxCoeff(), 0.0);
  // A table that ends before t is a fatal error naming the line.
  std::vector<DrivenLine> short_table;
  short_table.push_back({"short", DynamicLine({LineSection{wet, 835.5, 4}}, oc4_anchor),
                         PrescribedMotion::table({0.0, 1.0}, {oc4_fairlead, oc4_fairlead})});
  LineProblem bad(std::move(short_table), still_water());
  Eigen::VectorXd r(bad.size());
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(bad.size());
  EXPECT_EQ(bad.residual(2.0, z, z, z, r), Status::fatal);
  EXPECT_NE(bad.last_error().find("short"), std::string::npos) << bad.last_error();
}

// ---------------------------------------------------------------------------------------------------
// Statics against the elastic catenary

struct StaticLine {
  double fairlead_tension;  // N, |force on the fairlead|
  double horizontal;        // N
  double vertical;          // N
  double seabed_length;     // m, nodes in contact from the anchor
  double anchor_tension;    // N, first element
};

StaticLine static_line(int elements, Seabed seabed) {
  LineProblem problem = oc4_problem(elements, seabed);
  const StaticResult result = problem.solve_static();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(problem.size());
  Eigen::VectorXd r(problem.size());
  EXPECT_EQ(problem.residual(0.0, result.q, zero, zero, r), Status::ok);
  const LineEvaluation& ev = problem.evaluation(0);
  const Vector3 f = ev.fairlead_force;
  return {ev.fairlead_tension(), std::hypot(f.x(), f.y()), -f.z(),
          problem.line(0).seabed_length(result.q, oc4_fairlead), ev.anchor_tension()};
}

// MODEL §7: H = 900.6 kN, V = 628.9 kN, T = 1098.5 kN at the fairlead, 245.1 m on the seabed.
TEST(LineProblem, StaticOc4LineConvergesToTheElasticCatenary) {
  const CatenarySolution cat = solve_catenary({835.5, 7.536e8, oc4_weight(), 0.0}, 796.732, 186.0);
  const double tension = std::hypot(cat.fairlead_h, cat.fairlead_v);
  EXPECT_NEAR(tension, 1098.5e3, 0.05e3);
  EXPECT_NEAR(cat.seabed_length, 245.1, 0.05);
  double previous = 1.0;
  std::printf("[ catenary ] N    T_fairlead (kN)  error      H (kN)    V (kN)    seabed (m)  L - V/w (m)\n");
  for (int n : {10, 20, 50, 100}) {
    const StaticLine s = static_line(n, Seabed::constraint(SeabedPlane::flat(200.0)));
    const double error = std::abs(s.fairlead_tension / tension - 1.0);
    const double suspended_weight_length = 835.5 - s.vertical / oc4_weight();
    std::printf("[ catenary ] %-4d %-16.3f %-10.2e %-9.2f %-9.2f %-11.2f %.2f\n", n, s.fairlead_tension / 1e3, error,
                s.horizontal / 1e3, s.vertical / 1e3, s.seabed_length, suspended_weight_length);
    EXPECT_LT(error, previous) << n;
    previous = error;
    if (n >= 50) {
      EXPECT_LT(error, 0.005) << n;
    }
    // Length on the seabed: within one element of the catenary's, and L - V/w (the suspended part
    // carries its weight) closer still.
    EXPECT_NEAR(s.seabed_length, cat.seabed_length, 835.5 / n) << n;
    EXPECT_NEAR(suspended_weight_length, cat.seabed_length, 0.5 * 835.5 / n) << n;
    // No friction: the seabed part carries H to the anchor.
    EXPECT_NEAR(s.anchor_tension, s.horizontal, 1e-6 * s.horizontal) << n;
  }
}

// Penalty contact (static penetration 5 mm, eps 0.25 mm) against the unilateral constraint.
TEST(LineProblem, PenaltyAndConstraintStaticsAgree) {
  const StaticLine constraint = static_line(50, Seabed::constraint(SeabedPlane::flat(200.0)));
  const StaticLine penalty = static_line(50, oc4_penalty());
  std::printf("[ contact  ] fairlead tension: constraint %.4f kN, penalty %.4f kN; seabed %.1f m and %.1f m\n",
              constraint.fairlead_tension / 1e3, penalty.fairlead_tension / 1e3, constraint.seabed_length,
              penalty.seabed_length);
  EXPECT_NEAR(penalty.fairlead_tension, constraint.fairlead_tension, 0.01 * constraint.fairlead_tension);
  EXPECT_NEAR(penalty.anchor_tension, constraint.anchor_tension, 0.01 * constraint.anchor_tension);
}

// ---------------------------------------------------------------------------------------------------
// Dynamics with Newmark

struct LineRun {
  std::vector<double> time, energy, work;  // J: line energy, and the integral of the power into the line
  std::vector<std::vector<double>> tension;  // N, per step and element
  std::vector<double> fairlead_tension;      // N, per step
  double max_fairlead_tension = 0.0, min_fairlead_tension = 1e300;
  Eigen::VectorXd q, v;
  SolverStatistics statistics;
};

// Newmark (beta, gamma) = (1/4, 1/2) from (q0, v0) at t = 0 to t_end in steps h, recording the line's
// energy and the trapezoidal integral of LinePower::total() at every step.
LineRun run_newmark(LineProblem& problem, const Eigen::VectorXd& q0, const Eigen::VectorXd& v0, double h, double t_end) {
  NewmarkSettings settings;
  settings.step = h;
  NewmarkIntegrator integrator(problem, settings);
  integrator.initialise(0.0, q0, v0);
  LineRun run;
  const DynamicLine& line = problem.line(0);
  double previous_power = 0.0, work = 0.0;
  const long steps = std::lround(t_end / h);
  for (long k = 0; k <= steps; ++k) {
    if (k > 0) integrator.advance_to(k * h);
    const double t = integrator.time();
    Eigen::VectorXd r(problem.size());
    EXPECT_EQ(problem.residual(t, integrator.q(), integrator.v(), integrator.a(), r), Status::ok);
    const LineEvaluation& ev = problem.evaluation(0);
    const PointMotion<double> end = problem.fairlead(0).at(t);
    const double power = line.power(ev, integrator.v(), end).total();
    if (k > 0) work += 0.5 * h * (power + previous_power);
    previous_power = power;
    run.time.push_back(t);
    run.energy.push_back(line.energy(problem.sea(), integrator.q(), integrator.v(), end).total());
    run.work.push_back(work);
    run.tension.push_back(ev.tension);
    run.fairlead_tension.push_back(ev.fairlead_tension());
    run.max_fairlead_tension = std::max(run.max_fairlead_tension, ev.fairlead_tension());
    run.min_fairlead_tension = std::min(run.min_fairlead_tension, ev.fairlead_tension());
  }
  run.q = integrator.q();
  run.v = integrator.v();
  run.statistics = integrator.statistics();
  return run;
}

// Largest |E(t) - E(0) - W(t)| over the run (J): the energy balance defect.
double balance_defect(const LineRun& run) {
  double defect = 0.0;
  for (size_t k = 0; k < run.time.size(); ++k)
    defect = std::max(defect, std::abs(run.energy[k] - run.energy[0] - run.work[k]));
  return defect;
}

// A chain hanging between two fixed points 60 m apart (100 m long, 10 elements, no hydrodynamics, no
// damping, no seabed) starts from its equilibrium shape swung 60 degrees sideways about the line
// through its ends, and swings: kinetic + strain + weight potential is conserved by the equations, and
// Newmark's average-acceleration rule keeps it to an error of order h^2.
TEST(LineProblem, SwingingLineConservesEnergyToSecondOrder) {
  LineType chain;
  chain.diameter = 0.05;
  chain.mass_per_length = 50.0;
  chain.axial_stiffness = 1e7;
  const Vector3 end(60.0, 0.0, 0.0);
  std::vector<DrivenLine> lines;
  lines.push_back({"chain", DynamicLine({LineSection{chain, 100.0, 10}}, Vector3::Zero()), PrescribedMotion::fixed(end)});
  LineProblem problem(std::move(lines), still_water());
  const StaticResult rest = problem.solve_static();
  Eigen::VectorXd q0 = rest.q;
  const double angle = pi / 3;
  for (int i = 0; i < q0.size(); i += 3) {
    const double y = q0[i + 1], z = q0[i + 2];
    q0[i + 1] = std::cos(angle) * y - std::sin(angle) * z;
    q0[i + 2] = std::sin(angle) * y + std::cos(angle) * z;
  }
  const Eigen::VectorXd v0 = Eigen::VectorXd::Zero(problem.size());
  const double scale = problem.line(0).energy(problem.sea(), q0, v0, problem.fairlead(0).at(0.0)).potential -
                       problem.line(0).energy(problem.sea(), rest.q, v0, problem.fairlead(0).at(0.0)).potential;
  std::vector<double> drifts;
  for (double h : {0.02, 0.01, 0.005}) {
    const LineRun run = run_newmark(problem, q0, v0, h, 4.0);
    drifts.push_back(balance_defect(run) / scale);
    std::printf("[ energy   ] h = %.3f s: max |E(t) - E(0)| / (swing energy %.4g J) = %.3e\n", h, scale, drifts.back());
  }
  EXPECT_LT(drifts.back(), 1e-3);
  for (size_t k = 0; k + 1 < drifts.size(); ++k) EXPECT_NEAR(std::log2(drifts[k] / drifts[k + 1]), 2.0, 0.25);
}

// Largest difference of any element's tension between a run and a reference with a step `ratio` times
// smaller, at the run's instants up to t_max (N).
double tension_deviation(const LineRun& run, const LineRun& reference, size_t ratio, double t_max) {
  double deviation = 0.0;
  for (size_t k = 0; k < run.time.size() && run.time[k] <= t_max; ++k)
    for (size_t e = 0; e < run.tension[k].size(); ++e)
      deviation = std::max(deviation, std::abs(run.tension[k][e] - reference.tension[ratio * k][e]));
  return deviation;
}

// A small axial release of a short taut line (4 elements, fixed ends, neutrally buoyant, no hydrodynamic
// load) with MoorDyn's BA = -zeta (zeta 0.1 of critical for the element's axial mode, line_type.hpp): the
// free nodes start displaced along the line in the shape sin(j pi i / N) of the highest axial mode j = 3
// of the mass-spring chain, at rest. The modal coordinate then rings as one damped oscillator whose
// successive peaks fall by exp(-2 pi zeta_j / sqrt(1 - zeta_j^2)), zeta_j = zeta sin(j pi / (2 N)) (the chain
// mode's closed form), and whose damped period is 2 pi / (omega_j sqrt(1 - zeta_j^2)) with
// omega_j = (2 / L_e) sqrt(EA / w) sin(j pi / (2 N)). Newmark with 400 steps per period (its trapezoidal rule
// shifts the decay rate by about (omega h)^2 / 12 = 2e-5 of itself).
TEST(LineProblem, AxialReleaseDecaysAtTheRequestedFractionOfCritical) {
  LineType t;
  t.diameter = 0.1;
  t.mass_per_length = rho * pi * 0.01 / 4;
  t.axial_stiffness = 1e7;
  const int n = 4, j = 3;
  const double L = 100.0, D = 100.5, zeta = 0.1, Le = L / n;
  t.axial_damping = axial_damping_for_ratio(zeta, Le, t);
  const Vector3 anchor(0.0, 0.0, -50.0), fairlead = anchor + Vector3(D, 0.0, 0.0);
  std::vector<DrivenLine> lines;
  lines.push_back({"line1", DynamicLine({LineSection{t, L, n}}, anchor, Seabed()), PrescribedMotion::fixed(fairlead)});
  LineProblem problem(std::move(lines), still_water());
  const double omega = 2.0 / Le * std::sqrt(t.axial_stiffness / t.mass_per_length) * std::sin(j * pi / (2 * n));
  const double zeta_j = zeta * std::sin(j * pi / (2 * n));
  const double period = 2 * pi / (omega * std::sqrt(1 - zeta_j * zeta_j));
  Eigen::VectorXd q0(problem.size()), shape(problem.size());
  for (int i = 1; i < n; ++i) {
    shape.segment<3>(3 * (i - 1)) = Vector3(std::sin(j * pi * i / n), 0.0, 0.0);
    q0.segment<3>(3 * (i - 1)) = anchor + Vector3(D * i / n, 0.0, 0.0);
  }
  const Eigen::VectorXd rest = q0;
  q0 += 1e-3 * shape;  // m
  const double h = period / 400;
  NewmarkSettings settings;
  settings.step = h;
  NewmarkIntegrator integrator(problem, settings);
  integrator.initialise(0.0, q0, Eigen::VectorXd::Zero(problem.size()));
  std::vector<double> u;  // modal coordinate (m)
  u.push_back(1e-3);
  for (int k = 1; k <= 1600; ++k) {
    integrator.advance_to(k * h);
    u.push_back((integrator.q() - rest).dot(shape) / shape.squaredNorm());
  }
  // Peaks by a parabola through each sampled local maximum.
  std::vector<double> peak_time, peak_value;
  for (size_t k = 1; k + 1 < u.size(); ++k)
    if (u[k] > u[k - 1] && u[k] >= u[k + 1]) {
      const double d = 0.5 * (u[k - 1] - u[k + 1]) / (u[k - 1] - 2 * u[k] + u[k + 1]);
      peak_time.push_back((static_cast<double>(k) + d) * h);
      peak_value.push_back(u[k] - 0.25 * (u[k - 1] - u[k + 1]) * d);
    }
  ASSERT_GE(peak_value.size(), 3u);
  const double decrement = std::log(peak_value[0] / peak_value[2]) / 2;
  const double measured = decrement / std::sqrt(4 * pi * pi + decrement * decrement);
  const double measured_period = (peak_time[2] - peak_time[0]) / 2;
  std::printf("[ damping  ] axial release, N %d mode %d: zeta %.6f (closed form %.6f), damped period %.6f s (%.6f s)\n",
              n, j, measured, zeta_j, measured_period, period);
  EXPECT_NEAR(measured, zeta_j, 1e-4 * zeta_j);
  EXPECT_NEAR(measured_period, period, 1e-4 * period);
}

// The fairlead 15 m further from the anchor than its OC4 position at t = 0, moving there along a
// smoothstep over 30 s, then held; a table sampled every second to t_end (a natural spline through a
// table with long intervals overshoots).
const Vector3 lowering_start =
    oc4_fairlead + 15.0 * (oc4_fairlead - oc4_anchor).cwiseProduct(Vector3(1, 1, 0)).normalized();

PrescribedMotion lowering_motion(double t_end) {
  const double t_move = 30.0;
  std::vector<double> times;
  std::vector<Vector3> positions;
  for (int k = 0; k <= static_cast<int>(t_end); ++k) {
    const double s = std::min(k / t_move, 1.0);
    times.push_back(k);
    positions.push_back(lowering_start + (oc4_fairlead - lowering_start) * (s * s * (3 - 2 * s)));
  }
  return PrescribedMotion::table(times, positions);
}

LineType lowering_type() {
  LineType type = oc4_wet_type();
  type.axial_damping = 1.2e7;
  return type;
}

// The OC4 line (20 elements, Can = 1, Cdn = 1.2, axial damping) starts at rest in equilibrium with the
// fairlead 15 m further from the anchor, the whole chain lifted off the seabed, and the fairlead moves
// smoothly (smoothstep over 30 s) to its OC4 position: the chain is laid onto the seabed (penalty
// contact) node by node and settles to the static line: its length on the seabed and, on average, its
// tension (the lightly damped transverse modes still ring at a few cm/s). Each touchdown rings the
// unresolved axial modes (period 0.05 s) at h = 0.1 s; against a converged reference (h = 0.0125 s)
// the element tensions differ by little and converge under step halving: no spike that the reference
// does not have.
TEST(LineProblem, LineLoweredOntoTheSeabedSettlesWithoutTouchdownSpikes) {
  const LineType type = lowering_type();
  const double t_end = 150.0, t_touchdowns = 40.0;
  LineProblem problem = oc4_problem(20, oc4_penalty(), lowering_motion(t_end), type);
  const StaticResult initial = problem.solve_static();
  const int initial_contacts = problem.line(0).nodes_in_contact(initial.q, lowering_start);
  const Eigen::VectorXd v0 = Eigen::VectorXd::Zero(problem.size());
  const LineRun coarse = run_newmark(problem, initial.q, v0, 0.1, t_end);
  const LineRun medium = run_newmark(problem, initial.q, v0, 0.05, t_touchdowns);
  const LineRun reference = run_newmark(problem, initial.q, v0, 0.0125, t_touchdowns);

  LineProblem at_rest = oc4_problem(20, oc4_penalty(), PrescribedMotion::fixed(oc4_fairlead), type);
  const StaticResult rest = at_rest.solve_static();
  Eigen::VectorXd r(problem.size());
  ASSERT_EQ(at_rest.residual(0.0, rest.q, v0, v0, r), Status::ok);
  const double static_tension = at_rest.evaluation(0).fairlead_tension();
  const double seabed = problem.line(0).seabed_length(coarse.q, oc4_fairlead);
  const double static_seabed = at_rest.line(0).seabed_length(rest.q, oc4_fairlead);
  double mean = 0.0;  // fairlead tension over the last 30 s
  int samples = 0;
  for (size_t k = 0; k < coarse.time.size(); ++k)
    if (coarse.time[k] >= t_end - 30.0) {
      mean += coarse.fairlead_tension[k];
      ++samples;
    }
  mean /= samples;
  const double deviation_coarse = tension_deviation(coarse, reference, 8, t_touchdowns);
  const double deviation_medium = tension_deviation(medium, reference, 4, t_touchdowns);
  std::printf("[ lowering ] contact nodes %d -> %d; seabed %.1f m (static %.1f m, catenary 245.1 m); mean fairlead "
              "tension over the last 30 s %.2f kN (static %.2f kN); max |v| at the end %.3f m/s\n",
              initial_contacts, problem.line(0).nodes_in_contact(coarse.q, oc4_fairlead), seabed, static_seabed,
              mean / 1e3, static_tension / 1e3, coarse.v.cwiseAbs().maxCoeff());
  std::printf("[ lowering ] element tensions against h = 0.0125 s during the touchdowns: largest difference %.2f kN "
              "(h = 0.1 s), %.2f kN (h = 0.05 s); %ld Newton iterations in %ld steps (h = 0.1 s)\n",
              deviation_coarse / 1e3, deviation_medium / 1e3, coarse.statistics.newton_iterations,
              coarse.statistics.steps);
  EXPECT_EQ(initial_contacts, 0);
  EXPECT_DOUBLE_EQ(seabed, static_seabed);
  EXPECT_NEAR(seabed, 245.1, 835.5 / 20);
  EXPECT_NEAR(mean, static_tension, 0.005 * static_tension);
  EXPECT_LT(coarse.v.cwiseAbs().maxCoeff(), 0.1);
  EXPECT_LT(deviation_coarse, 0.02 * static_tension);
  EXPECT_LT(deviation_medium, 0.5 * deviation_coarse);
  EXPECT_LT(balance_defect(coarse), 1e-2 * std::abs(coarse.work.back()));
}

// The same lowering with the unilateral constraint (held nodes, touchdown events, IDA restarts) against
// the penalty contact (Newmark h = 0.025 s): fairlead and anchor tensions agree within 1 % of the static
// tension at every second, and the same nodes end on the seabed.
TEST(LineProblem, ConstraintAndPenaltyContactAgreeWhileLowering) {
  const double t_end = 150.0;
  LineProblem penalty = oc4_problem(20, oc4_penalty(), lowering_motion(t_end), lowering_type());
  LineProblem constraint = oc4_problem(20, Seabed::constraint(SeabedPlane::flat(200.0)), lowering_motion(t_end),
                                       lowering_type());
  const Eigen::VectorXd v0 = Eigen::VectorXd::Zero(penalty.size());
  const LineRun reference = run_newmark(penalty, penalty.solve_static().q, v0, 0.025, t_end);
  const StaticResult initial = constraint.solve_static();
  EXPECT_EQ(constraint.line(0).contacts().count(), 0);
  IdaSettings settings;
  settings.rtol = 1e-6;
  settings.atol_q = {1e-5};  // m
  settings.atol_v = {1e-5};  // m/s
  IdaIntegrator ida(constraint, settings);
  ida.initialise(0.0, initial.q, v0);
  double fairlead_difference = 0.0, anchor_difference = 0.0;
  Eigen::VectorXd r(constraint.size());
  for (int k = 1; k <= static_cast<int>(t_end); ++k) {
    ida.advance_to(k);
    ASSERT_EQ(constraint.residual(ida.time(), ida.q(), ida.v(), ida.a(), r), Status::ok);
    const LineEvaluation& ev = constraint.evaluation(0);
    const size_t kr = 40 * static_cast<size_t>(k);
    fairlead_difference = std::max(fairlead_difference, std::abs(ev.fairlead_tension() - reference.fairlead_tension[kr]));
    anchor_difference = std::max(anchor_difference, std::abs(ev.anchor_tension() - reference.tension[kr][0]));
  }
  const double static_tension = reference.fairlead_tension.back();
  const SolverStatistics& st = ida.statistics();
  std::printf("[ contact  ] lowering, constraint (IDA rtol 1e-6) against penalty (Newmark 0.025 s): largest tension "
              "difference %.2f kN at the fairlead, %.2f kN at the anchor; %d nodes held; IDA %ld steps, %ld error "
              "test failures, %ld Newton failures, %.3f s\n",
              fairlead_difference / 1e3, anchor_difference / 1e3, constraint.line(0).contacts().count(), st.steps,
              st.error_test_failures, st.newton_failures, st.wall_time);
  EXPECT_LT(fairlead_difference, 0.01 * static_tension);
  EXPECT_LT(anchor_difference, 0.01 * static_tension);
  EXPECT_EQ(constraint.line(0).contacts().count(), penalty.line(0).nodes_in_contact(reference.q, oc4_fairlead));
  const std::vector<bool> algebraic = constraint.algebraic_rows();
  EXPECT_EQ(std::count(algebraic.begin(), algebraic.end(), true), constraint.line(0).contacts().count());
}

// The constraint problem's events: one per free node, positive in a consistent state (held nodes pushed
// by the seabed, free nodes above it); a lift-off event releases a node and asks for a restart.
TEST(LineProblem, ConstraintEventsThroughTheProblem) {
  LineProblem problem = oc4_problem(20, Seabed::constraint(SeabedPlane::flat(200.0)));
  const StaticResult rest = problem.solve_static();
  EXPECT_EQ(problem.num_events(), 19);
  const int held = problem.line(0).contacts().count();
  EXPECT_EQ(held, 6);
  Eigen::VectorXd g(problem.num_events());
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(problem.size());
  ASSERT_EQ(problem.events(0.0, rest.q, zero, zero, g), Status::ok);
  EXPECT_GT(g.minCoeff(), 0.0);
  Eigen::VectorXd q = rest.q, v = zero;
  EXPECT_EQ(problem.handle_events(0.0, {held - 1}, {-1}, q, v), EventAction::reinitialise);
  EXPECT_EQ(problem.line(0).contacts().count(), held - 1);
  EXPECT_EQ(problem.handle_events(0.0, {10}, {+1}, q, v), EventAction::continue_integration);
}

// Harmonic surge of the fairlead, 10 m amplitude, 50 s period (ramped in over the first period), on the
// OC4 line with MODEL §4's line hydrodynamics and penalty seabed, Newmark h = 0.05 s, 20 and 50 elements,
// two periods: so slow a motion keeps the line near its quasi-static states, and the fairlead tension
// stays within 3 % of the elastic catenary's at the two extreme offsets; the two resolutions agree, and
// the energy balance (line energy change = work of the fairlead + hydrodynamic, damping and seabed
// power) closes.
TEST(LineProblem, HarmonicFairleadSurgeOnTheOc4Line) {
  LineType type = oc4_wet_type();
  type.axial_damping = 1.2e7;
  const PrescribedMotion surge = PrescribedMotion::harmonic(oc4_fairlead, Vector3(10.0, 0.0, 0.0), 50.0, 0.0, 50.0);
  // Quasi-static extremes at +-10 m surge.
  double qs_min = 1e300, qs_max = 0.0;
  for (double x : {-10.0, 10.0}) {
    const Vector3 d = oc4_fairlead + Vector3(x, 0, 0) - oc4_anchor;
    const CatenarySolution c = solve_catenary({835.5, 7.536e8, oc4_weight(), 0.0}, std::hypot(d.x(), d.y()), d.z());
    qs_min = std::min(qs_min, std::hypot(c.fairlead_h, c.fairlead_v));
    qs_max = std::max(qs_max, std::hypot(c.fairlead_h, c.fairlead_v));
  }
  std::vector<double> peaks;
  for (int n : {20, 50}) {
    LineProblem problem = oc4_problem(n, oc4_penalty(), surge, type);
    const StaticResult rest = problem.solve_static();
    const LineRun run = run_newmark(problem, rest.q, Eigen::VectorXd::Zero(problem.size()), 0.05, 100.0);
    const double defect = balance_defect(run);
    double input = 0.0;
    for (size_t k = 1; k < run.work.size(); ++k) input = std::max(input, std::abs(run.work[k]));
    std::printf("[ surge    ] N = %d: fairlead tension %.1f .. %.1f kN (quasi-static %.1f .. %.1f kN); energy "
                "balance defect %.3e of the largest |work| %.4g J; %ld Newton iterations in %ld steps, %.3f s\n",
                n, run.min_fairlead_tension / 1e3, run.max_fairlead_tension / 1e3, qs_min / 1e3, qs_max / 1e3,
                defect / input, input, run.statistics.newton_iterations, run.statistics.steps,
                run.statistics.wall_time);
    EXPECT_NEAR(run.max_fairlead_tension, qs_max, 0.03 * qs_max);
    EXPECT_NEAR(run.min_fairlead_tension, qs_min, 0.03 * qs_min);
    EXPECT_LT(defect, 1e-2 * input);
    peaks.push_back(run.max_fairlead_tension);
  }
  EXPECT_NEAR(peaks[0], peaks[1], 0.01 * peaks[1]);
}

// ---------------------------------------------------------------------------------------------------
// A line hanging freely between two points above the seabed (a jumper), longer than span + height

// The OC4 chain as a jumper from a point 140 m above the seabed to one 100 m away and 46 m higher: statics from
// the first guess against the closed form, tensions at both ends and the sag, converging at the truss's O(l^2).
void expect_hanging_statics_on_the_elastic_catenary(double length) {
  const Vector3 lower(0.0, 0.0, -60.0), upper(100.0, 0.0, -14.0);
  const HangingLine exact = hanging_elastic_catenary(100.0, 46.0, length, oc4_weight(), oc4_type().axial_stiffness);
  ASSERT_LT(exact.v_anchor, 0.0);  // the line leaves the lower point downwards: a true sag
  double previous = 1.0;
  for (int n : {20, 40, 80}) {
    std::vector<DrivenLine> lines;
    lines.push_back({"jumper", DynamicLine({LineSection{oc4_type(), length, n}}, lower, oc4_penalty()),
                     PrescribedMotion::fixed(upper)});
    LineProblem problem(std::move(lines), still_water());
    const StaticResult rest = problem.solve_static();
    const LineEvaluation& ev = problem.evaluation(0);
    const Vector3 fairlead = -ev.fairlead_force;  // the line's tension at the upper end, pulling it down
    const Vector3 anchor = ev.anchor_force;
    double lowest = lower.z();
    for (int i = 0; i < problem.line(0).nodes(); ++i)
      lowest = std::min(lowest, problem.line(0).node_position(i, rest.q, upper).z());
    const double fairlead_error = std::abs(ev.fairlead_tension() / std::hypot(exact.h, exact.v_fairlead) - 1.0);
    std::printf("[ jumper   ] L = %g m, N = %d: H %.3f kN (exact %.3f), V fairlead %.3f kN (%.3f), V anchor %.3f kN "
                "(%.3f), sag %.3f m (%.3f), %d Newton iterations\n",
                length, n, fairlead.x() / 1e3, exact.h / 1e3, fairlead.z() / 1e3, exact.v_fairlead / 1e3,
                anchor.z() / 1e3, exact.v_anchor / 1e3, lower.z() - lowest, exact.sag, rest.iterations);
    EXPECT_EQ(problem.line(0).nodes_in_contact(rest.q, upper), 0);
    const double order2 = std::pow(20.0 / n, 2);
    EXPECT_NEAR(fairlead.x(), exact.h, 1e-3 * order2 * exact.h);
    EXPECT_NEAR(anchor.x(), exact.h, 1e-3 * order2 * exact.h);  // the line pulls the lower point towards the upper
    const double weight = oc4_weight() * length;  // the vertical forces' errors are fractions of the line's weight
    EXPECT_NEAR(fairlead.z(), exact.v_fairlead, 1e-4 * order2 * weight);
    EXPECT_NEAR(anchor.z(), exact.v_anchor, 1e-4 * order2 * weight);
    EXPECT_NEAR(lower.z() - lowest, exact.sag, 0.1 * order2);
    EXPECT_LT(fairlead_error, previous) << n;
    previous = fairlead_error;
  }
}

// 180 m: longer than span + height = 146 m (the quasi-static catenary check would refuse it).
TEST(LineProblem, JumperLongerThanSpanPlusHeightHangsOnTheElasticCatenary) {
  expect_hanging_statics_on_the_elastic_catenary(180.0);
}

// 140 m: the catenary with its seabed at the lower end's level would rest 20 m of it there; hanging, it sags below.
TEST(LineProblem, JumperShorterThanSpanPlusHeightSagsBelowItsLowerEnd) {
  expect_hanging_statics_on_the_elastic_catenary(140.0);
}

// ---------------------------------------------------------------------------------------------------
// HHT-alpha with a prescribed fairlead

// The fairlead tension every `sample` seconds from the line's static equilibrium, integrated with `settings`.
std::vector<double> sampled_fairlead_tension(LineProblem& problem, const NewmarkSettings& settings, double t_end,
                                             double sample) {
  const Eigen::VectorXd q0 = problem.solve_static().q;
  NewmarkIntegrator integrator(problem, settings);
  integrator.initialise(0.0, q0, Eigen::VectorXd::Zero(q0.size()));
  std::vector<double> out;
  Eigen::VectorXd r(problem.size());
  for (long k = 0; k <= std::lround(t_end / sample); ++k) {
    if (k > 0) integrator.advance_to(static_cast<double>(k) * sample);
    EXPECT_EQ(problem.residual(integrator.time(), integrator.q(), integrator.v(), integrator.a(), r), Status::ok);
    out.push_back(problem.evaluation(0).fairlead_tension());
  }
  return out;
}

double largest_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0.0;
  for (size_t k = 0; k < a.size(); ++k) d = std::max(d, std::abs(a[k] - b[k]));
  return d;
}

// The 180 m jumper (40 elements, axial damping) with its upper end heaved 5 m at a 10 s period, ramped in over one
// period, for 20 s: HHT (alpha = -0.1) at h = 0.04, 0.02, 0.01 s against Newmark at h = 0.00125 s. HHT evaluates
// the equation at blended states; a fairlead taken at its exact position at t0 + (1 + alpha) h instead of blended
// offsets the top element's stretch by alpha (1 + alpha) h^2 r''/2, which EA/l turns into kilonewtons (12 kN at
// 0.04 s, 300 times Newmark's error). Blended as the state, HHT's error is Newmark's size and falls as h^2.
TEST(LineProblem, HhtWithAPrescribedFairleadConvergesToNewmarkAtSecondOrder) {
  LineType type = oc4_wet_type();
  type.axial_damping = 1e7;
  const Vector3 lower(0.0, 0.0, -60.0), upper(100.0, 0.0, -14.0);
  std::vector<DrivenLine> lines;
  lines.push_back({"jumper", DynamicLine({LineSection{type, 180.0, 40}}, lower, oc4_penalty()),
                   PrescribedMotion::harmonic(upper, Vector3(0.0, 0.0, 5.0), 10.0, 0.0, 10.0)});
  LineProblem problem(std::move(lines), still_water());
  const double t_end = 20.0, sample = 0.16;
  NewmarkSettings fine;
  fine.step = 0.00125;
  const std::vector<double> reference = sampled_fairlead_tension(problem, fine, t_end, sample);
  std::vector<double> hht_errors;
  for (double h : {0.04, 0.02, 0.01}) {
    NewmarkSettings newmark;
    newmark.step = h;
    const double newmark_error = largest_difference(sampled_fairlead_tension(problem, newmark, t_end, sample), reference);
    const double hht_error =
        largest_difference(sampled_fairlead_tension(problem, NewmarkSettings::hht(-0.1, h), t_end, sample), reference);
    std::printf("[ hht      ] h = %.2f s: largest fairlead tension error HHT %.4g N, Newmark %.4g N\n", h, hht_error,
                newmark_error);
    EXPECT_LT(hht_error, 1.5 * newmark_error) << h;
    hht_errors.push_back(hht_error);
  }
  const double order = std::log2(hht_errors[1] / hht_errors[2]);
  std::printf("[ hht      ] observed order %.2f (h = 0.02 -> 0.01 s)\n", order);
  EXPECT_GT(order, 1.8);
  EXPECT_LT(order, 2.3);
}

}  // namespace
}  // namespace floatdyn
