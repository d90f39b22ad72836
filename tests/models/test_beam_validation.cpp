// The beam element against independent values (issue 13): cantilever tip load (Timoshenko closed form
// P L^3 / (3 EI) + P L / GA, observed order 2) and tip moment; a cantilever rolled into a full circle by
// M = 2 pi EI / L (elastica: constant curvature M / EI), observed order and 1e-4 at a fine mesh; natural
// frequencies of clamped-free and free-free Euler-Bernoulli beams and of a cantilever with a tip mass
// (closed-form frequency equation); Euler buckling of a pinned column; finite torsion T L / GJ; modal
// damping ratios of Rayleigh damping alpha / (2 w) + beta w / 2.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>
#include <vector>

#include <Eigen/Dense>

#include "models/structure/beam_structure.hpp"
#include "tests/support/beam_fixtures.hpp"
#include "tests/support/hanging_catenary.hpp"

namespace floatdyn {
namespace {

using testing::beam_modes;
using testing::BeamModes;
using testing::clamped_at_node_0;
using testing::free_indices;
using testing::slender_section;
using testing::solve_statics;
using testing::straight_beam;

double bisect(const std::function<double(double)>& f, double lo, double hi);

constexpr double pi = std::numbers::pi;
constexpr double length = 10.0;  // m

Vector3 tip_position(const BeamStructure& beam, const Eigen::VectorXd& q) {
  return q.segment<3>(6 * (beam.nodes() - 1));
}

// Static tip deflection under a tip force P along y: w = P L^3 / (3 EI_z) + P L / GA_y. The elements
// integrate the rotation exactly and the deflection by the trapezoidal rule, an O(h^2) error.
TEST(BeamValidation, CantileverTipLoad) {
  const BeamSection section = slender_section();
  const double P = 1.0;  // N: w / L ~ 3e-5, geometric nonlinearity ~1e-9
  const double exact = P * std::pow(length, 3) / (3.0 * section.bending_stiffness_z) + P * length / section.shear_stiffness_y;
  const double exact_rotation = P * length * length / (2.0 * section.bending_stiffness_z);
  std::vector<double> errors;
  for (int n : {4, 8, 16, 32, 64}) {
    BeamStructure beam = straight_beam(n, length, section);
    beam.add_nodal_load({n, Vector3(0.0, P, 0.0), Vector3::Zero()});
    const Eigen::VectorXd q = solve_statics(beam, beam.reference_coordinates(), clamped_at_node_0(beam));
    errors.push_back(std::abs(tip_position(beam, q)[1] - exact) / exact);
    const Matrix3 R = beam.node_rotation(n, q);
    EXPECT_NEAR(std::atan2(R(1, 0), R(0, 0)), exact_rotation, 1e-6 * exact_rotation) << n;
  }
  for (size_t k = 1; k < errors.size(); ++k) {
    const double order = std::log2(errors[k - 1] / errors[k]);
    std::printf("tip load: N = %d relative error %.3e, observed order %.3f\n", 4 << k, errors[k], order);
    EXPECT_NEAR(order, 2.0, 0.05);
  }
  EXPECT_LT(errors.back(), 1e-4);
}

// Section forces by statics: under a dead tip load (force F, moment T) every section carries, in world axes,
// the force F and the moment (r_tip - r) x F + T about its centre r. Checked at the midpoint of the root
// element, where a tower-base bending moment would be read: r is the mean of its nodes, about which the
// midpoint moment R_m M is the transmitted moment up to O((h kappa)^2) (h kappa = 0.02 for h = L / 10).
TEST(BeamValidation, SectionResultantsOfACantilever) {
  const BeamSection section = slender_section();
  const Vector3 F(50.0, 2.0e3, -1.0e3), T(3.0e2, 0.0, 0.0);  // N, N m: tip rotation ~0.01 rad
  std::vector<double> errors;
  for (int n : {10, 20}) {
    BeamStructure beam = straight_beam(n, length, section);
    beam.add_nodal_load({n, F, T});
    const Eigen::VectorXd q = solve_statics(beam, beam.reference_coordinates(), clamped_at_node_0(beam));
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(beam.coordinates());
    const BeamResultants root = beam.resultants(0, q, zero);
    EXPECT_LT((root.frame * root.force - F).norm(), 1e-9 * F.norm());
    const Vector3 centre = 0.5 * (q.segment<3>(0) + q.segment<3>(6));
    const Vector3 moment = (tip_position(beam, q) - centre).cross(F) + T;
    errors.push_back((root.frame * root.moment - moment).norm() / moment.norm());
    // The residual's pass gives every element's section forces too: the same numbers.
    Eigen::VectorXd r;
    std::vector<BeamResultants> all;
    beam.residual(q, zero, zero, r, &all);
    ASSERT_EQ(all.size(), static_cast<size_t>(n));
    EXPECT_LT((all[0].frame * all[0].force - F).norm(), 1e-9 * F.norm());
    EXPECT_EQ(all[0].moment, root.moment);
    EXPECT_EQ(all[0].frame, root.frame);
    EXPECT_EQ(all[n - 1].force, beam.resultants(n - 1, q, zero).force);
  }
  std::printf("root section moment: relative difference %.3e (h = L / 10), %.3e (L / 20)\n", errors[0], errors[1]);
  EXPECT_LT(errors[0], 1e-5);
  EXPECT_NEAR(std::log2(errors[0] / errors[1]), 2.0, 0.1);
}

// A cantilever on a flexible clamp: the root node held by a ground spring of translational stiffness k_t and
// rotational stiffness k_r. Under a tip force P the tip moves P / k_t + (P L / k_r) L + P L^3 / (3 EI) + P L / GA;
// the beam part carries the elements' 1 / (4 N^2).
TEST(BeamValidation, CantileverOnAFlexibleClamp) {
  const BeamSection section = slender_section();
  const int n = 64;
  const double P = 1.0, k_t = 2e5, k_r = 5e6;
  Matrix6 K = Matrix6::Zero();
  K.diagonal() << k_t, k_t, k_t, k_r, k_r, k_r;
  BeamStructure reference = straight_beam(n, length, section);
  std::vector<BeamNode> nodes;
  std::vector<BeamElementSpec> specs;
  for (int i = 0; i < reference.nodes(); ++i) nodes.push_back(reference.node(i));
  for (int e = 0; e < reference.elements(); ++e) specs.push_back(reference.element_spec(e));
  BeamStructure beam(nodes, specs, BeamMassModel::consistent, Vector3::Zero(), {{-1, 0, K, Matrix6::Zero()}});
  beam.add_nodal_load({n, Vector3(0.0, P, 0.0), Vector3::Zero()});
  const std::vector<bool> nothing_fixed(static_cast<size_t>(beam.coordinates()), false);
  const Eigen::VectorXd q = solve_statics(beam, beam.reference_coordinates(), nothing_fixed);
  const double bending = P * std::pow(length, 3) / (3.0 * section.bending_stiffness_z);
  const double exact = P / k_t + P * length * length / k_r + bending + P * length / section.shear_stiffness_y;
  std::printf("flexible clamp N = %d: tip %.9e m, closed form %.9e m\n", n, tip_position(beam, q)[1], exact);
  EXPECT_NEAR(tip_position(beam, q)[1], exact, 1.01 * bending / (4.0 * n * n));
}

// A tip moment bends the cantilever to constant curvature M / EI: w = M L^2 / (2 EI), rotation M L / EI,
// exact on any mesh (the midpoint curvature and the trapezoidal deflection are exact for it).
TEST(BeamValidation, CantileverTipMoment) {
  const BeamSection section = slender_section(2.0);
  const double M = 1e-5 * section.bending_stiffness_y / length;  // rotation 1e-5 rad
  BeamStructure beam = straight_beam(4, length, section);
  beam.add_nodal_load({4, Vector3::Zero(), Vector3(0.0, M, 0.0)});  // about y: bends towards -z
  const Eigen::VectorXd q = solve_statics(beam, beam.reference_coordinates(), clamped_at_node_0(beam));
  const double w = M * length * length / (2.0 * section.bending_stiffness_y);
  EXPECT_NEAR(-tip_position(beam, q)[2], w, 1e-8 * w);
  const Matrix3 R = beam.node_rotation(4, q);
  EXPECT_NEAR(std::atan2(R(0, 2), R(0, 0)), M * length / section.bending_stiffness_y, 1e-9 * M * length / section.bending_stiffness_y);
}

// M = 2 pi EI / L rolls the cantilever into a circle of radius R = L / (2 pi) (the elastica of a tip
// moment is a circular arc). The tip returns to the root with its rotation 2 pi; the node at mid-length is
// at (0, 2 R). Four load steps, the rotations re-based after each: the rotation vectors stay below pi / 2.
TEST(BeamValidation, CantileverRolledIntoACircle) {
  const BeamSection section = slender_section();
  const double M = 2.0 * pi * section.bending_stiffness_z / length;
  const Vector3 mid_exact(0.0, length / pi, 0.0);
  std::vector<double> errors;
  for (int n : {16, 32, 64, 128}) {
    BeamStructure beam = straight_beam(n, length, section);
    beam.add_nodal_load({n, Vector3::Zero(), Vector3(0.0, 0.0, M)});
    const Eigen::VectorXd q = solve_statics(beam, beam.reference_coordinates(), clamped_at_node_0(beam), 4);
    EXPECT_LT(tip_position(beam, q).norm() / length, 1e-9) << n;
    EXPECT_LT((beam.node_rotation(n, q) - Matrix3::Identity()).norm(), 1e-9) << n;
    // A quarter of the way round the node is turned by pi / 2.
    const Matrix3 quarter = beam.node_rotation(n / 4, q);
    EXPECT_LT((quarter - Eigen::AngleAxisd(pi / 2.0, Vector3::UnitZ()).toRotationMatrix()).norm(), 1e-9) << n;
    errors.push_back((q.segment<3>(6 * (n / 2)) - mid_exact).norm() / length);
  }
  for (size_t k = 1; k < errors.size(); ++k) {
    const double order = std::log2(errors[k - 1] / errors[k]);
    std::printf("circle: N = %d mid-length error / L %.3e, observed order %.3f\n", 16 << k, errors[k], order);
    EXPECT_NEAR(order, 2.0, 0.05);
  }
  EXPECT_LT(errors.back(), 1e-4);
}

// The elastica of a cantilever under a dead tip force P normal to its axis, extensible and shear-flexible as the
// element's continuum (Reissner's beam): with theta(s) the section's angle, the internal force P e_y has the
// axial part P sin theta and the shear part P cos theta, so
//   EI theta'' = -P cos theta,  x' = cos theta (1 + P sin theta / EA) - sin theta P cos theta / GA,
//   y' = sin theta (1 + P sin theta / EA) + cos theta P cos theta / GA,  theta(0) = 0, theta'(L) = 0.
// Shooting on theta'(0) (bisection on theta'(L)), classical Runge-Kutta with 4000 steps (error ~1e-13).
// Returns the tip (x, y) / L; axial = P / EA, shear = P / GA (0, 0: Euler's inextensible elastica).
Eigen::Vector2d elastica_tip(double load_parameter, double axial = 0.0, double shear = 0.0) {  // P L^2 / EI
  const auto integrate = [=](double curvature0, Eigen::Vector2d* tip) {
    Eigen::Vector4d y(0.0, curvature0, 0.0, 0.0);  // theta, theta', x, y with s and lengths in units of L
    const auto rate = [=](const Eigen::Vector4d& u) {
      const double c = std::cos(u[0]), s = std::sin(u[0]);
      return Eigen::Vector4d(u[1], -load_parameter * c, c * (1.0 + axial * s) - s * shear * c,
                             s * (1.0 + axial * s) + c * shear * c);
    };
    const int steps = 4000;
    const double h = 1.0 / steps;
    for (int i = 0; i < steps; ++i) {
      const Eigen::Vector4d k1 = rate(y), k2 = rate(y + 0.5 * h * k1), k3 = rate(y + 0.5 * h * k2), k4 = rate(y + h * k3);
      y += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
    if (tip) *tip = Eigen::Vector2d(y[2], y[3]);
    return y[1];
  };
  const double curvature0 = bisect([&](double k) { return integrate(k, nullptr); }, 1e-6, load_parameter);
  Eigen::Vector2d tip;
  integrate(curvature0, &tip);
  return tip;
}

// Large deflection under a tip force (Mattiasson 1981 tabulates the inextensible elastica: P L^2 / EI = 1 gives
// tip deflections 0.30172 L across and 0.05643 L along): P L^2 / EI = 2 and 5, in 3 load steps, against the
// shooting solution above; observed order 2 and 1e-4 at 64 elements.
TEST(BeamValidation, CantileverLargeDeflectionUnderATipForce) {
  const Eigen::Vector2d mattiasson = elastica_tip(1.0);
  EXPECT_NEAR(mattiasson[1], 0.30172, 1e-5);
  EXPECT_NEAR(1.0 - mattiasson[0], 0.05643, 1e-5);
  const BeamSection section = slender_section();
  for (double load_parameter : {2.0, 5.0}) {
    const double P = load_parameter * section.bending_stiffness_z / (length * length);
    const Eigen::Vector2d exact = elastica_tip(load_parameter, P / section.axial_stiffness, P / section.shear_stiffness_y);
    std::vector<double> errors;
    for (int n : {8, 16, 32, 64}) {
      BeamStructure beam = straight_beam(n, length, section);
      beam.add_nodal_load({n, Vector3(0.0, P, 0.0), Vector3::Zero()});
      const Eigen::VectorXd q = solve_statics(beam, beam.reference_coordinates(), clamped_at_node_0(beam), 3);
      const Vector3 tip = tip_position(beam, q) / length;
      errors.push_back((tip.head<2>() - exact).norm());
    }
    for (size_t k = 1; k < errors.size(); ++k) {
      const double order = std::log2(errors[k - 1] / errors[k]);
      std::printf("tip force P L^2 / EI = %.0f: N = %d tip error / L %.3e, observed order %.3f\n", load_parameter,
                  8 << k, errors[k], order);
      EXPECT_NEAR(order, 2.0, 0.1);
    }
    EXPECT_LT(errors.back(), 1e-4);
  }
}

// A beam with vanishing bending stiffness (EI = 1e-2 N m^2: sqrt(EI / T) ~ 3 mm, well inside one 1 m element)
// hanging between two pins under its weight is the elastic catenary (the truss lines' reference,
// tests/support/hanging_catenary.hpp): 100 m between points 80 m apart at one level, w = 98 N/m, EA = 1e7 N.
// Started from the catenary itself (positions and tangents), Newton settles the beam's own equilibrium.
TEST(BeamValidation, HangingBeamWithVanishingBendingStiffnessIsTheElasticCatenary) {
  const double line_length = 100.0, span = 80.0, g = 9.80665;
  BeamSection section = slender_section();
  section.axial_stiffness = section.shear_stiffness_y = section.shear_stiffness_z = 1e7;
  section.bending_stiffness_y = section.bending_stiffness_z = 1e-2;
  section.torsional_stiffness = 1e-2;
  const double w = section.mass_per_length * g;
  const int n = 100;
  BeamStructure reference = straight_beam(n, line_length, section);
  std::vector<BeamNode> nodes;
  std::vector<BeamElementSpec> specs;
  for (int i = 0; i < reference.nodes(); ++i) nodes.push_back(reference.node(i));
  for (int e = 0; e < reference.elements(); ++e) specs.push_back(reference.element_spec(e));
  BeamStructure beam(nodes, specs, BeamMassModel::consistent, Vector3(0.0, 0.0, -g));
  const testing::HangingLine exact = testing::hanging_elastic_catenary(span, 0.0, line_length, w, section.axial_stiffness);
  const double H = exact.h, Va = exact.v_anchor, EA = section.axial_stiffness;
  const auto on_catenary = [&](double s) {  // position at unstretched arclength s, and the tangent's angle
    const double x = H / w * (std::asinh((Va + w * s) / H) - std::asinh(Va / H)) + H * s / EA;
    const double z = (std::hypot(H, Va + w * s) - std::hypot(H, Va)) / w + (Va * s + 0.5 * w * s * s) / EA;
    return std::pair{Vector3(x, 0.0, z), std::atan2(Va + w * s, H)};
  };
  Eigen::VectorXd q = beam.reference_coordinates();
  for (int i = 0; i <= n; ++i) {
    const auto [position, angle] = on_catenary(line_length * i / n);
    q.segment<3>(6 * i) = position;
    q.segment<3>(6 * i + 3) = Vector3(0.0, -angle, 0.0);  // turns e1 onto the tangent (cos, 0, sin)
  }
  std::vector<bool> fixed(static_cast<size_t>(beam.coordinates()), false);
  for (int j : {0, 1, 2, 3}) fixed[static_cast<size_t>(j)] = true;  // pin (and the line's free twist held)
  for (int j : {0, 1, 2}) fixed[static_cast<size_t>(6 * n + j)] = true;
  q = solve_statics(beam, q, fixed);
  double worst = 0.0;
  for (int i = 0; i <= n; ++i) worst = std::max(worst, (q.segment<3>(6 * i) - on_catenary(line_length * i / n).first).norm());
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(beam.coordinates());
  const BeamResultants middle = beam.resultants(n / 2, q, zero);
  const double horizontal = (middle.frame * middle.force)[0];
  std::printf("hanging beam, EI -> 0, N = %d: nodes off the catenary by %.3e L at most, H %.6f N, closed form %.6f N\n", n,
              worst / line_length, horizontal, H);
  EXPECT_LT(worst / line_length, 1e-4);
  EXPECT_NEAR(horizontal / H, 1.0, 1e-4);
}

// The bending boundary layer of a tensioned beam: clamped at x = 0 turned by theta0, pulled by T at a roller at
// x = L (no moment there). With lambda = sqrt(EI / T), EI w'''' - T w'' = 0 gives, for L >> lambda (e^(-L/lambda)
// dropped), the section angle theta(x) = B (1 - (L / lambda) e^(-x / lambda)), B = -theta0 lambda / (L - lambda):
// the clamp's angle relaxes to the chord's over the length sqrt(EI / T). lambda = 1 m, L = 20 m, theta0 = 1e-4.
TEST(BeamValidation, BendingBoundaryLayerOfATensionedBeam) {
  const double T = 1e4, lambda = 1.0, L = 20.0, theta0 = 1e-4;
  BeamSection section = slender_section();
  section.bending_stiffness_y = section.bending_stiffness_z = T * lambda * lambda;
  const double B = -theta0 * lambda / (L - lambda);
  const auto exact = [&](double x) { return B * (1.0 - (L / lambda) * std::exp(-x / lambda)); };
  std::vector<double> errors;
  for (int n : {50, 100}) {
    BeamStructure beam = straight_beam(n, L, section);
    beam.add_nodal_load({n, Vector3(T, 0.0, 0.0), Vector3::Zero()});
    Eigen::VectorXd q = beam.reference_coordinates();
    q[5] = theta0;  // the clamp, turned about z
    std::vector<bool> fixed = clamped_at_node_0(beam);
    for (int j : {1, 2}) fixed[static_cast<size_t>(6 * n + j)] = true;
    q = solve_statics(beam, q, fixed);
    double worst = 0.0;
    for (int i = 0; i <= n; ++i) {
      const Matrix3 R = beam.node_rotation(i, q);
      worst = std::max(worst, std::abs(std::atan2(R(1, 0), R(0, 0)) - exact(L * i / n)));
    }
    errors.push_back(worst / theta0);
  }
  const double order = std::log2(errors[0] / errors[1]);
  std::printf("boundary layer sqrt(EI / T) = %.1f m: max angle error / theta0 %.3e (h = lambda / 2.5), %.3e (lambda / 5), "
              "observed order %.3f\n", lambda, errors[0], errors[1], order);
  EXPECT_LT(errors[1], 1e-2);
  EXPECT_NEAR(order, 2.0, 0.1);
}

// Which free coordinates are the bending in the x-y plane: the y translations and the z rotations.
std::vector<bool> in_plane_xy(const std::vector<int>& free) {
  std::vector<bool> in(free.size());
  for (size_t k = 0; k < free.size(); ++k) in[k] = (free[k] % 6 == 1 || free[k] % 6 == 5);
  return in;
}

// The frequencies (rad/s) of the modes whose mass-normalised shape lies (> 99 %) in the x-y plane,
// ascending, above min_frequency.
std::vector<double> in_plane_frequencies(const BeamStructure& beam, const Eigen::VectorXd& q,
                                         const std::vector<int>& free, double min_frequency) {
  const BeamModes modes = beam_modes(beam, q, free);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(beam.coordinates());
  const Eigen::MatrixXd M = testing::restricted(beam.jacobian(q, zero, zero, 0.0, 0.0, 1.0), free);
  const std::vector<bool> in = in_plane_xy(free);
  std::vector<double> out;
  for (Eigen::Index m = 0; m < modes.frequencies.size(); ++m) {
    Eigen::VectorXd part = modes.shapes.col(m);
    for (size_t k = 0; k < free.size(); ++k)
      if (!in[k]) part[static_cast<Eigen::Index>(k)] = 0.0;
    const double fraction = part.dot(M * part) / modes.shapes.col(m).dot(M * modes.shapes.col(m));
    if (fraction > 0.99 && modes.frequencies[m] > min_frequency) out.push_back(modes.frequencies[m]);
  }
  return out;
}

// Bending in x-y uses EI_z; EI_y = EI_z / 2.25 keeps the two planes' frequencies apart.
double bending_frequency(double beta_l, const BeamSection& s) {
  return beta_l * beta_l * std::sqrt(s.bending_stiffness_z / (s.mass_per_length * std::pow(length, 4)));
}

// Within 0.5 % at N = 40. The observed order from three meshes, log2((w_10 - w_20) / (w_20 - w_40)), is 2
// (linear elements); it is taken from differences because the limit is the Timoshenko-Rayleigh beam's
// frequency, ~1e-5 below Euler-Bernoulli's for this section (shear and rotary inertia, (r / L)^2 ~ 2e-6).
TEST(BeamValidation, ClampedFreeFrequencies) {
  const BeamSection section = slender_section(2.25);
  const double roots[3] = {1.875104069, 4.694091133, 7.854757438};  // 1 + cos(bL) cosh(bL) = 0
  std::vector<std::vector<double>> w;
  for (int n : {10, 20, 40}) {
    BeamStructure beam = straight_beam(n, length, section);
    const Eigen::VectorXd q = beam.reference_coordinates();
    w.push_back(in_plane_frequencies(beam, q, free_indices(clamped_at_node_0(beam)), 0.0));
    ASSERT_GE(w.back().size(), 3u);
  }
  for (size_t k = 0; k < 3; ++k) {
    const double exact = bending_frequency(roots[k], section);
    const double order = std::log2((w[0][k] - w[1][k]) / (w[1][k] - w[2][k]));
    std::printf("clamped-free N = 40 mode %zu: %.6f rad/s, exact %.6f, error %.3e, observed order %.3f\n", k + 1,
                w[2][k], exact, w[2][k] / exact - 1.0, order);
    EXPECT_NEAR(w[2][k] / exact, 1.0, 5e-3);
    EXPECT_NEAR(order, 2.0, 0.1);
  }
}

TEST(BeamValidation, FreeFreeFrequencies) {
  const BeamSection section = slender_section(2.25);
  const int n = 40;
  BeamStructure beam = straight_beam(n, length, section);
  const Eigen::VectorXd q = beam.reference_coordinates();
  std::vector<int> all(static_cast<size_t>(beam.coordinates()));
  for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  const double first = bending_frequency(4.730040745, section);
  const std::vector<double> w = in_plane_frequencies(beam, q, all, 1e-3 * first);  // skip the two rigid modes
  ASSERT_GE(w.size(), 2u);
  const double roots[2] = {4.730040745, 7.853204624};  // 1 - cos(bL) cosh(bL) = 0
  for (int k = 0; k < 2; ++k) {
    const double exact = bending_frequency(roots[k], section);
    std::printf("free-free N = %d mode %d: %.6f rad/s, exact %.6f, error %.3e\n", n, k + 1, w[k], exact, w[k] / exact - 1.0);
    EXPECT_NEAR(w[static_cast<size_t>(k)] / exact, 1.0, 5e-3);
  }
}

// Root of f in [lo, hi] (f(lo) f(hi) < 0) by bisection.
double bisect(const std::function<double(double)>& f, double lo, double hi) {
  double f_lo = f(lo);
  for (int i = 0; i < 200 && hi - lo > 1e-13 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    const double f_mid = f(mid);
    if ((f_mid < 0.0) == (f_lo < 0.0)) {
      lo = mid;
      f_lo = f_mid;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

// A cantilever with a tip point mass M_t = mu m L (no rotary inertia): the roots b of
// 1 + cos b cosh b + mu b (cos b sinh b - sin b cosh b) = 0 give w = b^2 sqrt(EI / (m L^4)).
TEST(BeamValidation, CantileverWithTipMassFrequencies) {
  const BeamSection section = slender_section(2.25);
  const double mu = 1.0;
  const auto equation = [mu](double b) {
    return 1.0 + std::cos(b) * std::cosh(b) + mu * b * (std::cos(b) * std::sinh(b) - std::sin(b) * std::cosh(b));
  };
  const double roots[2] = {bisect(equation, 0.5, 1.875), bisect(equation, 3.0, 4.694)};
  const int n = 40;
  BeamStructure beam = straight_beam(n, length, section);
  beam.add_point_mass({n, mu * section.mass_per_length * length, Matrix3::Zero()});
  const Eigen::VectorXd q = beam.reference_coordinates();
  const std::vector<double> w = in_plane_frequencies(beam, q, free_indices(clamped_at_node_0(beam)), 0.0);
  ASSERT_GE(w.size(), 2u);
  for (int k = 0; k < 2; ++k) {
    const double exact = bending_frequency(roots[k], section);
    std::printf("tip mass mu = 1, N = %d mode %d: b L = %.6f, %.6f rad/s, exact %.6f, error %.3e\n", n, k + 1, roots[k],
                w[k], exact, w[k] / exact - 1.0);
    EXPECT_NEAR(w[static_cast<size_t>(k)] / exact, 1.0, 5e-3);
  }
}

// A pinned-pinned column under a dead axial load P: the smallest eigenvalue of the tangent stiffness at
// the straight equilibrium passes through zero at P_cr = P_E / (1 + P_E / GA) (Euler P_E = pi^2 EI / L^2,
// Engesser's shear correction, here 1e-5).
TEST(BeamValidation, EulerBucklingOfAPinnedColumn) {
  const BeamSection section = slender_section();
  const int n = 20;
  const double euler = pi * pi * section.bending_stiffness_y / (length * length);
  const double exact = euler / (1.0 + euler / section.shear_stiffness_y);
  const auto smallest_eigenvalue = [&](double P) {
    BeamStructure beam = straight_beam(n, length, section);
    beam.add_nodal_load({n, Vector3(-P, 0.0, 0.0), Vector3::Zero()});
    std::vector<bool> fixed(static_cast<size_t>(beam.coordinates()), false);
    for (int j : {0, 1, 2, 3}) fixed[static_cast<size_t>(j)] = true;            // pin, no twist
    for (int j : {1, 2}) fixed[static_cast<size_t>(6 * n + j)] = true;          // roller along x
    const Eigen::VectorXd q = solve_statics(beam, beam.reference_coordinates(), fixed);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(beam.coordinates());
    Eigen::MatrixXd K = testing::restricted(beam.jacobian(q, zero, zero, 1.0, 0.0, 0.0), free_indices(fixed));
    K = 0.5 * (K + K.transpose()).eval();
    return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(K, Eigen::EigenvaluesOnly).eigenvalues()[0];
  };
  ASSERT_GT(smallest_eigenvalue(0.5 * euler), 0.0);
  ASSERT_LT(smallest_eigenvalue(1.5 * euler), 0.0);
  const double critical = bisect(smallest_eigenvalue, 0.5 * euler, 1.5 * euler);
  std::printf("buckling N = %d: P_cr %.3f N, closed form %.3f N, error %.3e\n", n, critical, exact, critical / exact - 1.0);
  EXPECT_NEAR(critical / exact, 1.0, 1e-2);
}

// A tip torque T twists a cantilever uniformly: the section at x turns by T x / GJ about the axis, exactly
// on any mesh and for any angle (here 3 pi / 2 in six load steps), and the axis does not move.
TEST(BeamValidation, FiniteTorsion) {
  const BeamSection section = slender_section(2.0);
  const int n = 4;
  const double twist = 1.5 * pi;
  const double T = twist * section.torsional_stiffness / length;
  BeamStructure beam = straight_beam(n, length, section);
  beam.add_nodal_load({n, Vector3::Zero(), Vector3(T, 0.0, 0.0)});
  const Eigen::VectorXd q = solve_statics(beam, beam.reference_coordinates(), clamped_at_node_0(beam), 6);
  for (int i = 0; i <= n; ++i) {
    const Matrix3 exact = Eigen::AngleAxisd(twist * i / n, Vector3::UnitX()).toRotationMatrix();
    EXPECT_LT((beam.node_rotation(i, q) - exact).norm(), 1e-10) << i;
    EXPECT_LT((q.segment<3>(6 * i) - Vector3(length * i / n, 0.0, 0.0)).norm(), 1e-12) << i;
  }
}

// Rayleigh damping (MODEL Eq. 5-6): at rest dR/dv = alpha M + beta K, so each undamped mode has
// z = phi^T C phi / (2 w) = alpha / (2 w) + beta w / 2.
TEST(BeamValidation, RayleighDampingGivesTheModalRatios) {
  const BeamSection section = slender_section(2.25);
  const RayleighCoefficients c{0.4, 2e-4};
  BeamStructure beam = straight_beam(20, length, section, BeamMassModel::consistent, c);
  const Eigen::VectorXd q = beam.reference_coordinates();
  const std::vector<int> free = free_indices(clamped_at_node_0(beam));
  const BeamModes modes = beam_modes(beam, q, free);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(beam.coordinates());
  const Eigen::MatrixXd C = testing::restricted(beam.jacobian(q, zero, zero, 0.0, 1.0, 0.0), free);
  for (Eigen::Index m = 0; m < 6; ++m) {
    const double w = modes.frequencies[m];
    const double ratio = modes.shapes.col(m).dot(C * modes.shapes.col(m)) / (2.0 * w);
    // The eigenvectors of a stiffness spanning EA / h to EI / L^3 (~1e8) carry rounding of ~1e-8.
    EXPECT_NEAR(ratio, rayleigh_damping_ratio(c, w), 1e-7 * rayleigh_damping_ratio(c, w)) << m;
  }
}

}  // namespace
}  // namespace floatdyn
