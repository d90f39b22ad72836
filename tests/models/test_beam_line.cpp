// Beam line (a mooring line with bending stiffness, issue 13): its Jacobian against central finite differences,
// the limit EI -> 0 against the truss line in statics, and the bending boundary layer of a tensioned line at a
// pinned end against the closed form of the tensioned beam (length scale sqrt(EI / T)).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/SparseCore>
#include <Eigen/SparseLU>

#include "tests/support/oc4_line.hpp"
#include "models/mooring/beam_line.hpp"
#include "models/mooring/dynamic_line.hpp"
#include "models/mooring/seabed.hpp"
#include "tests/support/finite_difference.hpp"

namespace floatdyn {
namespace {

using testing::central_difference;
using testing::relative_difference;

constexpr double rho = 1025.0;
constexpr double g = 9.80665;

using testing::oc4_anchor;
using testing::oc4_fairlead;

// OC4 DeepCwind chain (MODEL §6) with bending stiffness EI.
LineType chain(double bending_stiffness) {
  LineType t;
  t.diameter = 0.0766;
  t.mass_per_length = 113.35;
  t.axial_stiffness = 7.536e8;
  t.added_mass_normal = 1.0;
  t.drag_normal = 1.2;
  t.bending_stiffness = bending_stiffness;
  return t;
}

SeaState sea(bool moving) {
  WaveSettings s;
  s.depth = 200.0;
  SeaState out;
  if (moving) {
    out.waves = WaveField::regular(s, 6.0, 12.0, 0.3);
    out.current = Current::power_law(0.6, 1.0, 200.0);
  } else {
    out.waves = WaveField(s, {});
  }
  return out;
}

Seabed penalty_seabed(const LineType& t) {
  return Seabed::penalty(SeabedPlane::flat(200.0),
                         SeabedPenalty::for_line(t.weight_in_water(rho, g), t.mass_per_length, 0.01));
}

template <class Line>
Eigen::MatrixXd dense(const Line& line, const std::vector<double>& values) {
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(line.coordinates(), line.coordinates());
  const auto& entries = line.pattern_entries();
  for (size_t e = 0; e < entries.size(); ++e) J(entries[e].first, entries[e].second) += values[e];
  return J;
}

int translations(const DynamicLine& line) { return line.coordinates(); }
int translations(const BeamLine& line) { return line.translations(); }

// Newton on R(x, 0, 0) = 0 with the line's own Jacobian, from its initial positions.
template <class Line, class Evaluation>
Eigen::VectorXd static_equilibrium(const Line& line, const SeaState& s, const Vector3& fairlead, Evaluation& ev) {
  Eigen::VectorXd x = line.initial_positions(fairlead, rho, g);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(x.size());
  const PointMotion<double> motion{fairlead, Vector3::Zero(), Vector3::Zero()};
  for (int iteration = 0; iteration < 100; ++iteration) {
    line.evaluate(0.0, s, x, zero, zero, motion, 1.0, 0.0, 0.0, ev);
    std::vector<Eigen::Triplet<double>> triplets;
    const auto& entries = line.pattern_entries();
    for (size_t e = 0; e < entries.size(); ++e) triplets.emplace_back(entries[e].first, entries[e].second, ev.jacobian[e]);
    Eigen::SparseMatrix<double> J(x.size(), x.size());
    J.setFromTriplets(triplets.begin(), triplets.end());
    Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(J);
    Eigen::VectorXd dx = lu.solve(-ev.residual);
    // Steps of at most 0.1 rad in any node rotation (the twist of a nearly bending-free line is soft).
    const Eigen::Index rotations = x.size() - translations(line);
    const double largest_turn = rotations > 0 ? dx.tail(rotations).cwiseAbs().maxCoeff() : 0.0;
    if (largest_turn > 0.1) dx *= 0.1 / largest_turn;
    x += dx;
    if (dx.norm() < 1e-11 * (1.0 + x.norm())) break;
  }
  line.evaluate(0.0, s, x, zero, zero, motion, ev);
  return x;
}

TEST(BeamLine, CountsCoordinatesAndRejectsBadInput) {
  const BeamLine line({LineSection{chain(1e4), 835.5, 10}}, oc4_anchor, oc4_fairlead);
  EXPECT_EQ(line.translations(), 27);
  EXPECT_EQ(line.coordinates(), 27 + 33);
  const BeamLine clamped({LineSection{chain(1e4), 835.5, 10}}, oc4_anchor, oc4_fairlead, {}, {}, {},
                         AnchorEnd::clamped);
  EXPECT_EQ(clamped.coordinates(), 27 + 30);  // no psi_0
  EXPECT_EQ(clamped.first_rotation_node(), 1);
  EXPECT_THROW(BeamLine({LineSection{chain(0.0), 835.5, 10}}, oc4_anchor, oc4_fairlead), std::invalid_argument);
  EXPECT_THROW(BeamLine({LineSection{chain(-1.0), 835.5, 10}}, oc4_anchor, oc4_fairlead), std::invalid_argument);
  EXPECT_THROW(BeamLine({LineSection{chain(1e4), 835.5, 10}}, oc4_anchor,
                        oc4_anchor + Vector3(0.0, 0.0, 100.0)),
               std::invalid_argument);
  EXPECT_THROW(BeamLine({LineSection{chain(1e4), 835.5, 10}}, oc4_anchor, oc4_fairlead,
                        Seabed::constraint(SeabedPlane::flat(200.0))),
               std::invalid_argument);
  // A free end: node 0's position and rotation vector are coordinates; its fairlead must be clamped.
  DynamicLineSettings free_end;
  free_end.free_end = true;
  const BeamLine hanging({LineSection{chain(1e4), 835.5, 10}}, oc4_anchor, oc4_fairlead, {}, free_end, {},
                         AnchorEnd::pinned, FairleadEnd::clamped);
  EXPECT_EQ(hanging.translations(), 30);
  EXPECT_EQ(hanging.coordinates(), 30 + 30);  // psi_0 .. psi_9
  EXPECT_THROW(BeamLine({LineSection{chain(1e4), 835.5, 10}}, oc4_anchor, oc4_fairlead, {}, free_end),
               std::invalid_argument);
}

// Every term active: waves and current, seabed penalty with friction on pushed-in nodes, a joint with a
// point mass and volume, damping, moving and accelerating nodes and fairlead, rotations off the profile.
struct LoadedLine {
  BeamLine line;
  Eigen::VectorXd x, v, a;
  PointMotion<double> fairlead;
  FairleadRotation rotation;  // used when the fairlead is clamped
};

struct LineVariant {
  MassModel mass;
  AnchorEnd anchor_end;
  FairleadEnd fairlead_end;
  bool free_end = false;  // node 0 free (then anchor_end pinned, fairlead_end clamped)
};

LoadedLine loaded_line(const LineVariant& variant) {
  LineType heavy = chain(2e5);
  heavy.axial_damping = 1e6;
  heavy.added_mass_tangential = 0.4;
  heavy.drag_tangential = 0.3;
  heavy.friction_axial = 0.6;
  heavy.friction_transverse = 1.0;
  heavy.torsional_stiffness = 1e5;
  LineType light = heavy;
  light.mass_per_length = 60.0;
  light.diameter = 0.06;
  light.bending_stiffness = 5e4;
  DynamicLineSettings settings;
  settings.mass = variant.mass;
  settings.free_end = variant.free_end;
  BeamLine line({LineSection{heavy, 500.0, 5}, LineSection{light, 335.5, 4}}, oc4_anchor, oc4_fairlead,
                penalty_seabed(heavy), settings, {LineJoint{2000.0, 0.8}}, variant.anchor_end, variant.fairlead_end);
  Eigen::VectorXd x = line.initial_positions(oc4_fairlead, rho, g);
  const int n = line.coordinates();
  Eigen::VectorXd v(n), a(n);
  for (int i = 0; i < n; ++i) {
    v[i] = 0.3 * std::sin(1.7 * i + 0.4);
    a[i] = 0.2 * std::cos(2.3 * i + 0.1);
    if (i >= line.translations()) x[i] += 0.05 * std::sin(0.9 * i);
  }
  // A free end's layout (hanging, then lying) leaves its elements unstrained, inside the no-compression smoothing
  // of the tension that the finite differences' step cannot resolve: stretched by 1e-4 about the fairlead.
  for (int node = line.truss().first_free_node(); node < line.elements() && variant.free_end; ++node) {
    auto p = x.segment<3>(line.truss().node_coordinate(node));
    p = oc4_fairlead + (1.0 + 1e-4) * (p - oc4_fairlead);
  }
  for (int node = line.truss().first_free_node(); node < line.elements(); ++node) {
    double& z = x[line.truss().node_coordinate(node) + 2];
    if (z < -199.999) z = -200.0 - 0.001 * (0.5 + 0.4 * (node % 6));
  }
  const PointMotion<double> fairlead{oc4_fairlead + Vector3(0.7, -0.4, 0.3), Vector3(0.8, -0.3, 0.25),
                                     Vector3(0.15, 0.05, -0.1)};
  const FairleadRotation rotation{line.fairlead_rotation_at_rest(oc4_fairlead, rho, g) + Vector3(0.02, -0.03, 0.01),
                                  Vector3(0.05, 0.02, -0.04), Vector3(-0.01, 0.03, 0.02)};
  return {std::move(line), x, v, a, fairlead, rotation};
}

// Both mass models, the anchor pinned or clamped (psi_0 = 0, no coordinate of its own) and the fairlead pinned or
// clamped (psi_N given with its rates).
// Both again with a free end (node 0 free, on the seabed; the fairlead clamped, as a free-ended beam line needs).
const LineVariant line_variants[] = {{MassModel::lumped, AnchorEnd::pinned, FairleadEnd::pinned},
                                     {MassModel::consistent, AnchorEnd::pinned, FairleadEnd::pinned},
                                     {MassModel::lumped, AnchorEnd::clamped, FairleadEnd::pinned},
                                     {MassModel::consistent, AnchorEnd::pinned, FairleadEnd::clamped},
                                     {MassModel::lumped, AnchorEnd::clamped, FairleadEnd::clamped},
                                     {MassModel::lumped, AnchorEnd::pinned, FairleadEnd::clamped, true},
                                     {MassModel::consistent, AnchorEnd::pinned, FairleadEnd::clamped, true}};

TEST(BeamLine, JacobianMatchesCentralDifferences) {
  for (const LineVariant& variant : line_variants) {
    const LoadedLine loaded = loaded_line(variant);
    const BeamLine& line = loaded.line;
    const Eigen::VectorXd &x = loaded.x, &v = loaded.v, &a = loaded.a;
    const PointMotion<double>& fairlead = loaded.fairlead;
    const SeaState s = sea(true);
    const double t = 3.7;
    const auto residual = [&](const Eigen::VectorXd& xx, const Eigen::VectorXd& vv, const Eigen::VectorXd& aa) {
      BeamLineEvaluation e;
      line.evaluate(t, s, xx, vv, aa, fairlead, e, loaded.rotation);
      return e.residual;
    };
    BeamLineEvaluation ev;
    const double step = 1e-7;
    line.evaluate(t, s, x, v, a, fairlead, 1.0, 0.0, 0.0, ev, loaded.rotation);
    const Eigen::MatrixXd jx = dense(line, ev.jacobian);
    EXPECT_LT(relative_difference(jx, central_difference([&](const Eigen::VectorXd& y) { return residual(y, v, a); }, x, step)),
              1e-6)
        << "dR/dx";
    line.evaluate(t, s, x, v, a, fairlead, 0.0, 1.0, 0.0, ev, loaded.rotation);
    const Eigen::MatrixXd jv = dense(line, ev.jacobian);
    EXPECT_LT(relative_difference(jv, central_difference([&](const Eigen::VectorXd& y) { return residual(x, y, a); }, v, step)),
              1e-6)
        << "dR/dx'";
    line.evaluate(t, s, x, v, a, fairlead, 0.0, 0.0, 1.0, ev, loaded.rotation);
    const Eigen::MatrixXd ja = dense(line, ev.jacobian);
    EXPECT_LT(relative_difference(ja, central_difference([&](const Eigen::VectorXd& y) { return residual(x, v, y); }, a, 1e-2)),
              1e-6)
        << "dR/dx''";
    line.evaluate(t, s, x, v, a, fairlead, 1.0, 40.0, 1600.0, ev, loaded.rotation);
    EXPECT_LT(relative_difference(dense(line, ev.jacobian), jx + 40.0 * jv + 1600.0 * ja), 1e-12);
  }
}

// The fairlead coupling a body needs, with E the fairlead's prescribed coordinates (its position; clamped, also
// psi_N): the partials of -r_E (the fairlead node's rows; the fairlead force, pinned) in E, E', E'' and in every
// line coordinate (zero outside fairlead_neighbours()), and every row's partials in E, E', E'' (zero outside the
// neighbours' rows), against central differences.
TEST(BeamLine, FairleadPartialsMatchCentralDifferences) {
  for (const LineVariant& variant : line_variants) {
    const LoadedLine loaded = loaded_line(variant);
    const BeamLine& line = loaded.line;
    const SeaState s = sea(true);
    const double t = 3.7;
    const int m = line.fairlead_coordinates();
    BeamLineEvaluation ev;
    line.evaluate(t, s, loaded.x, loaded.v, loaded.a, loaded.fairlead, 1.0, 0.0, 0.0, ev, loaded.rotation);
    ASSERT_EQ(ev.fairlead_rows.size(), m);
    EXPECT_LT((ev.fairlead_force + ev.fairlead_rows.head<3>()).norm(), 1e-12 * ev.fairlead_force.norm());
    const std::vector<int> neighbours = line.fairlead_neighbours();
    ASSERT_EQ(neighbours.size(), variant.fairlead_end == FairleadEnd::clamped ? 6u : 9u);
    const int n = line.coordinates();
    for (int kind = 0; kind < 3; ++kind) {
      // E's kind-th rate as one vector: the position's (and psi_N's) value, rate or acceleration.
      const auto end_of = [&](const PointMotion<double>& p, const FairleadRotation& r) {
        Eigen::VectorXd e(m);
        e.head<3>() = kind == 0 ? p.position : kind == 1 ? p.velocity : p.acceleration;
        if (m == 6) e.tail<3>() = kind == 0 ? r.psi : kind == 1 ? r.rate : r.acceleration;
        return e;
      };
      // In E: [-r_E; R] against the perturbed end.
      const auto with_end = [&](const Eigen::VectorXd& e) {
        PointMotion<double> f = loaded.fairlead;
        FairleadRotation r = loaded.rotation;
        (kind == 0 ? f.position : kind == 1 ? f.velocity : f.acceleration) = e.head<3>();
        if (m == 6) (kind == 0 ? r.psi : kind == 1 ? r.rate : r.acceleration) = e.tail<3>();
        BeamLineEvaluation out;
        line.evaluate(t, s, loaded.x, loaded.v, loaded.a, f, out, r);
        Eigen::VectorXd result(m + n);
        result << -out.fairlead_rows, out.residual;
        return result;
      };
      const Eigen::MatrixXd fd =
          central_difference(with_end, end_of(loaded.fairlead, loaded.rotation), kind == 2 ? 1e-2 : 1e-6);
      const Eigen::MatrixXd& force = kind == 0   ? ev.force_d_fairlead_position
                                     : kind == 1 ? ev.force_d_fairlead_velocity
                                                 : ev.force_d_fairlead_acceleration;
      const Eigen::MatrixXd& rows = kind == 0   ? ev.neighbour_rows_d_fairlead_position
                                    : kind == 1 ? ev.neighbour_rows_d_fairlead_velocity
                                                : ev.neighbour_rows_d_fairlead_acceleration;
      Eigen::MatrixXd all_rows = Eigen::MatrixXd::Zero(n, m);
      for (size_t c = 0; c < neighbours.size(); ++c) all_rows.row(neighbours[c]) = rows.row(static_cast<Eigen::Index>(c));
      EXPECT_LT(relative_difference(force, fd.topRows(m)), 1e-6) << "d(-r_E)/dE, kind " << kind;
      EXPECT_LT(relative_difference(all_rows, fd.bottomRows(n)), 1e-6) << "dR/dE, kind " << kind;
      // In the line's coordinates: -r_E against perturbed x, x' or x''.
      const auto end_rows_of = [&](const Eigen::VectorXd& y) {
        BeamLineEvaluation e;
        line.evaluate(t, s, kind == 0 ? y : loaded.x, kind == 1 ? y : loaded.v, kind == 2 ? y : loaded.a,
                      loaded.fairlead, e, loaded.rotation);
        return Eigen::VectorXd(-e.fairlead_rows);
      };
      const Eigen::VectorXd& y0 = kind == 0 ? loaded.x : kind == 1 ? loaded.v : loaded.a;
      const Eigen::MatrixXd fd_rows = central_difference(end_rows_of, y0, kind == 2 ? 1e-2 : 1e-7);
      const Eigen::MatrixXd& partial = kind == 0   ? ev.force_d_neighbour_position
                                       : kind == 1 ? ev.force_d_neighbour_velocity
                                                   : ev.force_d_neighbour_acceleration;
      Eigen::MatrixXd all_columns = Eigen::MatrixXd::Zero(m, n);
      for (size_t c = 0; c < neighbours.size(); ++c)
        all_columns.col(neighbours[c]) = partial.col(static_cast<Eigen::Index>(c));
      EXPECT_LT(relative_difference(all_columns, fd_rows), 1e-6) << "d(-r_E)/dx, kind " << kind;
    }
  }
}

// EI -> 0: the beam line of a chain with EI = 10 N m^2 (bending length sqrt(EI / T) ~ 4 mm against 42 m
// elements) rests where the truss line of the same chain does, on the same penalty seabed.
// A free-ended beam line clamped at its fairlead and neutrally buoyant (no weight, so no tension): a cantilever
// hanging in still water. Its bending modes (Euler-Bernoulli, clamped-free) are omega_k = (beta_k L)^2
// sqrt(EI / (m_a L^4)), beta L = 1.875104, 4.694091, 7.854757, with m_a = m + C_a rho pi d^2 / 4 the mass with the
// normal added mass; each in two planes. Second order in 1 / N; within 0.5 % at N = 40.
TEST(BeamLine, FreeEndedCableClampedAtItsFairleadHasTheCantileverModes) {
  LineType t;
  t.diameter = 0.2;
  t.mass_per_length = rho * std::numbers::pi * t.diameter * t.diameter / 4;  // neutrally buoyant
  t.axial_stiffness = 1e9;
  t.bending_stiffness = 1e5;
  t.added_mass_normal = 1.0;
  const double L = 50.0, m_a = 2.0 * t.mass_per_length;
  const double roots[3] = {1.875104068711961, 4.694091132974175, 7.854757438237613};
  const Vector3 top(0.0, 0.0, -10.0);
  std::vector<double> previous(3, 0.0);
  for (int n : {10, 20, 40}) {
    DynamicLineSettings settings;
    settings.free_end = true;
    const BeamLine line({LineSection{t, L, n}}, top + Vector3(30.0, 0.0, -50.0), top, Seabed(), settings, {},
                        AnchorEnd::pinned, FairleadEnd::clamped);
    const Eigen::VectorXd x = line.initial_positions(top, rho, g);
    EXPECT_NEAR(line.node_position(0, x, top).z(), top.z() - L, 1e-9);  // hanging straight down
    const FairleadRotation clamp{line.fairlead_rotation_at_rest(top, rho, g), Vector3::Zero(), Vector3::Zero()};
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(line.coordinates());
    const PointMotion<double> end{top, Vector3::Zero(), Vector3::Zero()};
    BeamLineEvaluation ev;
    line.evaluate(0.0, sea(false), x, zero, zero, end, ev, clamp);
    EXPECT_LT(ev.residual.cwiseAbs().maxCoeff(), 1e-6) << "N " << n;  // stress-free and weightless
    EXPECT_EQ(ev.anchor_force, Vector3::Zero());
    line.evaluate(0.0, sea(false), x, zero, zero, end, 1.0, 0.0, 0.0, ev, clamp);
    const Eigen::MatrixXd K = dense(line, ev.jacobian);
    line.evaluate(0.0, sea(false), x, zero, zero, end, 0.0, 0.0, 1.0, ev, clamp);
    const Eigen::MatrixXd M = dense(line, ev.jacobian);
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> modes(0.5 * (K + K.transpose()), 0.5 * (M + M.transpose()));
    for (int k = 0; k < 3; ++k) {
      const double expected = roots[k] * roots[k] * std::sqrt(t.bending_stiffness / (m_a * std::pow(L, 4)));
      for (int plane = 0; plane < 2; ++plane) {
        const double omega = std::sqrt(modes.eigenvalues()[2 * k + plane]);
        const double error = std::abs(omega / expected - 1.0);
        if (plane == 0)
          std::printf("[ cantilever] N %-3d mode %d omega %.6f rad/s, closed form %.6f, relative error %.2e\n", n,
                      k + 1, omega, expected, error);
        if (n == 40) {
          EXPECT_LT(error, 0.005) << "mode " << k + 1 << ", plane " << plane;
        }
      }
      const double error = std::abs(std::sqrt(modes.eigenvalues()[2 * k]) / expected - 1.0);
      if (n == 40) {
        EXPECT_NEAR(std::log2(previous[static_cast<size_t>(k)] / error), 2.0, 0.2) << "mode " << k + 1;
      }
      previous[static_cast<size_t>(k)] = error;
    }
  }
}

TEST(BeamLine, TinyBendingStiffnessAgreesWithTheTrussLineInStatics) {
  const LineType type = chain(10.0);
  const SeaState s = sea(false);
  const DynamicLine truss({LineSection{type, 835.5, 20}}, oc4_anchor, penalty_seabed(type));
  const BeamLine beam({LineSection{type, 835.5, 20}}, oc4_anchor, oc4_fairlead, penalty_seabed(type));
  LineEvaluation truss_ev;
  BeamLineEvaluation beam_ev;
  const Eigen::VectorXd xt = static_equilibrium(truss, s, oc4_fairlead, truss_ev);
  const Eigen::VectorXd xb = static_equilibrium(beam, s, oc4_fairlead, beam_ev);
  ASSERT_LT(truss_ev.residual.cwiseAbs().maxCoeff(), 1e-3);
  ASSERT_LT(beam_ev.residual.cwiseAbs().maxCoeff(), 1e-3);
  const double position_error = (xb.head(beam.translations()) - xt).cwiseAbs().maxCoeff() / 835.5;
  const double tension_error = std::abs(beam_ev.fairlead_tension() / truss_ev.fairlead_tension() - 1.0);
  std::printf("EI -> 0: node positions agree to %.2e of the length, fairlead tension to %.2e (%.1f kN)\n",
              position_error, tension_error, 1e-3 * truss_ev.fairlead_tension());
  EXPECT_LT(position_error, 1e-4);
  EXPECT_LT(tension_error, 1e-4);
  EXPECT_LT(relative_difference(beam_ev.anchor_force, truss_ev.anchor_force), 1e-4);
}

// The light cable of the two tensioned-line tests below (29.3 N/m in water).
LineType light_cable() {
  LineType type;
  type.diameter = 0.05;
  type.mass_per_length = 5.0;
  type.axial_stiffness = 1e8;
  return type;
}

// A horizontal line of weight w in water, tension T, pinned at both ends (no moment), sag small: the tensioned
// beam EI y'''' - T y'' = -w with y = y'' = 0 at both ends has the curvature
//   kappa(x) = (w / T) [1 - cosh((x - L/2) / lambda) / cosh(L / (2 lambda))],   lambda = sqrt(EI / T)
// so the bending moment EI kappa rises from 0 at the pinned end to the string's EI w / T over the length
// lambda. Two EI (lambda = 2 m and 4 m, 0.25 m elements) against it.
TEST(BeamLine, BendingBoundaryLayerAtAPinnedEndScalesWithSqrtEIOverT) {
  LineType type = light_cable();
  const SeaState s = sea(false);
  const double length = 100.0;
  const Vector3 anchor(0.0, 0.0, -50.0);
  const Vector3 fairlead = anchor + Vector3(100.1, 0.0, 0.0);  // strain 1e-3: T ~ 1e5 N
  const double w = type.weight_in_water(rho, g);
  for (double lambda_target : {2.0, 4.0}) {
    type.bending_stiffness = 1e5 * lambda_target * lambda_target;
    const BeamLine line({LineSection{type, length, 400}}, anchor, fairlead);
    BeamLineEvaluation ev;
    static_equilibrium(line, s, fairlead, ev);
    ASSERT_LT(ev.residual.cwiseAbs().maxCoeff(), 1e-4);
    const double T = std::abs(ev.fairlead_force.x());  // horizontal tension, the same all along
    const double lambda = std::sqrt(type.bending_stiffness / T);
    const double far = type.bending_stiffness * w / T;  // N m
    double worst = 0.0;
    for (int e = 0; e < line.elements(); ++e) {
      const double x = (line.arclength(e) + 0.5 * length / line.elements()) * 100.1 / length;
      const double closed = far * (1.0 - std::cosh((x - 50.05) / lambda) / std::cosh(50.05 / lambda));
      worst = std::max(worst, std::abs(ev.bending_moment[static_cast<size_t>(e)] - closed) / far);
    }
    std::printf("lambda = %.3f m (T = %.1f kN): bending moment within %.2e of EI w / T = %.1f N m\n", lambda,
                1e-3 * T, worst, far);
    EXPECT_LT(worst, 1e-2);
  }
}

// A horizontal beam line of weight w in water between an anchor and a fairlead at its unstretched length L apart
// (no tension at rest). Timoshenko beam with a uniform load and phi = EI / (GA L^2) (the beam line's GA is EA):
//   clamped at the anchor, pinned at the fairlead (a propped cantilever): the fairlead carries
//     R = w L (1/8 + phi/2) / (1/3 + phi) (the tip deflections of the cantilever under w and under R cancel) and the
//     clamp the moment w L^2 / 2 - R L; as phi -> 0 Euler-Bernoulli's 3 w L / 8 and w L^2 / 8;
//   clamped at both ends (psi_N = 0: along the reference axis): w L / 2 and w L^2 / 12 at each end, whatever phi
//     (the clamps hold the sections' rotation, and symmetry gives the moment);
//   pinned at both ends: w L / 2 and no moment.
// The weight is lumped on the nodes, so the discrete values converge as h^2 (trapezoidal sums of the point-load
// solutions). The section has sqrt(EI / EA) = L / 100 (phi = 1e-4, which moves the propped moment by 3 phi) and a
// sag of 5e-3 of that (0.95 mm), so that the membrane tension of the sag (its moment about 0.1 EA sag^2 / EI of the
// clamp's) stays near 2e-6.
TEST(BeamLine, ClampedEndsCarryTheCantileverMoments) {
  LineType type;
  type.diameter = 0.1;
  type.mass_per_length = 12.5;  // kg/m: 43.7 N/m in water
  type.axial_stiffness = 1e9;
  const double length = 20.0;
  type.bending_stiffness = type.axial_stiffness * std::pow(length / 100.0, 2);  // 4e7 N m^2
  const SeaState s = sea(false);
  const Vector3 anchor(0.0, 0.0, -50.0);
  const Vector3 fairlead = anchor + Vector3(length, 0.0, 0.0);
  const double w = type.weight_in_water(rho, g);  // N/m
  const double phi = type.bending_stiffness / (type.axial_stiffness * length * length);
  const double prop = w * length * (1.0 / 8.0 + phi / 2.0) / (1.0 / 3.0 + phi);  // N
  struct Case {
    const char* name;
    FairleadEnd fairlead_end;
    double fairlead_force, anchor_moment, fairlead_moment;  // N, N m (about y)
  };
  const Case cases[] = {{"propped cantilever", FairleadEnd::pinned, prop, w * length * length / 2.0 - prop * length, 0.0},
                        {"clamped at both ends", FairleadEnd::clamped, w * length / 2.0, w * length * length / 12.0,
                         -w * length * length / 12.0}};
  for (const Case& c : cases) {
    double previous_moment_error = 0.0, previous_force_error = 0.0;
    for (int elements : {10, 20, 40}) {
      const BeamLine clamped({LineSection{type, length, elements}}, anchor, fairlead, Seabed{}, {}, {},
                             AnchorEnd::clamped, c.fairlead_end);
      BeamLineEvaluation ev;
      static_equilibrium(clamped, s, fairlead, ev);
      ASSERT_LT(ev.residual.cwiseAbs().maxCoeff(), 1e-4);  // N and N m, against loads of 900 N
      // The line turns the anchor's clamp about +y (x along the line, z up) by the hogging moment, the fairlead's
      // about -y.
      double moment_error = std::abs(ev.anchor_moment.y() / c.anchor_moment - 1.0);
      if (c.fairlead_moment != 0.0) {
        moment_error = std::max(moment_error, std::abs(ev.fairlead_moment.y() / c.fairlead_moment - 1.0));
      } else {
        EXPECT_EQ(ev.fairlead_moment.norm(), 0.0);
      }
      const double force_error = std::abs(-ev.fairlead_force.z() / c.fairlead_force - 1.0);
      std::printf("%s, %d elements: clamp moments %.6g, %.6g N m (closed form %.6g, %.6g), fairlead %.6g N (%.6g); "
                  "errors %.2e, %.2e\n",
                  c.name, elements, ev.anchor_moment.y(), ev.fairlead_moment.y(), c.anchor_moment, c.fairlead_moment,
                  -ev.fairlead_force.z(), c.fairlead_force, moment_error, force_error);
      EXPECT_NEAR(ev.anchor_moment.x(), 0.0, 1e-6 * w * length * length);
      EXPECT_NEAR(ev.anchor_moment.z(), 0.0, 1e-6 * w * length * length);
      // Vertical equilibrium of the whole line, to the sum of the rows Newton left (N).
      const double left = ev.residual.head(clamped.translations()).cwiseAbs().sum();
      EXPECT_NEAR(ev.anchor_force.z() + ev.fairlead_force.z(), -w * length, left + 1e-9 * w * length);
      if (previous_moment_error > 0.0) {
        std::printf("  observed orders: moment %.2f, force %.2f\n", std::log2(previous_moment_error / moment_error),
                    std::log2(previous_force_error / force_error));
        EXPECT_NEAR(std::log2(previous_moment_error / moment_error), 2.0, 0.2) << c.name;
        // Clamped at both ends the end forces are w L / 2 by symmetry, exactly at every mesh.
        if (c.fairlead_end == FairleadEnd::pinned) {
          EXPECT_NEAR(std::log2(previous_force_error / force_error), 2.0, 0.2);
        }
      }
      if (c.fairlead_end == FairleadEnd::clamped) {  // symmetric: w L / 2 to what Newton left
        EXPECT_LT(std::abs(-ev.fairlead_force.z() - c.fairlead_force), left + 1e-9 * w * length);
      }
      previous_moment_error = moment_error;
      previous_force_error = force_error;
      if (elements == 40) {
        EXPECT_LT(moment_error, 1e-3);
        EXPECT_LT(force_error, 1e-3);
      }
    }
  }
  const BeamLine pinned({LineSection{type, length, 40}}, anchor, fairlead);
  BeamLineEvaluation pinned_ev;
  static_equilibrium(pinned, s, fairlead, pinned_ev);
  std::printf("pinned at both ends: fairlead %.6g N (w L / 2 = %.6g)\n", -pinned_ev.fairlead_force.z(), w * length / 2.0);
  EXPECT_NEAR(-pinned_ev.fairlead_force.z() / (w * length / 2.0), 1.0, 1e-3);
  EXPECT_EQ(pinned_ev.anchor_moment.norm(), 0.0);
  EXPECT_EQ(pinned_ev.fairlead_moment.norm(), 0.0);
}

// The tensioned line of the boundary-layer test above, clamped at the anchor (horizontal, psi_0 = 0) and pinned at
// the fairlead: EI y'''' - T y'' = -w with y(0) = y'(0) = 0, y(L) = y''(L) = 0 has the closed form
//   y = A + B x + C exp(-x / lambda) + D exp(-(L - x) / lambda) + w x^2 / (2 T),   lambda = sqrt(EI / T)
// (the decaying exponentials keep the constants' 4 x 4 system well conditioned): M = EI y'' is the string's EI w / T
// away from the clamp and turns to a hogging moment of about theta sqrt(EI T) - EI w / T at it (theta = w L / (2 T)
// the string's slope there, to O(lambda / L)). The moments at the element midpoints and the clamp's moment against
// it, for lambda = 2 m and 4 m (0.25 m elements).
TEST(BeamLine, ClampedAnchorBendsATensionedLineAsTheClosedForm) {
  LineType type = light_cable();
  const SeaState s = sea(false);
  const double length = 100.0, span = 100.1;
  const Vector3 anchor(0.0, 0.0, -50.0);
  const Vector3 fairlead = anchor + Vector3(span, 0.0, 0.0);  // strain 1e-3: T ~ 1e5 N
  const double w = type.weight_in_water(rho, g);
  for (double lambda_target : {2.0, 4.0}) {
    type.bending_stiffness = 1e5 * lambda_target * lambda_target;
    const BeamLine line({LineSection{type, length, 400}}, anchor, fairlead, Seabed{}, {}, {}, AnchorEnd::clamped);
    BeamLineEvaluation ev;
    static_equilibrium(line, s, fairlead, ev);
    ASSERT_LT(ev.residual.cwiseAbs().maxCoeff(), 1e-4);
    const double T = std::abs(ev.fairlead_force.x());
    const double EI = type.bending_stiffness, k = 1.0 / std::sqrt(EI / T), L = span, decay = std::exp(-k * L);
    Eigen::Matrix4d system;
    Eigen::Vector4d rhs;
    system << 1, 0, 1, decay,        // y(0) = 0
        0, 1, -k, k * decay,          // y'(0) = 0
        1, L, decay, 1,               // y(L) = 0
        0, 0, k * k * decay, k * k;   // y''(L) = 0
    rhs << 0, 0, -w * L * L / (2.0 * T), -w / T;
    const Eigen::Vector4d c = system.partialPivLu().solve(rhs);
    const auto moment = [&](double x) {
      return EI * (k * k * (c[2] * std::exp(-k * x) + c[3] * std::exp(-k * (L - x))) + w / T);
    };
    double worst = 0.0;
    for (int e = 0; e < line.elements(); ++e) {
      const double x = (line.arclength(e) + 0.5 * length / line.elements()) * span / length;
      worst = std::max(worst, std::abs(ev.bending_moment[static_cast<size_t>(e)] - std::abs(moment(x))) /
                                  std::abs(moment(0.0)));
    }
    // The line turns the clamp about +y (x along the line, z up) by the hogging moment: anchor_moment.y = -M(0).
    const double clamp_error = std::abs(-ev.anchor_moment.y() / moment(0.0) - 1.0);
    std::printf("clamped, lambda = %.3f m: clamp moment %.1f N m (closed form %.1f, the string's EI w / T %.1f), "
                "error %.2e; element moments within %.2e of the clamp's\n",
                1.0 / k, ev.anchor_moment.y(), moment(0.0), EI * w / T, clamp_error, worst);
    EXPECT_LT(worst, 1e-2);
    EXPECT_LT(clamp_error, 1e-2);
  }
}

}  // namespace
}  // namespace floatdyn
