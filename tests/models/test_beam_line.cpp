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
  EXPECT_THROW(BeamLine({LineSection{chain(0.0), 835.5, 10}}, oc4_anchor, oc4_fairlead), std::invalid_argument);
  EXPECT_THROW(BeamLine({LineSection{chain(-1.0), 835.5, 10}}, oc4_anchor, oc4_fairlead), std::invalid_argument);
  EXPECT_THROW(BeamLine({LineSection{chain(1e4), 835.5, 10}}, oc4_anchor,
                        oc4_anchor + Vector3(0.0, 0.0, 100.0)),
               std::invalid_argument);
  EXPECT_THROW(BeamLine({LineSection{chain(1e4), 835.5, 10}}, oc4_anchor, oc4_fairlead,
                        Seabed::constraint(SeabedPlane::flat(200.0))),
               std::invalid_argument);
}

// Every term active: waves and current, seabed penalty with friction on pushed-in nodes, a joint with a
// point mass and volume, damping, moving and accelerating nodes and fairlead, rotations off the profile.
struct LoadedLine {
  BeamLine line;
  Eigen::VectorXd x, v, a;
  PointMotion<double> fairlead;
};

LoadedLine loaded_line(MassModel mass) {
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
  settings.mass = mass;
  BeamLine line({LineSection{heavy, 500.0, 5}, LineSection{light, 335.5, 4}}, oc4_anchor, oc4_fairlead,
                penalty_seabed(heavy), settings, {LineJoint{2000.0, 0.8}});
  Eigen::VectorXd x = line.initial_positions(oc4_fairlead, rho, g);
  const int n = line.coordinates();
  Eigen::VectorXd v(n), a(n);
  for (int i = 0; i < n; ++i) {
    v[i] = 0.3 * std::sin(1.7 * i + 0.4);
    a[i] = 0.2 * std::cos(2.3 * i + 0.1);
    if (i >= line.translations()) x[i] += 0.05 * std::sin(0.9 * i);
  }
  for (int node = 1; node < line.elements(); ++node)
    if (x[3 * (node - 1) + 2] < -199.999) x[3 * (node - 1) + 2] = -200.0 - 0.001 * (0.5 + 0.4 * (node % 6));
  const PointMotion<double> fairlead{oc4_fairlead + Vector3(0.7, -0.4, 0.3), Vector3(0.8, -0.3, 0.25),
                                     Vector3(0.15, 0.05, -0.1)};
  return {std::move(line), x, v, a, fairlead};
}

TEST(BeamLine, JacobianMatchesCentralDifferences) {
  for (MassModel mass : {MassModel::lumped, MassModel::consistent}) {
    const LoadedLine loaded = loaded_line(mass);
    const BeamLine& line = loaded.line;
    const Eigen::VectorXd &x = loaded.x, &v = loaded.v, &a = loaded.a;
    const PointMotion<double>& fairlead = loaded.fairlead;
    const SeaState s = sea(true);
    const double t = 3.7;
    const auto residual = [&](const Eigen::VectorXd& xx, const Eigen::VectorXd& vv, const Eigen::VectorXd& aa) {
      BeamLineEvaluation e;
      line.evaluate(t, s, xx, vv, aa, fairlead, e);
      return e.residual;
    };
    BeamLineEvaluation ev;
    const double step = 1e-7;
    line.evaluate(t, s, x, v, a, fairlead, 1.0, 0.0, 0.0, ev);
    const Eigen::MatrixXd jx = dense(line, ev.jacobian);
    EXPECT_LT(relative_difference(jx, central_difference([&](const Eigen::VectorXd& y) { return residual(y, v, a); }, x, step)),
              1e-6)
        << "dR/dx";
    line.evaluate(t, s, x, v, a, fairlead, 0.0, 1.0, 0.0, ev);
    const Eigen::MatrixXd jv = dense(line, ev.jacobian);
    EXPECT_LT(relative_difference(jv, central_difference([&](const Eigen::VectorXd& y) { return residual(x, y, a); }, v, step)),
              1e-6)
        << "dR/dx'";
    line.evaluate(t, s, x, v, a, fairlead, 0.0, 0.0, 1.0, ev);
    const Eigen::MatrixXd ja = dense(line, ev.jacobian);
    EXPECT_LT(relative_difference(ja, central_difference([&](const Eigen::VectorXd& y) { return residual(x, v, y); }, a, 1e-2)),
              1e-6)
        << "dR/dx''";
    line.evaluate(t, s, x, v, a, fairlead, 1.0, 40.0, 1600.0, ev);
    EXPECT_LT(relative_difference(dense(line, ev.jacobian), jx + 40.0 * jv + 1600.0 * ja), 1e-12);
  }
}

