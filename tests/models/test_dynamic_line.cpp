// Dynamic mooring line (MODEL §4): hand-written Jacobians of the truss, Morison, seabed penalty,
// friction and constraint rows and of the fairlead-coupling partials against central finite
// differences; the small-vibration spectrum of a taut line against the discrete and continuous string;
// no-compression tension; catenary initial profile; constraint-mode rows and events.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "tests/support/oc4_line.hpp"
#include "models/mooring/catenary.hpp"
#include "models/mooring/dynamic_line.hpp"
#include "models/mooring/line_hydrodynamics.hpp"
#include "models/mooring/seabed.hpp"
#include "tests/support/finite_difference.hpp"
#include "tests/support/sea_states.hpp"

namespace floatdyn {
namespace {

using testing::central_difference;
using testing::relative_difference;

constexpr double pi = std::numbers::pi;
constexpr double rho = 1025.0;
constexpr double g = 9.80665;

using testing::oc4_type;

// The OC4 DeepCwind chain (MODEL §6), with hydrodynamic coefficients chosen so that every term is active.
LineType busy_type() {
  LineType t = oc4_type();
  t.axial_damping = axial_damping_for_ratio(0.8, 100.0, t);  // MoorDyn's BA = -0.8 on 100 m elements: 2.3e7 N s
  t.added_mass_normal = 1.0;
  t.added_mass_tangential = 0.4;
  t.drag_normal = 1.2;
  t.drag_tangential = 0.3;
  t.friction_axial = 0.6;
  t.friction_transverse = 1.0;
  return t;
}

using testing::oc4_anchor;
using testing::oc4_fairlead;

using testing::waves_and_current;

using testing::still_water;

// Dense matrix of the local pattern values.
Eigen::MatrixXd dense(const DynamicLine& line, const std::vector<double>& values) {
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(line.coordinates(), line.coordinates());
  const auto& entries = line.pattern_entries();
  for (size_t e = 0; e < entries.size(); ++e) J(entries[e].first, entries[e].second) += values[e];
  return J;
}

struct State {
  Eigen::VectorXd x, v, a;
  PointMotion<double> fairlead;
};

// A state with every node moving and accelerating, the nodes near the seabed pushed into it by 0.5 to
// 3 smoothing lengths (penalty) so that contact and friction are active.
State busy_state(const DynamicLine& line, double penetration_unit) {
  State s;
  s.x = line.initial_positions(oc4_fairlead, rho, g);
  const int n = line.coordinates();
  s.v.resize(n);
  s.a.resize(n);
  for (int i = 0; i < n; ++i) {
    s.v[i] = 0.3 * std::sin(1.7 * i + 0.4);
    s.a[i] = 0.2 * std::cos(2.3 * i + 0.1);
  }
  for (int node = line.first_free_node(); node < line.elements(); ++node) {
    double& z = s.x[line.node_coordinate(node) + 2];
    if (z < -199.999) z = -200.0 - penetration_unit * (0.5 + 0.4 * (node % 6));
  }
  s.fairlead = {oc4_fairlead + Vector3(0.7, -0.4, 0.3), Vector3(0.8, -0.3, 0.25), Vector3(0.15, 0.05, -0.1)};
  return s;
}

DynamicLine two_section_line(Seabed seabed, MassModel mass, bool free_end = false) {
  LineType light = busy_type();
  light.mass_per_length = 60.0;
  light.diameter = 0.06;
  light.axial_stiffness = 5e8;
  light.added_mass_tangential = 0.0;
  DynamicLineSettings settings;
  settings.mass = mass;
  settings.free_end = free_end;
  return DynamicLine({LineSection{busy_type(), 500.0, 5}, LineSection{light, 335.5, 4}}, oc4_anchor, seabed, settings,
                     {LineJoint{2000.0, 0.8}});
}

// A stiff penalty seabed (k 3e5 N/m^2, smoothing 1 cm, damping 5 s/m) and a stick-slip law whose bristles and
// slip velocity are of the size of busy_state's velocities, so that every branch of both is met.
SeabedPenalty busy_penalty() { return {3e5, 0.01, 5.0}; }
StickSlipFriction busy_stick_slip() {
  StickSlipFriction law;
  law.stick_displacement = 0.35;
  law.damping_time = 0.3;
  law.slip_velocity = 0.2;
  return law;
}

// Compares J = dR/dx, dR/dx', dR/dx'' and the fairlead partials with central differences.
void check_jacobians(const DynamicLine& line, const SeaState& sea, const State& s, double tolerance) {
  const double t = 3.7;
  LineEvaluation ev;
  const auto rows = [&](const Eigen::VectorXd& x, const Eigen::VectorXd& v, const Eigen::VectorXd& a,
                        const PointMotion<double>& f) {
    LineEvaluation e;
    line.evaluate(t, sea, x, v, a, f, e);
    return e;
  };
  const double step = 1e-7;
  const Eigen::MatrixXd fd_x =
      central_difference([&](const Eigen::VectorXd& x) { return rows(x, s.v, s.a, s.fairlead).residual; }, s.x, step);
  const Eigen::MatrixXd fd_v =
      central_difference([&](const Eigen::VectorXd& v) { return rows(s.x, v, s.a, s.fairlead).residual; }, s.v, step);
  // R is linear in the accelerations: a large step keeps the rounding of R (~1e6 N) small.
  const double linear_step = 1e-2;
  const Eigen::MatrixXd fd_a = central_difference(
      [&](const Eigen::VectorXd& a) { return rows(s.x, s.v, a, s.fairlead).residual; }, s.a, linear_step);
  line.evaluate(t, sea, s.x, s.v, s.a, s.fairlead, 1.0, 0.0, 0.0, ev);
  EXPECT_LT(relative_difference(dense(line, ev.jacobian), fd_x), tolerance) << "dR/dx";
  const Eigen::MatrixXd jx = dense(line, ev.jacobian);
  line.evaluate(t, sea, s.x, s.v, s.a, s.fairlead, 0.0, 1.0, 0.0, ev);
  EXPECT_LT(relative_difference(dense(line, ev.jacobian), fd_v), tolerance) << "dR/dx'";
  const Eigen::MatrixXd jv = dense(line, ev.jacobian);
  line.evaluate(t, sea, s.x, s.v, s.a, s.fairlead, 0.0, 0.0, 1.0, ev);
  EXPECT_LT(relative_difference(dense(line, ev.jacobian), fd_a), tolerance) << "dR/dx''";
  const Eigen::MatrixXd ja = dense(line, ev.jacobian);
  // The combination with the integrator's coefficients.
  line.evaluate(t, sea, s.x, s.v, s.a, s.fairlead, 1.0, 40.0, 1600.0, ev);
  EXPECT_LT(relative_difference(dense(line, ev.jacobian), jx + 40.0 * jv + 1600.0 * ja), 1e-12);

  // Fairlead partials: F(r, r', r'') and the last free node's rows against perturbed fairlead motions.
  const int last = line.node_coordinates() - 3;
  for (int kind = 0; kind < 3; ++kind) {
    const auto perturbed = [&](const Eigen::VectorXd& p) {
      PointMotion<double> f = s.fairlead;
      (kind == 0 ? f.position : kind == 1 ? f.velocity : f.acceleration) = p;
      const LineEvaluation e = rows(s.x, s.v, s.a, f);
      Eigen::VectorXd out(6);
      out << e.fairlead_force, e.residual.segment<3>(last);
      return out;
    };
    const Vector3 p0 = kind == 0 ? s.fairlead.position : kind == 1 ? s.fairlead.velocity : s.fairlead.acceleration;
    const Eigen::MatrixXd fd = central_difference(perturbed, p0, kind == 2 ? linear_step : step);
    const Matrix3& force = kind == 0   ? ev.force_d_fairlead_position
                           : kind == 1 ? ev.force_d_fairlead_velocity
                                       : ev.force_d_fairlead_acceleration;
    const Matrix3& row = kind == 0   ? ev.rows_d_fairlead_position
                         : kind == 1 ? ev.rows_d_fairlead_velocity
                                     : ev.rows_d_fairlead_acceleration;
    EXPECT_LT(relative_difference(force, fd.topRows<3>()), tolerance) << "dF/d fairlead, kind " << kind;
    EXPECT_LT(relative_difference(row, fd.bottomRows<3>(), 1e-3 * fd.cwiseAbs().maxCoeff()), tolerance)
        << "dR_{N-1}/d fairlead, kind " << kind;
    // dF/d(last free node).
    const auto by_node = [&](const Eigen::VectorXd& p) {
      Eigen::VectorXd x = s.x, v = s.v, a = s.a;
      (kind == 0 ? x : kind == 1 ? v : a).segment<3>(last) = p;
      return Eigen::VectorXd(rows(x, v, a, s.fairlead).fairlead_force);
    };
    const Eigen::VectorXd node0 = (kind == 0 ? s.x : kind == 1 ? s.v : s.a).segment<3>(last);
    const Matrix3& node = kind == 0   ? ev.force_d_node_position
                          : kind == 1 ? ev.force_d_node_velocity
                                      : ev.force_d_node_acceleration;
    EXPECT_LT(relative_difference(node, central_difference(by_node, node0, kind == 2 ? linear_step : step)), tolerance)
        << "dF/d node N-1, kind " << kind;
  }
}

TEST(DynamicLine, CountsNodesAndCoordinates) {
  const DynamicLine line = two_section_line(Seabed(), MassModel::lumped);
  EXPECT_EQ(line.elements(), 9);
  EXPECT_EQ(line.nodes(), 10);
  EXPECT_EQ(line.coordinates(), 24);
  EXPECT_DOUBLE_EQ(line.unstretched_length(), 835.5);
  EXPECT_DOUBLE_EQ(line.arclength(5), 500.0);
  EXPECT_DOUBLE_EQ(line.element_length(6), 335.5 / 4);
  EXPECT_EQ(line.element_type(6).mass_per_length, 60.0);
  // Block tridiagonal: 9 entries per block, 3 blocks per interior node, 2 at each end.
  EXPECT_EQ(line.pattern_entries().size(), static_cast<size_t>(9 * (3 * 8 - 2)));
  EXPECT_THROW(DynamicLine({LineSection{oc4_type(), 835.5, 1}}, oc4_anchor), std::invalid_argument);
  LineType bad = oc4_type();
  bad.axial_stiffness = 0.0;
  EXPECT_THROW(DynamicLine({LineSection{bad, 835.5, 10}}, oc4_anchor), std::invalid_argument);
}

TEST(DynamicLine, JacobiansMatchFiniteDifferencesWithPenaltySeabed) {
  const SeabedPenalty penalty{3e5, 0.01, 5.0};
  const Seabed seabed = Seabed::penalty(SeabedPlane::flat(200.0), penalty, 0.05);
  for (MassModel mass : {MassModel::lumped, MassModel::consistent}) {
    SCOPED_TRACE(mass == MassModel::lumped ? "lumped" : "consistent");
    const DynamicLine line = two_section_line(seabed, mass);
    const State s = busy_state(line, penalty.smoothing);
    LineEvaluation ev;
    line.evaluate(0.0, waves_and_current(), s.x, s.v, s.a, s.fairlead, ev);
    EXPECT_GT(line.nodes_in_contact(s.x, s.fairlead.position), 1);  // contact and friction are active
    check_jacobians(line, waves_and_current(), s, 2e-7);
  }
}

// Stick-slip friction: the bristle coordinates' rows and the friction on the node rows, with bristles of every
// size up to about d_s (their states are the velocities 0.3 sin(...) of busy_state), node velocities of both
// signs against them and a slip velocity that puts z . v_t on the ramp's bend; then the same with the bristles
// anchored (statics), where z is a function of the node's displacement from its anchor.
TEST(DynamicLine, JacobiansMatchFiniteDifferencesWithStickSlipFriction) {
  const SeabedPenalty penalty = busy_penalty();
  const StickSlipFriction law = busy_stick_slip();
  for (bool sloped : {false, true}) {
    SCOPED_TRACE(sloped ? "sloped seabed" : "flat seabed");
    const SeabedPlane plane = sloped ? SeabedPlane::sloped(Vector3(0.0, 0.0, -200.0), Vector3(0.03, -0.02, 1.0))
                                     : SeabedPlane::flat(200.0);
    const Seabed seabed = Seabed::penalty(plane, penalty, 0.05).with_stick_slip(law);
    DynamicLine line = two_section_line(seabed, MassModel::consistent);
    EXPECT_EQ(line.coordinates(), 24 + 16);
    EXPECT_EQ(line.bristle_coordinate(3), 24 + 4);
    const State s = busy_state(line, penalty.smoothing);
    EXPECT_GT(line.nodes_in_contact(s.x, s.fairlead.position), 1);
    check_jacobians(line, waves_and_current(), s, 2e-7);
    Eigen::VectorXd anchors = s.x;
    for (int i = 1; i < line.elements(); ++i)
      anchors.segment<3>(3 * (i - 1)) += Vector3(0.3 * std::sin(1.3 * i), 0.25 * std::cos(0.7 * i), 0.01);
    line.anchor_bristles(anchors);
    SCOPED_TRACE("anchored");
    check_jacobians(line, waves_and_current(), s, 2e-7);
  }
  EXPECT_THROW(Seabed::constraint(SeabedPlane::flat(200.0)).with_stick_slip(law), std::invalid_argument);
}

TEST(DynamicLine, JacobiansMatchFiniteDifferencesInConstraintMode) {
  for (bool sloped : {false, true}) {
    SCOPED_TRACE(sloped ? "sloped seabed" : "flat seabed");
    const SeabedPlane plane = sloped ? SeabedPlane::sloped(Vector3(0.0, 0.0, -200.0), Vector3(0.03, -0.02, 1.0))
                                     : SeabedPlane::flat(200.0);
    DynamicLine line = two_section_line(Seabed::constraint(plane, 0.05), MassModel::consistent);
    const State s = busy_state(line, 0.002);
    line.hold_nodes_near_seabed(s.x, s.fairlead.position, 1.0);
    ASSERT_GE(line.contacts().count(), 2);
    const std::vector<bool> algebraic = line.algebraic_rows();
    EXPECT_EQ(std::count(algebraic.begin(), algebraic.end(), true), line.contacts().count());
    check_jacobians(line, waves_and_current(), s, 2e-7);
  }
}

// A free end (node 0 no anchor, a coordinate as the others): hanging from the fairlead to the seabed and lying on it
// towards the anchor point, so that its lying nodes, node 0 among them, carry the seabed's penalty and friction
// (node 0's friction on the one-sided chord x_1 - x_0); every seabed mode and both masses.
TEST(DynamicLine, FreeEndJacobiansMatchFiniteDifferences) {
  const SeabedPenalty penalty = busy_penalty();
  const StickSlipFriction law = busy_stick_slip();
  const Seabed seabeds[] = {Seabed::penalty(SeabedPlane::flat(200.0), penalty, 0.05),
                            Seabed::penalty(SeabedPlane::flat(200.0), penalty, 0.05).with_stick_slip(law),
                            Seabed::constraint(SeabedPlane::flat(200.0), 0.05)};
  const char* names[] = {"penalty", "stick-slip", "constraint"};
  for (int k = 0; k < 3; ++k)
    for (MassModel mass : {MassModel::lumped, MassModel::consistent}) {
      SCOPED_TRACE(std::string(names[k]) + (mass == MassModel::lumped ? ", lumped" : ", consistent"));
      DynamicLine line = two_section_line(seabeds[k], mass, true);
      EXPECT_EQ(line.first_free_node(), 0);
      EXPECT_EQ(line.node_coordinates(), 27);
      EXPECT_EQ(line.pattern_entries().size(), static_cast<size_t>(9 * (3 * 9 - 2)) + (k == 1 ? 16u * 9u : 0u));
      State s = busy_state(line, k == 2 ? 0.002 : penalty.smoothing);
      // The layout (hanging from the fairlead, then lying towards the anchor point) leaves every element at its
      // unstretched length, inside the no-compression smoothing (|e| < e0), whose tension bends too sharply for
      // the finite differences' step: stretch the line by 1e-4 about the fairlead, the lying nodes (pushed into
      // the seabed by busy_state) horizontally only.
      for (int i = 0; i < line.elements(); ++i) {
        auto p = s.x.segment<3>(line.node_coordinate(i));
        const double z = p.z();
        p = oc4_fairlead + (1.0 + 1e-4) * (p - oc4_fairlead);
        if (z < -199.999) p.z() = z;
      }
      EXPECT_LT(s.x[2], -200.0);  // node 0 in the seabed
      if (k == 2) {
        line.hold_nodes_near_seabed(s.x, s.fairlead.position, 1.0);
        EXPECT_TRUE(line.contacts().held(0));
      }
      check_jacobians(line, waves_and_current(), s, 2e-7);
      LineEvaluation ev;
      line.evaluate(0.0, waves_and_current(), s.x, s.v, s.a, s.fairlead, ev);
      EXPECT_EQ(ev.anchor_force, Vector3::Zero());
      EXPECT_NE(ev.seabed_force[0], Vector3::Zero());
    }
}

// A chain hanging from a point, its lower end free, in still water with no seabed: the equilibrium is vertical
// and known in closed form (element e from the free end carries the weight below it, w L_e (e + 1/2) with
// lumped mass), and the lateral modes are the hanging chain's (Bernoulli; Rayleigh, Theory of Sound §2.2):
// omega_n = (j_{0,n} / 2) sqrt(w / (m_a L)), j_{0,n} the zeros of J_0 (2.404826, 5.520078, 8.653728), w the
// weight in water per length and m_a = m + C_a rho pi d^2 / 4 the mass with the normal added mass. Second order
// in 1 / N; at N = 40 the first two within 0.5 %, the third within 1 %.
TEST(DynamicLine, FreeHangingChainHasTheBesselModes) {
  LineType t = oc4_type();
  t.axial_stiffness = 1e9;  // nearly inextensible (stretch below 1e-4), every element strained beyond e0
  t.added_mass_normal = 1.0;
  const double L = 100.0;
  const double w = t.weight_in_water(rho, g);
  const double m_a = t.mass_per_length + rho * pi * t.diameter * t.diameter / 4;
  const double zeros[3] = {2.404825557695773, 5.520078110286311, 8.653727912911013};
  const Vector3 top(3.0, -2.0, -10.0);
  std::vector<double> previous(3, 0.0);
  for (int n : {10, 20, 40}) {
    DynamicLineSettings settings;
    settings.free_end = true;
    const DynamicLine line({LineSection{t, L, n}}, top - Vector3(0.0, 0.0, 50.0), Seabed(), settings);
    // The closed-form equilibrium, from the free end up.
    Eigen::VectorXd x(line.coordinates());
    double z = top.z();
    std::vector<double> height(static_cast<size_t>(n + 1));
    height[static_cast<size_t>(n)] = z;
    for (int e = n - 1; e >= 0; --e) {
      const double tension = w * (L / n) * (e + 0.5);
      z -= (L / n) * (1.0 + tension / t.axial_stiffness);
      height[static_cast<size_t>(e)] = z;
    }
    for (int i = 0; i < n; ++i) x.segment<3>(3 * i) = Vector3(top.x(), top.y(), height[static_cast<size_t>(i)]);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(line.coordinates());
    const PointMotion<double> end{top, Vector3::Zero(), Vector3::Zero()};
    LineEvaluation ev;
    line.evaluate(0.0, still_water(), x, zero, zero, end, ev);
    EXPECT_LT(ev.residual.cwiseAbs().maxCoeff(), 1e-9 * w * L) << "N " << n;
    EXPECT_NEAR(ev.fairlead_force.z(), -w * L, 1e-9 * w * L);  // the whole weight hangs from the top
    EXPECT_NEAR(ev.tension.front(), 0.5 * w * L / n, 1e-6 * w * L);
    line.evaluate(0.0, still_water(), x, zero, zero, end, 1.0, 0.0, 0.0, ev);
    const Eigen::MatrixXd K = dense(line, ev.jacobian);
    line.evaluate(0.0, still_water(), x, zero, zero, end, 0.0, 0.0, 1.0, ev);
    const Eigen::MatrixXd M = dense(line, ev.jacobian);
    Eigen::MatrixXd k(n, n), m(n, n);  // the x (lateral) coordinates of nodes 0..N-1
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        k(i, j) = K(3 * i, 3 * j);
        m(i, j) = M(3 * i, 3 * j);
      }
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> modes(k, m);
    for (int mode = 0; mode < 3; ++mode) {
      const double expected = zeros[mode] / 2 * std::sqrt(w / (m_a * L));
      const double error = std::abs(std::sqrt(modes.eigenvalues()[mode]) / expected - 1.0);
      std::printf("[ hanging  ] N %-3d mode %d omega %.6f rad/s, closed form %.6f, relative error %.2e\n", n, mode + 1,
                  std::sqrt(modes.eigenvalues()[mode]), expected, error);
      if (n == 40) {  // observed orders 1.84, 1.99, 1.95 from N = 20; errors 2.2e-4, 2.4e-3, 9.7e-3
        EXPECT_NEAR(std::log2(previous[static_cast<size_t>(mode)] / error), 2.0, 0.2) << "mode " << mode + 1;
        EXPECT_LT(error, mode < 2 ? 0.005 : 0.01) << "mode " << mode + 1;
      }
      previous[static_cast<size_t>(mode)] = error;
    }
  }
}

TEST(DynamicLine, JacobiansMatchFiniteDifferencesWithoutSeabedNearSlack) {
  // A line hanging clear of any seabed with its upper elements taut and two elements shortened into
  // the slack range: T = 0 there, and the Jacobian of the rest stays exact.
  LineType t = busy_type();
  t.axial_stiffness = 1e6;
  const DynamicLine line({LineSection{t, 100.0, 6}}, Vector3::Zero());
  State s;
  s.x.resize(line.coordinates());
  for (int i = 1; i < 6; ++i) s.x.segment<3>(3 * (i - 1)) = Vector3(12.0 * i, 0.3 * i * (6 - i), -2.0 * i * (6 - i));
  s.x.segment<3>(3) = s.x.segment<3>(0) + Vector3(10.0, 0.0, 0.0);  // element 1: 10 m < 16.7 m, slack
  s.v = Eigen::VectorXd::Constant(line.coordinates(), 0.1);
  s.a = Eigen::VectorXd::Constant(line.coordinates(), -0.05);
  s.fairlead = {Vector3(95.0, 0.0, 5.0), Vector3(0.5, 0.0, 0.0), Vector3::Zero()};
  LineEvaluation ev;
  line.evaluate(0.0, still_water(), s.x, s.v, s.a, s.fairlead, ev);
  EXPECT_EQ(ev.tension[1], 0.0);
  EXPECT_GT(ev.tension[5], 0.0);
  check_jacobians(line, still_water(), s, 2e-7);
}

TEST(LineHydrodynamics, ElementLoadDerivativesMatchFiniteDifferences) {
  const LineType type = busy_type();
  const SeaState sea = waves_and_current();
  const double t = 1.3, L = 20.0;
  const Vector3 xa(3.0, -2.0, -40.0), xb(15.0, 4.0, -25.0);
  const Vector3 va(0.4, -0.2, 0.1), vb(-0.3, 0.5, 0.2), aa(0.1, 0.2, -0.3), ab(-0.2, 0.1, 0.05);
  // y = [x_A, x_B, v_A, v_B, a_A, a_B]; forces [F_A, F_B].
  Eigen::VectorXd y(18);
  y << xa, xb, va, vb, aa, ab;
  for (double own : {0.5, 1.0 / 3.0}) {
    const double other = own == 0.5 ? 0.0 : 1.0 / 6.0;
    const auto forces = [&](const Eigen::VectorXd& z) {
      ElementLoad load;
      const Vector3 p = 0.5 * (z.segment<3>(0) + z.segment<3>(3));
      morison_element_load(type, L, rho, sample_element_flow(sea, p, t, false), z.segment<3>(0), z.segment<3>(3),
                           z.segment<3>(6), z.segment<3>(9), z.segment<3>(12), z.segment<3>(15), own, other, false,
                           load);
      Eigen::VectorXd f(6);
      f << load.force[0], load.force[1];
      return f;
    };
    const Eigen::MatrixXd fd = central_difference(forces, y, 1e-7);
    ElementLoad load;
    morison_element_load(type, L, rho, sample_element_flow(sea, 0.5 * (xa + xb), t, true), xa, xb, va, vb, aa, ab, own,
                         other, true, load);
    Eigen::MatrixXd analytic(6, 18);
    for (int p = 0; p < 2; ++p)
      for (int q = 0; q < 2; ++q) {
        analytic.block<3, 3>(3 * p, 3 * q) = load.d_position[p][q];
        analytic.block<3, 3>(3 * p, 6 + 3 * q) = load.d_velocity[p][q];
        analytic.block<3, 3>(3 * p, 12 + 3 * q) = load.d_acceleration[p][q];
      }
    EXPECT_LT(relative_difference(analytic, fd), 1e-7);
  }
}

// Closed forms: a horizontal element across a uniform current U along y (no waves), at rest: the drag
// is normal, 1/2 rho Cdn d L U^2 along y, half on each node; along the element axis nothing. An element
// along the current feels the tangential drag 1/2 rho Cdt pi d L U^2. With an acceleration a along y the
// added mass adds -rho V Can a / 2 (lumped) on each node.
TEST(LineHydrodynamics, DragAndAddedMassHaveTheirClosedForms) {
  const LineType type = busy_type();
  SeaState sea = still_water();
  const double speed = 1.5, L = 10.0;
  sea.current = Current::uniform(speed, pi / 2);
  const Vector3 zero = Vector3::Zero();
  ElementLoad load;
  const ElementFlow flow = sample_element_flow(sea, Vector3(5.0, 0.0, -50.0), 0.0, false);
  morison_element_load(type, L, rho, flow, Vector3(0.0, 0.0, -50.0), Vector3(L, 0.0, -50.0), zero, zero,
                       Vector3(0.0, 0.2, 0.0), Vector3(0.0, 0.2, 0.0), 0.5, 0.0, false, load);
  const double normal = 0.5 * rho * type.drag_normal * type.diameter * L * speed * speed;
  const double added = rho * type.area() * L * type.added_mass_normal * 0.2;
  EXPECT_NEAR(load.force[0].y(), 0.5 * normal - 0.5 * added, 1e-9 * normal);
  EXPECT_NEAR(load.force[1].y(), 0.5 * normal - 0.5 * added, 1e-9 * normal);
  EXPECT_NEAR(load.force[0].x(), 0.0, 1e-12 * normal);
  morison_element_load(type, L, rho, flow, Vector3(0.0, 0.0, -50.0), Vector3(0.0, L, -50.0), zero, zero, zero, zero,
                       0.5, 0.0, false, load);
  const double tangential = 0.5 * rho * type.drag_tangential * pi * type.diameter * L * speed * speed;
  EXPECT_NEAR(load.force[0].y() + load.force[1].y(), tangential, 1e-9 * tangential);
}

TEST(Seabed, PenaltyAndFrictionDerivativesMatchFiniteDifferences) {
  const SeabedPenalty p = SeabedPenalty::for_line(1065.0, 113.35, 0.005, 0.8);
  EXPECT_NEAR(p.stiffness, 1065.0 / 0.005, 1e-9);
  EXPECT_NEAR(p.smoothing, 0.05 * 0.005, 1e-15);
  EXPECT_NEAR(p.damping * p.stiffness * 0.005, 2.0 * 0.8 * std::sqrt(p.stiffness * 113.35), 1e-9);
  const double l = 16.7;
  for (double d : {-0.02, -0.004, -0.0003, 0.0, 0.0002, 0.001}) {
    for (double vn : {-0.2, 0.05}) {
      const PenaltyNormalForce f = penalty_normal_force(p, l, d, vn);
      const double h = 1e-8;
      const auto total = [&](double dd, double vv) { return penalty_normal_force(p, l, dd, vv).total; };
      const double fd_d = (total(d + h, vn) - total(d - h, vn)) / (2 * h);
      const double fd_v = (total(d, vn + h) - total(d, vn - h)) / (2 * h);
      const double fd_e = (penalty_normal_force(p, l, d + h, vn).elastic - penalty_normal_force(p, l, d - h, vn).elastic) /
                          (2 * h);
      EXPECT_NEAR(f.d_total_d_distance, fd_d, 1e-6 * p.stiffness * l) << d;
      EXPECT_NEAR(f.d_total_d_normal_velocity, fd_v, 1e-6 * std::abs(fd_v) + 1e-12) << d;
      EXPECT_NEAR(f.d_elastic_d_distance, fd_e, 1e-6 * p.stiffness * l) << d;
    }
  }
  // The damping at the static penetration delta_s is that of a linear damper 2 zeta sqrt(k m) l, and a
  // fast lift-off leaves (almost) no force: the seabed does not pull.
  const PenaltyNormalForce at_rest = penalty_normal_force(p, l, -0.005, 0.0);
  EXPECT_NEAR(at_rest.total, at_rest.elastic, 1e-12 * at_rest.elastic);
  EXPECT_NEAR(at_rest.d_total_d_normal_velocity, -2.0 * 0.8 * std::sqrt(p.stiffness * 113.35) * l,
              1e-6 * 2.0 * 0.8 * std::sqrt(p.stiffness * 113.35) * l);
  EXPECT_GT(penalty_normal_force(p, l, -0.005, 1.0).total, 0.0);
  EXPECT_LT(penalty_normal_force(p, l, -0.005, 1.0).total, 1e-6 * at_rest.elastic);
  // Deep in: the elastic force is k l delta (softplus(s) -> s); far above: nothing.
  EXPECT_NEAR(penalty_normal_force(p, l, -0.01, 0.0).elastic, p.stiffness * l * 0.01, 1e-9 * p.stiffness * l * 0.01);
  EXPECT_LT(penalty_normal_force(p, l, 0.01, 0.0).elastic, 1e-10);

  const SeabedPlane plane = SeabedPlane::sloped(Vector3(1.0, 2.0, -100.0), Vector3(0.1, 0.05, 1.0));
  const double mu_a = 0.6, mu_t = 1.1, v_c = 0.02, fn = 5000.0;
  Eigen::VectorXd y(7);  // [F_n, v, c]
  y << fn, 0.03, -0.05, 0.01, 10.0, 4.0, -1.0;
  const auto force = [&](const Eigen::VectorXd& z) {
    return Eigen::VectorXd(seabed_friction(plane, mu_a, mu_t, v_c, z[0], z.segment<3>(1), z.segment<3>(4)).force);
  };
  const Eigen::MatrixXd fd = central_difference(force, y, 1e-7);
  const FrictionForce f = seabed_friction(plane, mu_a, mu_t, v_c, fn, y.segment<3>(1), y.segment<3>(4));
  Eigen::MatrixXd analytic(3, 7);
  analytic << f.d_normal_force, f.d_velocity, f.d_chord;
  EXPECT_LT(relative_difference(analytic, fd), 1e-7);
  EXPECT_NEAR(f.force.dot(plane.normal), 0.0, 1e-9 * fn);  // in the plane
  EXPECT_LT(f.force.dot(y.segment<3>(1)), 0.0);              // opposes the sliding
  // Fast sliding along the line's direction: Coulomb mu_a F_n; across it: mu_t F_n.
  const Vector3 t = (plane.normal.cross(Vector3::UnitY())).normalized();
  const FrictionForce along = seabed_friction(plane, mu_a, mu_t, 1e-6, fn, 2.0 * t, 5.0 * t);
  EXPECT_NEAR(along.force.norm(), mu_a * fn, 1e-6 * fn);
  const FrictionForce across = seabed_friction(plane, mu_a, mu_t, 1e-6, fn, 2.0 * plane.normal.cross(t), 5.0 * t);
  EXPECT_NEAR(across.force.norm(), mu_t * fn, 1e-6 * fn);
}

// Small transverse vibration of a taut, neutrally buoyant line (no weight in water, no added mass) of
// unstretched length L between fixed ends a distance D > L apart, tension T0 = EA (D - L) / L. Each
// element of current length h = D / N has the transverse stiffness T0 / h, so with lumped masses
// m_e = m L / N on the interior nodes the chain has the spectrum
//     omega_k = 2 sqrt(T0 / (m_e h)) sin(k pi / (2 N)),
// and with the consistent mass 6 T0 (1 - cos theta) / (m_e h (2 + cos theta)), theta = k pi / N; both
// tend to the taut string's f_k = k / (2 D) sqrt(T0 / mu), mu = m L / D (mass per current length).
// Modes from K phi = omega^2 M phi with K = dR/dx, M = dR/dx'' of the line's Jacobian.
TEST(DynamicLine, TautLineHasTheStringSpectrum) {
  LineType t;
  t.diameter = 0.1;
  t.mass_per_length = rho * pi * 0.01 / 4;  // neutrally buoyant
  t.axial_stiffness = 1e7;
  const double L = 100.0, D = 101.0;
  const double T0 = t.axial_stiffness * (D - L) / L;
  const double mu = t.mass_per_length * L / D;
  std::printf("[ string   ] continuous f1 = %.6f Hz\n", 1 / (2 * D) * std::sqrt(T0 / mu));
  double previous_lumped = 0.0, previous_consistent = 0.0;
  for (int n : {10, 20, 40}) {
    for (MassModel mass : {MassModel::lumped, MassModel::consistent}) {
      DynamicLineSettings settings;
      settings.mass = mass;
      const DynamicLine line({LineSection{t, L, n}}, Vector3::Zero(), Seabed(), settings);
      Eigen::VectorXd x(line.coordinates());
      for (int i = 1; i < n; ++i) x.segment<3>(3 * (i - 1)) = Vector3(D * i / n, 0.0, 0.0);
      const Eigen::VectorXd zero = Eigen::VectorXd::Zero(line.coordinates());
      const PointMotion<double> end{Vector3(D, 0.0, 0.0), Vector3::Zero(), Vector3::Zero()};
      LineEvaluation ev;
      line.evaluate(0.0, still_water(), x, zero, zero, end, ev);
      EXPECT_LT(ev.residual.cwiseAbs().maxCoeff(), 1e-9 * T0);  // the straight line is in equilibrium
      line.evaluate(0.0, still_water(), x, zero, zero, end, 1.0, 0.0, 0.0, ev);
      const Eigen::MatrixXd K = dense(line, ev.jacobian);
      line.evaluate(0.0, still_water(), x, zero, zero, end, 0.0, 0.0, 1.0, ev);
      const Eigen::MatrixXd M = dense(line, ev.jacobian);
      // Transverse (y) and axial (x) coordinates of the free nodes.
      for (int axis : {1, 0}) {
        Eigen::MatrixXd k(n - 1, n - 1), m(n - 1, n - 1);
        for (int i = 0; i < n - 1; ++i)
          for (int j = 0; j < n - 1; ++j) {
            k(i, j) = K(3 * i + axis, 3 * j + axis);
            m(i, j) = M(3 * i + axis, 3 * j + axis);
          }
        Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> modes(k, m);
        const double stiffness = axis == 1 ? T0 / (D / n) : t.axial_stiffness / (L / n);
        const double me = t.mass_per_length * L / n;
        for (int mode = 1; mode <= 5; ++mode) {
          const double theta = mode * pi / n;
          const double expected = mass == MassModel::lumped
                                      ? 2.0 * std::sqrt(stiffness / me) * std::sin(theta / 2)
                                      : std::sqrt(6.0 * stiffness * (1 - std::cos(theta)) / (me * (2 + std::cos(theta))));
          EXPECT_NEAR(std::sqrt(modes.eigenvalues()[mode - 1]), expected, 1e-9 * expected)
              << "N " << n << " axis " << axis << " mode " << mode;
        }
        if (axis == 0) continue;
        const double f1 = std::sqrt(modes.eigenvalues()[0]) / (2 * pi);
        const double error = std::abs(f1 * 2 * D / std::sqrt(T0 / mu) - 1.0);
        double& previous = mass == MassModel::lumped ? previous_lumped : previous_consistent;
        if (previous > 0.0) {
          EXPECT_NEAR(std::log2(previous / error), 2.0, 0.02);  // second order in 1/N
        }
        EXPECT_LT(error, 0.005);
        previous = error;
        std::printf("[ string   ] %-3d %s f1 = %.6f Hz, relative error %.2e\n", n,
                    mass == MassModel::lumped ? "lumped    " : "consistent", f1, error);
      }
    }
  }
}

// MoorDyn's axial damping convention (line_type.hpp): BA = zeta L_e sqrt(EA w) damps the element's axial mode
// (adjacent nodes in opposition, omega_n = (2 / L_e) sqrt(EA / w)) at zeta. On a taut straight line with fixed
// ends the damping matrix is BA / EA times the axial stiffness, so the axial modes of M x'' + C x' + K x = 0
// have zeta_j = zeta omega_j / omega_n: with lumped mass omega_j = omega_n sin(j pi / (2 N)), with consistent
// mass the bar's sqrt(6 (k / m) (1 - cos theta) / (2 + cos theta)), theta = j pi / N (its highest modes are
// above omega_n and may be overdamped). The modal damping phi_j^T C phi_j / (2 omega_j) and, for lumped mass,
// -Re lambda / |lambda| of the damped system's eigenvalues against those closed forms, for the requested
// zeta of 0.8 and 1 and N = 4 and 8.
TEST(DynamicLine, AxialDampingRatioIsTheRequestedFractionOfCriticalForTheElementMode) {
  LineType t;
  t.diameter = 0.1;
  t.mass_per_length = rho * pi * 0.01 / 4;  // neutrally buoyant, no hydrodynamic coefficients
  t.axial_stiffness = 1e7;
  const double L = 100.0, D = 100.5;
  for (double zeta : {0.8, 1.0}) {
    for (int n : {4, 8}) {
      for (MassModel mass : {MassModel::lumped, MassModel::consistent}) {
        const double Le = L / n;
        LineType damped = t;
        damped.axial_damping = axial_damping_for_ratio(zeta, Le, t);
        EXPECT_NEAR(axial_damping_ratio(damped, Le), zeta, 1e-15);
        DynamicLineSettings settings;
        settings.mass = mass;
        const DynamicLine line({LineSection{damped, L, n}}, Vector3::Zero(), Seabed(), settings);
        Eigen::VectorXd x(line.coordinates());
        for (int i = 1; i < n; ++i) x.segment<3>(3 * (i - 1)) = Vector3(D * i / n, 0.0, 0.0);
        const Eigen::VectorXd zero = Eigen::VectorXd::Zero(line.coordinates());
        const PointMotion<double> end{Vector3(D, 0.0, 0.0), Vector3::Zero(), Vector3::Zero()};
        LineEvaluation ev;
        Eigen::MatrixXd J[3];  // dR/dx, dR/dx', dR/dx''
        for (int k = 0; k < 3; ++k) {
          line.evaluate(0.0, still_water(), x, zero, zero, end, k == 0 ? 1.0 : 0.0, k == 1 ? 1.0 : 0.0,
                        k == 2 ? 1.0 : 0.0, ev);
          J[k] = dense(line, ev.jacobian);
        }
        const int m = n - 1;
        Eigen::MatrixXd K(m, m), C(m, m), M(m, m);  // axial (x) coordinates of the free nodes
        for (int i = 0; i < m; ++i)
          for (int j = 0; j < m; ++j) {
            K(i, j) = J[0](3 * i, 3 * j);
            C(i, j) = J[1](3 * i, 3 * j);
            M(i, j) = J[2](3 * i, 3 * j);
          }
        // Undamped modes K phi = omega^2 M phi; C is diagonal in them (proportional damping) with
        // phi_j^T C phi_j = 2 zeta_j omega_j phi_j^T M phi_j.
        const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> undamped(K, M);
        const Eigen::MatrixXd& phi = undamped.eigenvectors();  // M-orthonormal
        const Eigen::MatrixXd modal = phi.transpose() * C * phi;
        EXPECT_LT((modal - Eigen::MatrixXd(modal.diagonal().asDiagonal())).cwiseAbs().maxCoeff(),
                  1e-9 * modal.diagonal().maxCoeff());
        // For lumped mass (every zeta_j < 1) also the decay rate of the damped system's eigenvalues,
        // -Re lambda_j = zeta_j omega_j.
        Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * m, 2 * m);
        A.topRightCorner(m, m) = Eigen::MatrixXd::Identity(m, m);
        A.bottomLeftCorner(m, m) = -M.lu().solve(K);
        A.bottomRightCorner(m, m) = -M.lu().solve(C);
        const Eigen::VectorXcd lambda = Eigen::EigenSolver<Eigen::MatrixXd>(A).eigenvalues();
        std::vector<std::pair<double, double>> damped_modes;  // (|lambda|, -Re lambda / |lambda|), Im > 0
        for (Eigen::Index k = 0; k < lambda.size(); ++k)
          if (lambda[k].imag() > 0.0)
            damped_modes.push_back({std::abs(lambda[k]), -lambda[k].real() / std::abs(lambda[k])});
        std::sort(damped_modes.begin(), damped_modes.end());
        if (mass == MassModel::lumped) {
          ASSERT_EQ(damped_modes.size(), static_cast<size_t>(m));
        }
        const double k_e = t.axial_stiffness / Le, m_e = t.mass_per_length * Le;
        const double omega_n = 2.0 / Le * std::sqrt(t.axial_stiffness / t.mass_per_length);
        for (int j = 1; j <= m; ++j) {
          const double theta = j * pi / n;
          const double omega = mass == MassModel::lumped
                                   ? omega_n * std::sin(theta / 2)
                                   : std::sqrt(6.0 * k_e * (1 - std::cos(theta)) / (m_e * (2 + std::cos(theta))));
          const double omega_j = std::sqrt(undamped.eigenvalues()[j - 1]);
          const double zeta_j = modal(j - 1, j - 1) / (2.0 * omega_j);
          const std::string where = "zeta " + std::to_string(zeta) + " N " + std::to_string(n) + " mode " +
                                    std::to_string(j) + (mass == MassModel::lumped ? " lumped" : " consistent");
          EXPECT_NEAR(omega_j, omega, 1e-9 * omega) << where;
          EXPECT_NEAR(zeta_j, zeta * omega / omega_n, 1e-9) << where;
          if (mass == MassModel::lumped) {
            EXPECT_NEAR(zeta_j, zeta * std::sin(theta / 2), 1e-9) << where;
            const auto [magnitude, ratio] = damped_modes[static_cast<size_t>(j - 1)];
            EXPECT_NEAR(magnitude, omega, 1e-9 * omega) << where;
            EXPECT_NEAR(ratio, zeta_j, 1e-9) << where;
          }
        }
        if (mass == MassModel::lumped)
          std::printf("[ damping  ] zeta %.1f, N %d: highest axial mode %.4f of critical (zeta sin((N-1) pi / 2N) = "
                      "%.4f)\n",
                      zeta, n, damped_modes.back().second, zeta * std::sin((n - 1) * pi / (2 * n)));
      }
    }
  }
}

