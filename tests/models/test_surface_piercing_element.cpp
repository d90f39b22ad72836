// A structure's surface-piercing elements (models/structure/surface_piercing_element.hpp, issue 13): their loads
// against the platform's strip theory on the same cylinder in the same rigid motion (member_loads.hpp, tested on
// its own against closed forms), the still-water buoyancy, centre and heave stiffness against the closed forms,
// continuity as the surface passes a node, and the Jacobian against central differences.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "models/hydro/member_loads.hpp"
#include "models/structure/structure_hydrodynamics.hpp"
#include "models/structure/surface_piercing_element.hpp"
#include "tests/support/cylinder_member.hpp"
#include "tests/support/sea_states.hpp"
#include "tests/support/structure_loads_jacobian.hpp"

namespace floatdyn {
namespace {

constexpr double pi = std::numbers::pi;

LineType coefficients(double D, double Ca, double Cd, double CaAx, double CdAx) {
  return testing::element_coefficients(D, Ca, Cd, CaAx, CdAx);
}

// An inclined column of three elements through the surface, bent at its nodes: (0, 0, -12) -> (1, 0.5, -5) ->
// (2, 0.7, 5) -> (2.5, 1, 12); or straight, from (0, 0, -12) to (2.5, 1, 12) through the same heights.
BeamStructure column(bool straight = false) {
  std::vector<BeamNode> nodes(4);
  const double z[4] = {-12, -5, 5, 12};
  nodes[0].position = Vector3(0, 0, -12);
  nodes[1].position = Vector3(1, 0.5, -5);
  nodes[2].position = Vector3(2, 0.7, 5);
  nodes[3].position = Vector3(2.5, 1, 12);
  if (straight)
    for (int i = 0; i < 4; ++i) nodes[static_cast<size_t>(i)].position = Vector3(2.5, 1, 24) * ((z[i] + 12) / 24) + Vector3(0, 0, -12);
  std::vector<BeamElementSpec> elements(3);
  for (int e = 0; e < 3; ++e) {
    elements[static_cast<size_t>(e)].node_a = e;
    elements[static_cast<size_t>(e)].node_b = e + 1;
    elements[static_cast<size_t>(e)].section = tubular_section(2.1e11, 8.08e10, 7850.0, 2.0, 0.03);
  }
  return BeamStructure(nodes, elements, BeamMassModel::lumped, Vector3(0, 0, -9.81));
}

StructureHydrodynamics piercing_column(const BeamStructure& s) {
  return StructureHydrodynamics(s, {{0, coefficients(2.0, 1.0, 0.9, 0.2, 0.1), true},
                                    {1, coefficients(2.0, 0.8, 1.1, 0.3, 0.2), true},
                                    {2, coefficients(2.0, 1.0, 0.7, 0.0, 0.0), true}});
}

// A body motion at zero rotation (so the generalised moment is the moment about the body's origin) with a
// translation, linear and angular velocity and acceleration.
BodyMotion<double> rigid_motion(double heave) {
  Vector6 q, v, a;
  q << 0.3, -0.2, heave, 0, 0, 0;
  v << 0.4, -0.3, 0.5, 0.02, -0.03, 0.01;
  a << 0.1, 0.2, -0.15, 0.01, 0.015, -0.02;
  return BodyMotion<double>::from_coordinates(q, v, a);
}

// The same cylinder in the same rigid motion, as one strip of a platform member and as one surface-piercing
// structure element, in a regular wave with current: the same force and moment (the chord's linear interpolation
// of the nodes' motion is the rigid body's), cut, fully wet and dry. Only the transverse coefficients and the
// axial Froude-Krylov load, which both models have.
TEST(SurfacePiercingElement, LoadsAreTheStripTheorysOnTheSameCylinder) {
  const auto sea = std::make_shared<SeaState>(testing::waves_and_current());
  const Vector3 a(1.0, 0.5, -6.0), b(2.0, 0.2, 4.0);
  const double D = 2.0, Ca = 0.9, Cd = 1.1, L = (b - a).norm();
  const MemberLoads strip(sea, {testing::cylinder("column", a, b, D, Ca, Cd, 2.0 * L)});  // one strip
  ASSERT_EQ(strip.strips().size(), 1u);
  int cut = 0;
  for (const double heave : {-8.0, -1.0, 0.0, 1.5, 9.0})  // dry, cut, cut, cut, wet
    for (const double t : {2.3, 7.9}) {
      const BodyMotion<double> body = rigid_motion(heave);
      const Vector6 expected = strip.generalized_force(t, body);
      const PointMotion<double> pa = body.point(a), pb = body.point(b);
      const PiercingElementLoad<double> load = surface_piercing_element_load<double>(
          coefficients(D, Ca, Cd, 0.0, 0.0), L, *sea, t, pa.position, pb.position, pa.velocity, pb.velocity,
          pa.acceleration, pb.acceleration);
      const Vector3 force = load.force_a + load.force_b;
      const Vector3 moment = (pa.position - body.position).cross(load.force_a) +
                             (pb.position - body.position).cross(load.force_b) + load.moment_a + load.moment_b;
      const double scale = sea->rho() * sea->g() * pi * D * D / 4.0 * L;  // N, the weight of the whole volume
      EXPECT_LT((force - expected.head<3>()).norm(), 1e-10 * scale) << "heave " << heave << ", t " << t;
      EXPECT_LT((moment - expected.tail<3>()).norm(), 1e-10 * scale * L) << "heave " << heave << ", t " << t;
      cut += load.wetted_fraction > 0.0 && load.wetted_fraction < 1.0;
      if (heave == 9.0) {
        EXPECT_EQ(load.wetted_fraction, 0.0);
      }
      if (heave == -8.0) {
        EXPECT_EQ(load.wetted_fraction, 1.0);
      }
    }
  EXPECT_EQ(cut, 6);
}

// A vertical element from z = -4 to z = 6 at rest in still water: the buoyancy rho g A 4 acts at z = -2, i.e. 0.8 of
// it on the lower node and 0.2 on the upper, and lifting the element by dz takes rho g A dz of it away (the heave
// stiffness of its waterplane).
TEST(SurfacePiercingElement, StillWaterBuoyancyCentreAndHeaveStiffness) {
  std::vector<BeamNode> nodes(2);
  nodes[0].position = Vector3(0, 0, -4);
  nodes[1].position = Vector3(0, 0, 6);
  std::vector<BeamElementSpec> elements(1);
  elements[0].node_a = 0;
  elements[0].node_b = 1;
  elements[0].section = tubular_section(2.1e11, 8.08e10, 7850.0, 3.0, 0.03);
  const BeamStructure s(nodes, elements, BeamMassModel::lumped, Vector3(0, 0, -9.81));
  const StructureHydrodynamics h(s, {{0, coefficients(3.0, 1.0, 1.0, 0.5, 0.5), true}});
  const SeaState sea = testing::still_water();
  const Eigen::VectorXd q = s.reference_coordinates(), zero = Eigen::VectorXd::Zero(s.coordinates());
  const Eigen::VectorXd f = h.nodal_forces(s, sea, 0.0, q, zero, zero);
  const double rho_g_A = sea.rho() * sea.g() * pi * 9.0 / 4.0;  // N/m
  EXPECT_NEAR(f[2], 0.8 * rho_g_A * 4.0, 1e-9 * rho_g_A);
  EXPECT_NEAR(f[6 + 2], 0.2 * rho_g_A * 4.0, 1e-9 * rho_g_A);
  EXPECT_NEAR(f.norm(), std::hypot(f[2], f[8]), 1e-9 * rho_g_A);  // nothing but the vertical buoyancy
  const Eigen::MatrixXd K(h.jacobian(s, sea, 0.0, q, zero, zero, 1.0, 0.0, 0.0));  // dR/dq = -dF/dq
  EXPECT_NEAR(K(2, 2) + K(2, 8) + K(8, 2) + K(8, 8), rho_g_A, 1e-9 * rho_g_A);
  EXPECT_NEAR(h.displaced_volume(s), pi * 9.0 / 4.0 * 4.0, 1e-12);
}

// As the surface passes a node between two piercing elements in line (the straight column's node at z = -5 lifted
// through it), the nodes' loads are continuous: the lower element's wetted part reaches its whole length as the
// upper one's vanishes, and the waterplane moment stays on that node. (Where two elements meet at an angle, the
// moment turns with the element's axis there, as on a bent member's strips.)
TEST(SurfacePiercingElement, LoadsAreContinuousAsTheSurfacePassesANode) {
  const BeamStructure s = column(true);
  const StructureHydrodynamics h = piercing_column(s);
  const SeaState sea = testing::still_water();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(s.coordinates());
  const auto forces_at = [&](double lift) {
    Eigen::VectorXd q = s.reference_coordinates();
    for (int node = 0; node < 4; ++node) q[6 * node + 2] += lift;
    return h.nodal_forces(s, sea, 0.0, q, zero, zero);
  };
  const double scale = sea.rho() * sea.g() * pi * 1.0;  // N per m of wetted length
  for (const double step : {1e-4, 1e-6}) {
    const Eigen::VectorXd below = forces_at(5.0 - step), above = forces_at(5.0 + step);
    EXPECT_LT((below - above).cwiseAbs().maxCoeff(), 10.0 * step * scale) << "step " << step;
  }
}

// dR/dq, dR/dv, dR/da of the loads' rows (R = -F) against central differences, at a deformed moving state of the
// column in a regular wave with current, at instants with the surface in different places.
TEST(SurfacePiercingElement, JacobianMatchesCentralDifferences) {
  const BeamStructure s = column();
  for (const double t : {3.7, 8.1})
    testing::expect_hydrodynamic_jacobian_matches(piercing_column(s), s, testing::waves_and_current(), t,
                                                  testing::moving_state(s), "t " + std::to_string(t));
}

}  // namespace
}  // namespace floatdyn