// The fairlead coupling a body needs: the fairlead force's partials in the fairlead's motion and in every line
// coordinate (zero outside fairlead_neighbours()), and every row's partials in the fairlead's motion (zero outside
// the neighbours' rows), against central differences.
TEST(BeamLine, FairleadPartialsMatchCentralDifferences) {
  for (MassModel mass : {MassModel::lumped, MassModel::consistent}) {
    const LoadedLine loaded = loaded_line(mass);
    const BeamLine& line = loaded.line;
    const SeaState s = sea(true);
    const double t = 3.7;
    BeamLineEvaluation ev;
    line.evaluate(t, s, loaded.x, loaded.v, loaded.a, loaded.fairlead, 1.0, 0.0, 0.0, ev);
    const std::array<int, 9> neighbours = line.fairlead_neighbours();
    const int n = line.coordinates();
    for (int kind = 0; kind < 3; ++kind) {
      // In the fairlead's motion: [F; R] against the perturbed position, velocity or acceleration.
      const auto with_fairlead = [&](const Eigen::VectorXd& p) {
        PointMotion<double> f = loaded.fairlead;
        (kind == 0 ? f.position : kind == 1 ? f.velocity : f.acceleration) = p;
        BeamLineEvaluation e;
        line.evaluate(t, s, loaded.x, loaded.v, loaded.a, f, e);
        Eigen::VectorXd out(3 + n);
        out << e.fairlead_force, e.residual;
        return out;
      };
      const Vector3 p0 = kind == 0 ? loaded.fairlead.position : kind == 1 ? loaded.fairlead.velocity
                                                                          : loaded.fairlead.acceleration;
      const Eigen::MatrixXd fd = central_difference(with_fairlead, p0, kind == 2 ? 1e-2 : 1e-6);
      const Matrix3& force = kind == 0   ? ev.force_d_fairlead_position
                             : kind == 1 ? ev.force_d_fairlead_velocity
                                         : ev.force_d_fairlead_acceleration;
      const Eigen::Matrix<double, 9, 3>& rows = kind == 0   ? ev.neighbour_rows_d_fairlead_position
                                                : kind == 1 ? ev.neighbour_rows_d_fairlead_velocity
                                                            : ev.neighbour_rows_d_fairlead_acceleration;
      Eigen::MatrixXd all_rows = Eigen::MatrixXd::Zero(n, 3);
      for (size_t c = 0; c < neighbours.size(); ++c) all_rows.row(neighbours[c]) = rows.row(static_cast<Eigen::Index>(c));
      EXPECT_LT(relative_difference(force, fd.topRows<3>()), 1e-6) << "dF/d fairlead, kind " << kind;
      EXPECT_LT(relative_difference(all_rows, fd.bottomRows(n)), 1e-6) << "dR/d fairlead, kind " << kind;
      // In the line's coordinates: F against perturbed x, x' or x''.
      const auto force_of = [&](const Eigen::VectorXd& y) {
        BeamLineEvaluation e;
        line.evaluate(t, s, kind == 0 ? y : loaded.x, kind == 1 ? y : loaded.v, kind == 2 ? y : loaded.a,
                      loaded.fairlead, e);
        return Eigen::VectorXd(e.fairlead_force);
      };
      const Eigen::VectorXd& y0 = kind == 0 ? loaded.x : kind == 1 ? loaded.v : loaded.a;
      const Eigen::MatrixXd fd_force = central_difference(force_of, y0, kind == 2 ? 1e-2 : 1e-7);
      const Eigen::Matrix<double, 3, 9>& partial = kind == 0   ? ev.force_d_neighbour_position
                                                   : kind == 1 ? ev.force_d_neighbour_velocity
                                                               : ev.force_d_neighbour_acceleration;
      Eigen::MatrixXd all_columns = Eigen::MatrixXd::Zero(3, n);
      for (size_t c = 0; c < neighbours.size(); ++c)
        all_columns.col(neighbours[c]) = partial.col(static_cast<Eigen::Index>(c));
      EXPECT_LT(relative_difference(all_columns, fd_force), 1e-6) << "dF/dx, kind " << kind;
    }
  }
}

// EI -> 0: the beam line of a chain with EI = 10 N m^2 (bending length sqrt(EI / T) ~ 4 mm against 42 m
// elements) rests where the truss line of the same chain does, on the same penalty seabed.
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

// A horizontal line of weight w in water, tension T, pinned at both ends (no moment), sag small: the tensioned
// beam EI y'''' - T y'' = -w with y = y'' = 0 at both ends has the curvature
//   kappa(x) = (w / T) [1 - cosh((x - L/2) / lambda) / cosh(L / (2 lambda))],   lambda = sqrt(EI / T)
// so the bending moment EI kappa rises from 0 at the pinned end to the string's EI w / T over the length
// lambda. Two EI (lambda = 2 m and 4 m, 0.25 m elements) against it.
TEST(BeamLine, BendingBoundaryLayerAtAPinnedEndScalesWithSqrtEIOverT) {
  LineType type;
  type.diameter = 0.05;
  type.mass_per_length = 5.0;
  type.axial_stiffness = 1e8;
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

}  // namespace
}  // namespace floatdyn