TEST(DynamicLine, TensionHasNoCompressionAndIsExactWhenTaut) {
  LineType t = oc4_type();
  t.axial_damping = 1e5;
  const DynamicLine line({LineSection{t, 20.0, 2}}, Vector3::Zero());
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(3);
  LineEvaluation ev;
  const auto tensions = [&](double first, double second, double rate) {
    Eigen::VectorXd x(3);
    x << first, 0.0, 0.0;
    Eigen::VectorXd v(3);
    v << rate, 0.0, 0.0;
    line.evaluate(0.0, still_water(), x, v, zero, {Vector3(first + second, 0.0, 0.0), Vector3::Zero(), Vector3::Zero()},
                  ev);
    return std::pair(ev.tension[0], ev.tension[1]);
  };
  // Element 0 stretched by 1e-3, element 1 compressed by 1e-3, node moving at rate (m/s).
  const auto [taut, slack] = tensions(10.01, 9.99, 0.02);
  EXPECT_NEAR(taut, t.axial_stiffness * 1e-3 + t.axial_damping * 0.02 / 10.0, 1e-9 * taut);
  EXPECT_EQ(slack, 0.0);
  // Inside the smoothing band |e| < e0 the tension is EA (e + e0)^2 / (4 e0).
  const double e0 = line.settings().slack_strain;
  const auto [small, unused] = tensions(10.0 + 10.0 * 0.5 * e0, 10.0, 0.0);
  EXPECT_NEAR(small, t.axial_stiffness * 2.25 * e0 / 4, 1e-6 * small);
}

