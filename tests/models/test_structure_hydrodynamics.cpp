// Hydrodynamic loads on a structure's submerged elements (models/structure/structure_hydrodynamics.hpp, issue 13):
// their Jacobian against central differences, the buoyancy at rest and the drag in a uniform current against their
// closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "models/structure/structure_hydrodynamics.hpp"
#include "tests/support/sea_states.hpp"
#include "tests/support/structure_loads_jacobian.hpp"

namespace floatdyn {
namespace {

constexpr double pi = std::numbers::pi;

// A bent, inclined tube of three elements below the surface: (0, 0, -20) -> (4, 1, -24) -> (9, 1, -25) -> (12, -2, -30).
BeamStructure three_elements(BeamMassModel mass) {
  std::vector<BeamNode> nodes(4);
  nodes[0].position = Vector3(0, 0, -20);
  nodes[1].position = Vector3(4, 1, -24);
  nodes[2].position = Vector3(9, 1, -25);
  nodes[3].position = Vector3(12, -2, -30);
  std::vector<BeamElementSpec> elements(3);
  for (int e = 0; e < 3; ++e) {
    elements[static_cast<size_t>(e)].node_a = e;
    elements[static_cast<size_t>(e)].node_b = e + 1;
    elements[static_cast<size_t>(e)].section = tubular_section(2.1e11, 8.08e10, 7850.0, 1.2, 0.02);
  }
  return BeamStructure(nodes, elements, mass, Vector3(0, 0, -9.81));
}

LineType coefficients(double D, double Ca, double Cd, double CaAx, double CdAx) {
  return testing::element_coefficients(D, Ca, Cd, CaAx, CdAx);
}

StructureHydrodynamics submerged_tube(const BeamStructure& s) {
  return StructureHydrodynamics(s, {{0, coefficients(1.2, 1.0, 1.1, 0.3, 0.2)},
                                    {1, coefficients(1.2, 0.9, 0.8, 0.0, 0.0)},
                                    {2, coefficients(1.0, 1.0, 1.2, 0.5, 0.1)}});
}

using testing::still_water;
using testing::waves_and_current;

// dR/dq, dR/dv, dR/da of the loads' rows (R = -F) against central differences, at a deformed moving state.
TEST(StructureHydrodynamics, JacobianMatchesCentralDifferences) {
  for (const BeamMassModel mass : {BeamMassModel::lumped, BeamMassModel::consistent}) {
    const BeamStructure s = three_elements(mass);
    testing::expect_hydrodynamic_jacobian_matches(submerged_tube(s), s, waves_and_current(), 3.7,
                                                  testing::moving_state(s),
                                                  mass == BeamMassModel::lumped ? "lumped" : "consistent");
  }
}

// At rest in still water the loads are the buoyancy rho g (pi D^2 / 4) L, half on each node of each element.
TEST(StructureHydrodynamics, BuoyancyAtRestIsTheDisplacedWeight) {
  const BeamStructure s = three_elements(BeamMassModel::lumped);
  const StructureHydrodynamics h = submerged_tube(s);
  const SeaState sea = still_water();
  const Eigen::VectorXd q = s.reference_coordinates(), zero = Eigen::VectorXd::Zero(s.coordinates());
  const Eigen::VectorXd f = h.nodal_forces(s, sea, 0.0, q, zero, zero);
  const double D[3] = {1.2, 1.2, 1.0};
  Eigen::VectorXd expected = Eigen::VectorXd::Zero(s.coordinates());
  for (int e = 0; e < 3; ++e) {
    const double L = (s.node(e + 1).position - s.node(e).position).norm();
    const double half = 0.5 * sea.rho() * sea.g() * pi * D[e] * D[e] / 4.0 * L;
    expected[6 * e + 2] += half;
    expected[6 * (e + 1) + 2] += half;
  }
  EXPECT_LT((f - expected).cwiseAbs().maxCoeff(), 1e-9 * expected.cwiseAbs().maxCoeff());
}

// A horizontal element along y, at rest in a uniform current U along x (no waves): on each node half the drag
// 1/2 rho Cd D L U^2 along x, and the buoyancy; the axial coefficients see no flow along y.
TEST(StructureHydrodynamics, DragInAUniformCurrentIsTheClosedForm) {
  std::vector<BeamNode> nodes(2);
  nodes[0].position = Vector3(0, -3, -15);
  nodes[1].position = Vector3(0, 5, -15);
  BeamElementSpec e;
  e.node_a = 0;
  e.node_b = 1;
  e.section = tubular_section(2.1e11, 8.08e10, 7850.0, 0.8, 0.02);
  e.section_axis_2 = Vector3::UnitX();
  const BeamStructure s(nodes, {e});
  const double Cd = 1.05, D = 0.8, L = 8.0, U = 1.3;
  const StructureHydrodynamics h(s, {{0, coefficients(D, 1.0, Cd, 0.5, 0.4)}});
  SeaState sea = still_water();
  sea.current = Current::uniform(U, 0.0);
  const Eigen::VectorXd q = s.reference_coordinates(), zero = Eigen::VectorXd::Zero(s.coordinates());
  const Eigen::VectorXd f = h.nodal_forces(s, sea, 0.0, q, zero, zero);
  const double drag = 0.5 * sea.rho() * Cd * D * L * U * U;  // N, the element's
  const double buoyancy = sea.rho() * sea.g() * pi * D * D / 4.0 * L;
  for (int node = 0; node < 2; ++node) {
    EXPECT_NEAR(f[6 * node], 0.5 * drag, 1e-9 * drag) << "node " << node;
    EXPECT_NEAR(f[6 * node + 1], 0.0, 1e-9 * drag);
    EXPECT_NEAR(f[6 * node + 2], 0.5 * buoyancy, 1e-9 * buoyancy);
  }
}

TEST(StructureHydrodynamics, RefusesAnUnknownElementOrNoDiameter) {
  const BeamStructure s = three_elements(BeamMassModel::lumped);
  EXPECT_THROW(StructureHydrodynamics(s, {{3, coefficients(1.0, 1.0, 1.0, 0.0, 0.0)}}), std::invalid_argument);
  EXPECT_THROW(StructureHydrodynamics(s, {{0, coefficients(0.0, 1.0, 1.0, 0.0, 0.0)}}), std::invalid_argument);
}

}  // namespace
}  // namespace floatdyn