// The initial profile lies on the catenary: the horizontal tension of each element (T times its
// horizontal direction cosine) equals the catenary's H, nodes before the touchdown point rest on the
// seabed, and the last node is next to the fairlead. An element's chord is shorter than its arc by
// L_e^3 kappa^2 / 24 (curvature kappa <= w / H = 1.2e-3 1/m), which lowers its strain by
// (L_e kappa)^2 / 24: 0.04 % of H for L_e = 4.2 m (N = 200).
TEST(DynamicLine, InitialPositionsFollowTheCatenary) {
  const int n = 200;
  const DynamicLine line({LineSection{oc4_type(), 835.5, n}}, oc4_anchor, Seabed::constraint(SeabedPlane::flat(200.0)));
  const Eigen::VectorXd x = line.initial_positions(oc4_fairlead, rho, g);
  const double w = oc4_type().weight_in_water(rho, g);
  const CatenarySolution cat = solve_catenary({835.5, 7.536e8, w, 0.0}, 796.732, 186.0);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(line.coordinates());
  LineEvaluation ev;
  line.evaluate(0.0, still_water(), x, zero, zero, {oc4_fairlead, Vector3::Zero(), Vector3::Zero()}, ev);
  for (int e = 0; e < n; ++e) {
    const Vector3 d = line.node_position(e + 1, x, oc4_fairlead) - line.node_position(e, x, oc4_fairlead);
    const double horizontal = ev.tension[static_cast<size_t>(e)] * std::hypot(d.x(), d.y()) / d.norm();
    EXPECT_NEAR(horizontal, cat.fairlead_h, 1e-3 * cat.fairlead_h) << "element " << e;
  }
  for (int i = 1; i < n; ++i) {
    const double z = line.node_position(i, x, oc4_fairlead).z();
    if (line.arclength(i) < cat.seabed_length - 1e-9) {
      EXPECT_NEAR(z, -200.0, 1e-9) << i;
    } else {
      EXPECT_GT(z, -200.0) << i;
    }
  }
  const Vector3 last = line.node_position(n - 1, x, oc4_fairlead);
  EXPECT_NEAR((last - oc4_fairlead).norm(), 835.5 / n, 0.01 * 835.5 / n);
}

// A straight, tensioned line lying on a flat seabed in constraint mode: the held rows are the heights
// above the plane, the reactions carry the nodes' weight in water, the event functions are those
// reactions; lifting the middle node above the plane frees it at a falling reaction, and a free node
// falling through the plane is held, put on it, and stopped normal to it.
// Without a seabed a slack line hangs on the free catenary through its ends, z = a cosh((x - x0)/a) + c,
// whose slope dz/dx = sinh((x - x0)/a) grows linearly with the arclength s (tan theta = (s - s0)/a).
// A chord's slope is the tangent's at the middle of its arc times sinh(y)/y, y = dx / (2a), so the
// second differences of the chord slopes of equal elements are O((L_e / a)^4), 1e-5 here (L_e = 1 m,
// a = 18 m). Every element is a little stretched (taut, so that Newton starts with stiffness), and
// the curve sags below both ends.
TEST(DynamicLine, InitialPositionsHangFreelyWithoutSeabed) {
  const int n = 100;
  const DynamicLine line({LineSection{oc4_type(), 100.0, n}}, Vector3::Zero());
  const Vector3 end(60.0, 20.0, -10.0);
  const Eigen::VectorXd x = line.initial_positions(end, rho, g);
  std::vector<double> slope;
  double min_z = 0.0;
  for (int e = 0; e < n; ++e) {
    const Vector3 d = line.node_position(e + 1, x, end) - line.node_position(e, x, end);
    EXPECT_GT(d.norm(), 1.0) << e;
    EXPECT_LT(d.norm(), 1.0 + 1e-3) << e;
    slope.push_back(d.z() / std::hypot(d.x(), d.y()));
    min_z = std::min(min_z, line.node_position(e, x, end).z());
  }
  for (int e = 1; e + 1 < n; ++e) EXPECT_NEAR(slope[e + 1] - 2 * slope[e] + slope[e - 1], 0.0, 1e-5) << e;
  EXPECT_LT(slope.front(), 0.0);
  EXPECT_GT(slope.back(), 0.0);
  EXPECT_LT(min_z, -20.0);
}

TEST(DynamicLine, ConstraintModeRowsReactionsAndEvents) {
  const int n = 6;
  const double L = 60.0;
  DynamicLine line({LineSection{oc4_type(), L, n}}, Vector3(0.0, 0.0, -200.0),
                   Seabed::constraint(SeabedPlane::flat(200.0)));
  EXPECT_EQ(line.num_events(), n - 1);
  const double stretch = 1.001;
  Eigen::VectorXd x(line.coordinates());
  for (int i = 1; i < n; ++i) x.segment<3>(3 * (i - 1)) = Vector3(stretch * L * i / n, 0.0, -200.0);
  const PointMotion<double> end{Vector3(stretch * L, 0.0, -200.0), Vector3::Zero(), Vector3::Zero()};
  line.hold_nodes_near_seabed(x, end.position, 1e-9);
  EXPECT_EQ(line.contacts().count(), n - 1);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(line.coordinates());
  LineEvaluation ev;
  line.evaluate(0.0, still_water(), x, zero, zero, end, ev);
  const double node_weight = oc4_type().weight_in_water(rho, g) * L / n;
  Eigen::VectorXd events(line.num_events());
  line.events(ev, x, end.position, events);
  for (int i = 1; i < n; ++i) {
    EXPECT_NEAR(ev.residual[3 * (i - 1)], 0.0, 1e-6 * node_weight);      // tension balanced along x
    EXPECT_NEAR(ev.residual[3 * (i - 1) + 2], 0.0, 1e-12);               // on the plane
    EXPECT_NEAR(ev.normal_force[static_cast<size_t>(i)], node_weight, 1e-9 * node_weight);  // lambda = weight
    EXPECT_NEAR(events[i - 1], node_weight, 1e-9 * node_weight);
  }
  EXPECT_EQ(line.nodes_in_contact(x, end.position), n - 1);
  EXPECT_DOUBLE_EQ(line.seabed_length(x, end.position), line.arclength(n - 1));
  // Lift-off of node 3 at its falling reaction: released, one algebraic row fewer.
  Eigen::VectorXd v = zero;
  EXPECT_TRUE(line.handle_event(3, -1, x, v));
  EXPECT_FALSE(line.contacts().held(3));
  EXPECT_FALSE(line.algebraic_rows()[3 * 2 + 2]);
  // Its event function is now its height; touchdown from 5 cm above while moving down and sideways.
  x[3 * 2 + 2] = -199.95;
  v.segment<3>(3 * 2) = Vector3(0.1, 0.2, -0.3);
  line.evaluate(0.0, still_water(), x, v, zero, end, ev);
  line.events(ev, x, end.position, events);
  EXPECT_NEAR(events[2], 0.05, 1e-12);
  EXPECT_FALSE(line.handle_event(3, +1, x, v));  // rising height: nothing to do
  EXPECT_TRUE(line.handle_event(3, -1, x, v));
  EXPECT_TRUE(line.contacts().held(3));
  EXPECT_TRUE(line.algebraic_rows()[3 * 2 + 2]);
  EXPECT_DOUBLE_EQ(x[3 * 2 + 2], -200.0);
  EXPECT_EQ(v.segment<3>(3 * 2), Vector3(0.1, 0.2, 0.0));
}

TEST(DynamicLine, EnergyAndPowerAreConsistentWithTheForces) {
  // d(strain + potential)/dx = -f_conservative: with no hydrodynamics and no seabed, R(x, 0, 0) is the
  // gradient of the potential energy (strain + weight).
  const DynamicLine line({LineSection{oc4_type(), 835.5, 8}}, oc4_anchor);
  Eigen::VectorXd x = line.initial_positions(oc4_fairlead, rho, g);
  for (int i = 0; i < x.size(); ++i) x[i] += 0.3 * std::sin(i);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(line.coordinates());
  const PointMotion<double> end{oc4_fairlead, Vector3::Zero(), Vector3::Zero()};
  const auto potential = [&](const Eigen::VectorXd& y) {
    const LineEnergy e = line.energy(still_water(), y, zero, end);
    Eigen::VectorXd out(1);
    out[0] = e.strain + e.potential;
    return out;
  };
  LineEvaluation ev;
  line.evaluate(0.0, still_water(), x, zero, zero, end, ev);
  const Eigen::MatrixXd gradient = central_difference(potential, x, 1e-8);
  EXPECT_LT(relative_difference(gradient.transpose(), ev.residual), 1e-6);
  // Kinetic energy 1/2 v^T M v with M = dR/dx''.
  Eigen::VectorXd v(line.coordinates());
  for (int i = 0; i < v.size(); ++i) v[i] = std::cos(0.7 * i);
  line.evaluate(0.0, still_water(), x, v, zero, end, 0.0, 0.0, 1.0, ev);
  const double kinetic = 0.5 * v.dot(dense(line, ev.jacobian) * v);
  EXPECT_NEAR(line.energy(still_water(), x, v, end).kinetic, kinetic, 1e-12 * kinetic);
}

}  // namespace
}  // namespace floatdyn
