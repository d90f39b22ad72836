// A flexible structure clamped to the platform (issue 13; src/system/structure_assembly.hpp, the model file's
// `structure`): the coupled Jacobian against central differences; the OC4 tower made stiff (E, G x 1e3) against
// the rigid deck's rigid-body periods; a cantilever tower with a tip mass on a held platform against the
// closed-form frequency equation; all four integrators on the flexible-tower deck; bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Eigenvalues>

#include "src/system/model_builder.hpp"
#include "src/system/decay_study.hpp"
#include "src/system/model_check.hpp"
#include "src/io/hdf5_file.hpp"
#include "src/system/simulation.hpp"
#include "src/system/structure_outputs.hpp"
#include "tests/support/coupled_jacobian.hpp"
#include "tests/support/input_files.hpp"
#include "tests/support/validation_deck.hpp"

namespace floatdyn {
namespace {

const std::string tower_deck = "oc4-semi-tower.yaml";

// J = c_q dR/dq + c_v dR/dv + c_a dR/da of the OC4 deck with the flexible tower (damped, RNA on an offset), dynamic
// lines (so the structure's coordinates sit between the lines' and nothing else) and a regular wave, at a pitched,
// heeled and deformed state with velocities and accelerations: every block, the clamp's couplings included.
// `more` are further --set assignments, `what` names the case.
void expect_tower_jacobian_matches(const std::string& mass, const std::vector<std::string>& more = {},
                                   const std::string& what = "") {
  std::vector<std::string> sets{"mooring.model=dynamic", "mooring.lines[0].elements=4", "mooring.lines[1].elements=4",
                                "mooring.lines[2].elements=4", "environment.waves.type=regular",
                                "environment.waves.height=4", "environment.waves.period=9", "structure.mass=" + mass,
                                "structure.damping.alpha=0.05", "structure.point_masses[0].offset=[-0.405,0.3,1.966]"};
  sets.insert(sets.end(), more.begin(), more.end());
  BuiltModel m = build_model(validation_deck(tower_deck, sets));
  CoupledSystem& p = *m.system;
  ASSERT_TRUE(p.structure().present());
  Vector6 body;
  body << 1.2, -0.5, 0.2, 0.03, 0.05, -0.02;
  Eigen::VectorXd q = p.initial_state(body);
  const Eigen::Index n = q.size();
  Eigen::VectorXd v = 0.05 * Eigen::VectorXd::Random(n), a = 0.03 * Eigen::VectorXd::Random(n);
  for (Index i : p.structure().coordinates())
    q[i] += (p.structure().is_rotation(static_cast<int>(i)) ? 0.004 : 0.05) * std::sin(0.9 * static_cast<double>(i));
  v.head<6>() << 0.3, 0.1, -0.2, 0.02, -0.03, 0.01;
  testing::JacobianCheck check;
  check.step_a = 1e-2;  // R is affine in a: a large step, small rounding next to the large elastic rows
  check.what = "flexible tower, " + mass + " mass" + (what.empty() ? "" : ", " + what);
  testing::expect_coupled_jacobian_matches(p, 12.0, q, v, a, check);
}

TEST(StructureCoupled, CoupledJacobianMatchesFiniteDifferencesLumpedMass) { expect_tower_jacobian_matches("lumped"); }

TEST(StructureCoupled, CoupledJacobianMatchesFiniteDifferencesConsistentMass) {
  expect_tower_jacobian_matches("consistent");
}

// A tower a thousand times stiffer moves with the platform as the rigid deck's tower and RNA do (the same mass and
// centre of gravity, docs of the deck): `check`'s coupled rigid-body periods (the structure following statically,
// linearisation.hpp) and the first six modes of the platform with the structure (structure_modes.hpp) against the
// rigid deck's coupled periods. `stiff` are the --set assignments of E and G x 1e3.
void expect_a_stiff_tower_keeps_the_rigid_body_periods(const std::string& rigid_deck, const std::string& flexible_deck,
                                                       const std::vector<std::string>& stiff_moduli) {
  const ModelCheck rigid = check_model(validation_deck(rigid_deck));
  const ModelCheck stiff = check_model(validation_deck(flexible_deck, stiff_moduli));
  ASSERT_EQ(stiff.coupled_modes.size(), 6u);
  ASSERT_GE(stiff.structure_modes.size(), 6u);
  std::vector<double> rigid_frequencies;
  for (int i = 0; i < 6; ++i) {
    const double T = stiff.coupled_modes[static_cast<size_t>(i)].period, T0 = rigid.coupled_modes[static_cast<size_t>(i)].period;
    std::printf("[ structure ] %s, stiff tower %-5s %.4f s, rigid deck %.4f s (%+.2e)\n", flexible_deck.c_str(),
                CoupledSystem::coordinate_label(rigid.coupled_modes[static_cast<size_t>(i)].dominant_dof), T, T0, T / T0 - 1.0);
    EXPECT_EQ(stiff.coupled_modes[static_cast<size_t>(i)].dominant_dof, rigid.coupled_modes[static_cast<size_t>(i)].dominant_dof);
    EXPECT_LT(std::abs(T / T0 - 1.0), 5e-3);  // measured: at most 1e-4 on OC4, 3.8e-4 on the tank model (roll, pitch)
    rigid_frequencies.push_back(1.0 / T0);
  }
  std::sort(rigid_frequencies.begin(), rigid_frequencies.end());
  for (int i = 0; i < 6; ++i) {
    const double f = stiff.structure_modes[static_cast<size_t>(i)].frequency;
    std::printf("[ structure ] %s, coupled mode %d with the stiff tower %.6f Hz, rigid deck %.6f Hz (%+.2e)\n",
                flexible_deck.c_str(), i, f, rigid_frequencies[static_cast<size_t>(i)],
                f / rigid_frequencies[static_cast<size_t>(i)] - 1.0);
    EXPECT_LT(std::abs(f / rigid_frequencies[static_cast<size_t>(i)] - 1.0), 5e-3);
  }
  // The stiff tower's own first mode is far above the rigid-body modes.
  ASSERT_GE(stiff.structure_modes.size(), 7u);
  EXPECT_GT(stiff.structure_modes[6].frequency, 10.0);
}

TEST(StructureCoupled, AStiffTowerLeavesTheRigidBodyPeriodsUnchanged) {
  expect_a_stiff_tower_keeps_the_rigid_body_periods("oc4-semi.yaml", tower_deck,
                                                    {"structure.sections[0].E=2.1e14", "structure.sections[0].G=8.08e13"});
}

// The same on the tank model (mirai-1to50-tower.yaml, the Froude-scaled tower the paper's CAsT has as 11 beams): its
// tower tube and RNA are the rigid deck's tower and RNA masses, so made stiff they give the rigid deck's periods.
TEST(StructureCoupled, AStiffTankTowerLeavesTheTankModelsRigidBodyPeriodsUnchanged) {
  expect_a_stiff_tower_keeps_the_rigid_body_periods("mirai-1to50.yaml", "mirai-1to50-tower.yaml",
                                                    {"structure.sections[0].E=4.2e12", "structure.sections[0].G=1.616e12"});
}

// The flexible NREL 5 MW tower on the OC4 deck: its first coupled fore-aft mode (the tower top moving along x,
// downwind) against the published coupled value, 0.41 Hz in the OC4 Phase II code comparison (Robertson et al.
// 2014, OMAE2014-24040, Fig. 3; as read in OpenFAST issue #1594, where the OC4 model test's 0.35 Hz, OTC 23470,
// is put down to the model's scaling), within the 5 %. The side-side mode is printed beside it.
TEST(StructureCoupled, FlexibleTowersFirstForeAftModeIsThePublishedCoupledValue) {
  const ModelCheck check = check_model(validation_deck(tower_deck));
  const StructureMode* fore_aft = nullptr;
  const StructureMode* side_side = nullptr;
  for (const StructureMode& m : check.structure_modes) {
    if (!fore_aft && m.dominant == "structure.tower_top.x") fore_aft = &m;
    if (!side_side && m.dominant == "structure.tower_top.y") side_side = &m;
  }
  ASSERT_NE(fore_aft, nullptr);
  ASSERT_NE(side_side, nullptr);
  const double published = 0.41;  // Hz
  std::printf("[ structure ] first tower fore-aft mode %.4f Hz (OC4 Phase II 0.41 Hz: %+.1f %%), side-side %.4f Hz\n",
              fore_aft->frequency, 100.0 * (fore_aft->frequency / published - 1.0), side_side->frequency);
  EXPECT_LT(std::abs(fore_aft->frequency / published - 1.0), 0.05);
  EXPECT_GT(fore_aft->frequency, 0.3);  // far above the rigid-body modes (below 0.06 Hz)
}

// The same in the time domain: a pitch free decay (2 degrees, 130 s, Newmark dt 0.05 s) of the stiff-tower deck and
// of the rigid deck, their periods from the decay record (src/analysis/decay_analysis.hpp).
TEST(StructureCoupled, AStiffTowerLeavesThePitchDecayPeriodUnchanged) {
  const DecayRequest pitch{4, 2.0 * std::numbers::pi / 180.0, 130.0};
  std::vector<DecayResult> rigid, stiff;
  rigid = run_decays(validation_deck("oc4-semi.yaml"), {pitch}, 1);
  stiff = run_decays(validation_deck(tower_deck, {"structure.sections[0].E=2.1e14", "structure.sections[0].G=8.08e13"}),
                     {pitch}, 1);
  const double T = stiff[0].analysis.period, T0 = rigid[0].analysis.period;
  std::printf("[ structure ] pitch decay: stiff tower %.4f s, rigid deck %.4f s (%+.2e)\n", T, T0, T / T0 - 1.0);
  EXPECT_GT(T0, 20.0);
  EXPECT_LT(std::abs(T / T0 - 1.0), 5e-3);  // measured -9.3e-5
}

// The structure's two lowest frequencies (Hz) on a held platform: K phi = w^2 M phi on the structure's coordinates
// (the platform's six removed: a clamp to a fixed body) at the undeformed state.
std::pair<double, double> held_platform_frequencies(CoupledSystem& p) {
  const Eigen::VectorXd q = p.initial_state(Vector6::Zero());
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(q.size());
  const auto matrix = [&](double c_q, double c_a) {
    SparseMatrix J = p.pattern().make_matrix();
    EXPECT_EQ(p.jacobian(0.0, q, zero, zero, c_q, 0.0, c_a, J), Status::ok) << p.last_error();
    return Eigen::MatrixXd(J);
  };
  const std::vector<Index> s = p.structure().coordinates();
  const auto n = static_cast<Eigen::Index>(s.size());
  const Eigen::MatrixXd K_full = matrix(1.0, 0.0), M_full = matrix(0.0, 1.0);
  Eigen::MatrixXd K(n, n), Mm(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) {
      K(i, j) = K_full(s[static_cast<size_t>(i)], s[static_cast<size_t>(j)]);
      Mm(i, j) = M_full(s[static_cast<size_t>(i)], s[static_cast<size_t>(j)]);
    }
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(0.5 * (K + K.transpose()),
                                                                          0.5 * (Mm + Mm.transpose()));
  EXPECT_EQ(solver.info(), Eigen::Success);
  const auto hz = [&](int k) { return std::sqrt(solver.eigenvalues()[k]) / (2.0 * std::numbers::pi); };
  return {hz(0), hz(1)};
}

// Root beta L of the clamped-free beam with a tip mass M (no rotary inertia), mu = M / (m L) (Blevins, Formulas for
// Natural Frequency and Mode Shape, Table 8-8): 1 + cos b cosh b + mu b (cos b sinh b - sin b cosh b) = 0, by
// bisection on (0, 1.8751] (the first root, mu >= 0).
double tip_mass_root(double mu) {
  const auto f = [mu](double b) {
    return 1.0 + std::cos(b) * std::cosh(b) + mu * b * (std::cos(b) * std::sinh(b) - std::sin(b) * std::cosh(b));
  };
  double lo = 1e-3, hi = 1.8751;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (f(lo) * f(mid) <= 0.0 ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

// A uniform slender tube (D 2 m, t 0.02 m, L 77.6 m, as the OC4 tower's length) clamped to the platform with the
// RNA's 350 t at the tip node (no offset, no rotary inertia), the platform held (its six coordinates removed from
// K phi = w^2 M phi at the undeformed state: a clamp to a fixed body): the first bending frequency against the
// Euler-Bernoulli tip-mass equation, omega = (beta L)^2 sqrt(EI / (m L^4)).
TEST(StructureCoupled, CantileverWithATipMassOnAHeldPlatformMatchesTheFrequencyEquation) {
  const double E = 2.1e11, rho = 8500.0, D = 2.0, t = 0.02, L = 77.6, M = 350000.0;
  const int divisions = 20;
  BuiltModel m = build_model(validation_deck(
      tower_deck, {"structure.sections[0].D=" + std::to_string(D), "structure.sections[0].t=" + std::to_string(t),
                   "structure.elements[0].divisions=" + std::to_string(divisions), "structure.damping.beta=0",
                   "structure.point_masses[0].offset=[0,0,0]", "structure.point_masses[0].inertia=[0,0,0]"}),
      SeaCondition::still_water);
  const auto [f1, f2] = held_platform_frequencies(*m.system);
  const double d = D - 2.0 * t;
  const double area = std::numbers::pi * (D * D - d * d) / 4.0, inertia = std::numbers::pi * (std::pow(D, 4) - std::pow(d, 4)) / 64.0;
  const double mass_per_length = rho * area;
  const double b = tip_mass_root(M / (mass_per_length * L));
  const double expected = b * b * std::sqrt(E * inertia / (mass_per_length * std::pow(L, 4))) / (2.0 * std::numbers::pi);
  std::printf("[ structure ] cantilever with a tip mass (mu %.3f, beta L %.5f): %.6f and %.6f Hz, closed form %.6f Hz "
              "(%+.2e)\n", M / (mass_per_length * L), b, f1, f2, expected, f1 / expected - 1.0);
  EXPECT_LT(std::abs(f1 / expected - 1.0), 5e-3);  // measured -3.7e-4
  EXPECT_LT(std::abs(f2 / f1 - 1.0), 1e-6);  // the two bending directions of a round tube (measured 5e-9)
}

// The tower deck's structure made a horizontal fin below the keel (issue 13, submerged elements,
// structure_hydrodynamics.hpp): a uniform tube (D 1 m, t 0.02 m) from (0, 0, -21) to (0, 30, -21), clamped at its
// root, in 20 elements with the coefficients Ca and Cd (axial CaAx 0.2, CdAx 0.1), a 1 t mass at its tip (no
// offset, no rotary inertia), no structural damping.
// The tower deck's structure made one hydrodynamic tube (D m, wall 0.02 m, `divisions` elements, Ca, Cd, CaAx 0.2,
// CdAx 0.1, undamped) between `nodes` (the model file's list: tower_base, clamped, and tower_top), with 1 t at
// tower_top in place of the RNA.
std::vector<std::string> hydrodynamic_tube(const std::string& nodes, double D, int divisions, double Ca, double Cd) {
  return {"structure.nodes=" + nodes, "structure.sections[0].D=" + std::to_string(D), "structure.sections[0].t=0.02",
          "structure.elements[0].divisions=" + std::to_string(divisions),
          "structure.elements[0].Ca=" + std::to_string(Ca), "structure.elements[0].Cd=" + std::to_string(Cd),
          "structure.elements[0].CaAx=0.2", "structure.elements[0].CdAx=0.1", "structure.damping.beta=0",
          "structure.point_masses[0].offset=[0,0,0]", "structure.point_masses[0].inertia=[0,0,0]",
          "structure.point_masses[0].mass=1000"};
}

std::vector<std::string> submerged_fin(double Ca, double Cd) {
  return hydrodynamic_tube("[{name: tower_base, position: [0, 0, -21]}, {name: tower_top, position: [0, 30, -21]}]",
                           1.0, 20, Ca, Cd);
}

// A model's structure at its still-water equilibrium: the state, the structure's own coordinates and its outputs.
struct StructureAtRest {
  BuiltModel model;
  Eigen::VectorXd q, qs;
  StructureOutput out;
};

StructureAtRest structure_at_rest(const std::vector<std::string>& sets) {
  StructureAtRest r{build_model(validation_deck(tower_deck, sets), SeaCondition::still_water), {}, {}, {}};
  r.q = r.model.system->solve_equilibrium(Vector6::Zero());
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(r.q.size());
  r.out = structure_output(*r.model.system, 0.0, r.q, zero, zero);
  Eigen::VectorXd vs, as;
  r.model.system->structure().structure_state(r.q, zero, zero, r.qs, vs, as);
  return r;
}

// The fin's first bending frequency on a held platform against the Euler-Bernoulli tip-mass equation with the mass
// per length m + Ca rho pi D^2 / 4 (the added mass moves with the tube across its axis; the tip mass has none):
// Ca = 1 lowers the frequency by a third here (the water's 805 kg/m on the tube's 523), Ca = 0 leaves the tube's
// own; both bending directions alike.
TEST(StructureCoupled, ASubmergedCantileversFrequencyFallsByItsAddedMass) {
  const double E = 2.1e11, rho = 8500.0, D = 1.0, t = 0.02, L = 30.0, M = 1000.0;
  const double d = D - 2.0 * t;
  const double inertia = std::numbers::pi * (std::pow(D, 4) - std::pow(d, 4)) / 64.0;
  const double tube_mass = rho * std::numbers::pi * (D * D - d * d) / 4.0;  // kg/m
  double in_air = 0.0;
  for (const double Ca : {0.0, 1.0}) {
    BuiltModel m = build_model(validation_deck(tower_deck, submerged_fin(Ca, 1.0)), SeaCondition::still_water);
    const auto [f1, f2] = held_platform_frequencies(*m.system);
    const double water = validation_deck("oc4-semi.yaml").environment.rho;
    const double mass_per_length = tube_mass + Ca * water * std::numbers::pi * D * D / 4.0;
    const double b = tip_mass_root(M / (mass_per_length * L));
    const double expected = b * b * std::sqrt(E * inertia / (mass_per_length * std::pow(L, 4))) / (2.0 * std::numbers::pi);
    std::printf("[ structure ] submerged fin, Ca %.0f: %.6f and %.6f Hz, closed form %.6f Hz (%+.2e)\n", Ca, f1, f2,
                expected, f1 / expected - 1.0);
    EXPECT_LT(std::abs(f1 / expected - 1.0), 5e-3);
    EXPECT_LT(std::abs(f2 / f1 - 1.0), 1e-4);  // the horizontal and the vertical bending
    if (Ca == 0.0) in_air = f1;
    else EXPECT_LT(f1, 0.8 * in_air);  // the added mass lowers it
  }
}

// The coupled Jacobian with the fin in a regular wave (dynamic lines, a deformed moving state), every block: the
// submerged elements' Morison partials in the free nodes' rows and, through the clamp, in the platform's.
TEST(StructureCoupled, CoupledJacobianWithASubmergedFinMatchesFiniteDifferences) {
  expect_tower_jacobian_matches("lumped", submerged_fin(1.0, 1.2), "submerged fin");
  expect_tower_jacobian_matches("consistent", submerged_fin(0.8, 0.9), "submerged fin");
}

// The fin at its still-water equilibrium: the platform carries the structure's weight less its buoyancy (here a
// net uplift), and their
// moments about the clamp point (each element's buoyancy rho g pi D^2 / 4 L, half on each node, at the deflected
// nodes), as the clamp load written to the file (structure_output) says.
TEST(StructureCoupled, ASubmergedFinsClampCarriesItsWeightLessItsBuoyancy) {
  const StructureAtRest rest = structure_at_rest(submerged_fin(1.0, 1.0));
  const Eigen::VectorXd &q = rest.q, &qs = rest.qs;
  const StructureOutput& out = rest.out;
  const StructureAssembly& s = rest.model.system->structure();
  const double g = 9.80665, rho = validation_deck("oc4-semi.yaml").environment.rho, L = 30.0 / 20.0;
  const double half_buoyancy = 0.5 * rho * g * std::numbers::pi / 4.0 * L;  // N, per node of each element (D 1 m)
  const Vector3 x_c = qs.segment<3>(6 * s.clamp_node());
  Vector3 force = Vector3::Zero(), moment = Vector3::Zero();
  for (int i = 0; i < s.structure().nodes(); ++i) {
    const bool end = s.node_name(i) == "tower_base" || s.node_name(i) == "tower_top";
    const Vector3 load(0.0, 0.0, s.structure().node_mass(i) * g - (end ? 1.0 : 2.0) * half_buoyancy);
    force += load;
    moment += (qs.segment<3>(6 * i) - x_c).cross(load);
  }
  const Matrix3 R = rotation_matrix<double>(Vector3(q.segment<3>(3)));
  const Vector3 F = R * out.clamp_load.head<3>(), Mc = R * out.clamp_load.tail<3>();
  std::printf("[ structure ] submerged fin at rest: clamp force %.1f N (weight less buoyancy %.1f N), moment %.1f N m "
              "(%.1f N m)\n", F.z(), force.z(), Mc.x(), moment.x());
  EXPECT_LT(force.z(), -5e4);  // the tube (523 kg/m of steel, 805 kg/m of water displaced) floats: the clamp holds it down
  EXPECT_LT((F - force).norm(), 1e-6 * force.norm());
  EXPECT_LT((Mc - moment).norm(), 1e-6 * moment.norm());
  // `check` reports the submerged elements and their displaced volume, pi D^2 / 4 x 30 m.
  const ModelCheck check = check_model(validation_deck(tower_deck, submerged_fin(1.0, 1.0)));
  EXPECT_EQ(check.structure_submerged_elements, 20);
  EXPECT_NEAR(check.structure_displaced_volume, std::numbers::pi / 4.0 * 30.0, 1e-12 * 30.0);
}

// A vertical leg through the surface instead of the tower (issue 13: surface-piercing structure elements): a tube D 2 m
// from the clamp at z = 10 m down to z = -10 m in 8 elements, every one cut at the instantaneous surface
// (surface_piercing_element.hpp), with a 1 t mass at its foot.
std::vector<std::string> piercing_leg(double Ca, double Cd) {
  return hydrodynamic_tube("[{name: tower_base, position: [0, 0, 10]}, {name: tower_top, position: [0, 0, -10]}]",
                           2.0, 8, Ca, Cd);
}

TEST(StructureCoupled, CoupledJacobianWithASurfacePiercingLegMatchesFiniteDifferences) {
  expect_tower_jacobian_matches("lumped", piercing_leg(1.0, 1.2), "surface-piercing leg");
}

// The leg at its still-water equilibrium: the platform carries the structure's weight less the buoyancy of the leg's
// wetted part, rho g pi D^2 / 4 times the depth of its foot (the surface cuts it between two nodes), with no moment
// (the leg is on the axis), as the clamp load says; `check` counts its 8 elements as surface-piercing and their
// still-water displaced volume, pi D^2 / 4 x 10 m.
TEST(StructureCoupled, ASurfacePiercingLegsClampCarriesItsWeightLessItsWettedBuoyancy) {
  const StructureAtRest rest = structure_at_rest(piercing_leg(1.0, 1.0));
  const Eigen::VectorXd &q = rest.q, &qs = rest.qs;
  const StructureOutput& out = rest.out;
  const StructureAssembly& s = rest.model.system->structure();
  const double g = 9.80665, rho = validation_deck("oc4-semi.yaml").environment.rho;
  double weight = 0.0, foot = 0.0, buoyancy = 0.0;
  for (int i = 0; i < s.structure().nodes(); ++i) {
    weight += s.structure().node_mass(i) * g;
    foot = std::min(foot, qs[6 * i + 2]);
  }
  // Each element's wetted fraction of its chord below z = 0 times its volume at the reference length 2.5 m (the
  // volumes are taken at the reference length, as the lines' are: the leg's axial strain, ~2e-6, is left out).
  for (int e = 0; e < s.structure().elements(); ++e) {
    const BeamElementSpec& spec = s.structure().element_spec(e);
    const double za = qs[6 * spec.node_a + 2], zb = qs[6 * spec.node_b + 2];
    const double below = std::clamp(-std::min(za, zb) / std::abs(za - zb), 0.0, 1.0);
    buoyancy += rho * g * std::numbers::pi * 2.5 * below;  // D 2 m: pi D^2 / 4 = pi m^2
  }
  const Matrix3 R = rotation_matrix<double>(Vector3(q.segment<3>(3)));
  const Vector3 F = R * out.clamp_load.head<3>(), M = R * out.clamp_load.tail<3>();
  std::printf("[ structure ] surface-piercing leg at rest: foot z %.4f m, clamp force %.1f N (weight less buoyancy "
              "%.1f N)\n", foot, F.z(), weight - buoyancy);
  EXPECT_LT(foot, -8.0);  // the platform, without its tower and RNA, floats higher
  EXPECT_NEAR(buoyancy, rho * g * std::numbers::pi * (-foot), 1e-5 * buoyancy);
  EXPECT_NEAR(F.z(), weight - buoyancy, 1e-6 * buoyancy);
  EXPECT_LT(F.head<2>().norm() + M.norm() / 10.0, 1e-6 * buoyancy);
  const ModelCheck check = check_model(validation_deck(tower_deck, piercing_leg(1.0, 1.0)));
  EXPECT_EQ(check.structure_submerged_elements, 8);
  EXPECT_EQ(check.structure_piercing_elements, 8);
  EXPECT_NEAR(check.structure_displaced_volume, std::numbers::pi * 10.0, 1e-12 * 10.0);
}

// A platform formed by beams (validation/cases/floating-column.yaml): a column of ten surface-piercing elements
// clamped to a 1 t hub, no rigid member. Without axial added mass or drag its heave is a free-floating cylinder's,
// T = 2 pi sqrt(d / g) with the draft d = m / (rho pi D^2 / 4) of the whole mass m, the same in `check`'s heave mode
// and in a heave decay, undamped; a pitch decay swings at `check`'s coupled pitch mode (the linearisation of the
// same model: a consistency check of the time domain).
TEST(StructureCoupled, APlatformFormedByAColumnOfBeamsHeavesAtTheClosedForm) {
  const ModelDescription deck = validation_deck("floating-column.yaml", {"structure.elements[0].Cd=0"});
  const ModelCheck c = check_model(deck);
  const double m = c.mass + c.structure_mass, area = std::numbers::pi * 100.0 / 4.0;  // kg, m^2 (D 10 m)
  const double draft = m / (deck.environment.rho * area), g = deck.environment.g;
  const double expected = 2.0 * std::numbers::pi * std::sqrt(draft / g);
  EXPECT_EQ(c.structure_piercing_elements, 10);
  // 1e-4: the elements' volumes are taken at their reference length, and the ballast stretches the column by up to
  // F / EA ~ 8e-5 (1.1e-5 observed in the period).
  EXPECT_NEAR(c.coupled_modes[2].period, expected, 1e-4 * expected);
  const std::vector<DecayResult> heave = run_decays(deck, {{2, 0.5, 6.0 * expected}}, 1);
  const std::vector<DecayResult> pitch = run_decays(deck, {{4, 0.5 * std::numbers::pi / 180.0, 60.0}}, 1);
  std::printf("[ structure ] floating column: draft %.4f m, heave %.4f s (closed form %.4f s, check %.4f s), damping "
              "%.2e; pitch decay %.4f s, check's mode %.4f s\n", draft, heave[0].analysis.period, expected,
              c.coupled_modes[2].period, heave[0].analysis.damping_ratio, pitch[0].analysis.period,
              c.coupled_modes[4].period);
  EXPECT_NEAR(heave[0].analysis.period, expected, 2e-3 * expected);
  EXPECT_LT(std::abs(heave[0].analysis.damping_ratio), 1e-4);
  EXPECT_NEAR(pitch[0].analysis.period, c.coupled_modes[4].period, 1e-2 * c.coupled_modes[4].period);
}

// The tower deck with its base joined to the platform by a 6-DOF spring instead of the clamp (issue 13: the paper's
// spring elements): the clamp holds a node `platform_top` at the tower base's position, and the spring joins it to
// `tower_base`. `stiffness` and `damping` as the model file gives them.
std::vector<std::string> base_spring(const std::string& stiffness, const std::string& damping) {
  return {"structure.nodes=[{name: platform_top, position: [0, 0, 10]}, {name: tower_base, position: [0, 0, 10]}, "
          "{name: tower_top, position: [0, 0, 87.6]}]",
          "structure.clamp.node=platform_top",
          "structure.springs=[{name: base_joint, nodes: [platform_top, tower_base], stiffness: " + stiffness +
              ", damping: " + damping + "}]"};
}

std::vector<std::string> joined(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// The coupled Jacobian with the base spring (a full symmetric K with couplings, and a damper), every block: the
// spring's rows on the clamped node go onto the body's rows as the elements' do.
TEST(StructureCoupled, CoupledJacobianWithABaseSpringMatchesFiniteDifferences) {
  const std::string K = "[[4e9, 0, 0, 0, 1e8, 0], [0, 4e9, 0, -1e8, 0, 0], [0, 0, 6e9, 0, 0, 0], "
                        "[0, -1e8, 0, 3e10, 0, 0], [1e8, 0, 0, 0, 3e10, 0], [0, 0, 0, 0, 0, 2e10]]";
  expect_tower_jacobian_matches("lumped", base_spring(K, "[1e7, 1e7, 2e7, 3e8, 3e8, 1e8]"), "on a base spring");
}

// A tower made rigid (E, G x 1e3) on a rotational base spring k (translations and twist held stiffly), the RNA's
// 350 t at the tip without offset or rotary inertia, the platform held: the rocking frequency is that of a rigid
// body on a spring, omega^2 = k / I_base with I_base = M L^2 + integral over the tower of (m(s) s^2 + rho I(s)) ds,
// the tapered tube's mass and rotary inertia per length integrated here by Simpson's rule (no gravity term: the
// stiffness is that of the undeformed state, as in the test above).
TEST(StructureCoupled, ARigidTowerOnABaseSpringRocksAtTheSpringFrequency) {
  const double k = 4.0e9, L = 77.6, M = 350000.0, rho = 8500.0;
  const int divisions = 40;
  BuiltModel m = build_model(
      validation_deck(tower_deck,
                      joined({"structure.sections[0].E=2.1e14", "structure.sections[0].G=8.08e13",
                              "structure.elements[0].divisions=" + std::to_string(divisions), "structure.damping.beta=0",
                              "structure.point_masses[0].offset=[0,0,0]", "structure.point_masses[0].inertia=[0,0,0]"},
                             base_spring("[1e13, 1e13, 1e13, " + std::to_string(k) + ", " + std::to_string(k) + ", 1e13]",
                                         "[0, 0, 0, 0, 0, 0]"))),
      SeaCondition::still_water);
  const auto [f1, f2] = held_platform_frequencies(*m.system);
  // The deck's tube: D 6.5 -> 3.87 m, t 0.027 -> 0.019 m, linear from the base (s = 0) to the top (s = L).
  const auto per_length = [&](double x) {
    const double D = 6.5 + (3.87 - 6.5) * x / L, t = 0.027 + (0.019 - 0.027) * x / L, d = D - 2.0 * t;
    const double area = std::numbers::pi * (D * D - d * d) / 4.0;
    const double second_moment = std::numbers::pi * (std::pow(D, 4) - std::pow(d, 4)) / 64.0;
    return rho * area * x * x + rho * second_moment;
  };
  const int panels = 2000;
  double integral = per_length(0.0) + per_length(L);
  for (int i = 1; i < panels; ++i) integral += (i % 2 ? 4.0 : 2.0) * per_length(L * i / panels);
  integral *= L / (3.0 * panels);
  const double expected = std::sqrt(k / (M * L * L + integral)) / (2.0 * std::numbers::pi);
  std::printf("[ structure ] rigid tower on a base spring: %.6f and %.6f Hz, closed form %.6f Hz (%+.2e)\n", f1, f2,
              expected, f1 / expected - 1.0);
  // Measured -1.7e-4: the tower's own bending, (f / f_bending)^2 with its tip-mass mode near 13 Hz at E x 1e3.
  EXPECT_LT(std::abs(f1 / expected - 1.0), 5e-3);
  // The spring and the tube are the same about x and y. Measured 2.1e-6: the rounding of the smallest eigenvalues of
  // a K whose axial entries reach 5e13 N/m, eps lambda_max / lambda_1 ~ 1e-6 (5e-9 with the real tower above).
  EXPECT_LT(std::abs(f2 / f1 - 1.0), 2e-5);
}

// The flexible-tower deck from a 2-degree pitch offset (the tower settled on the held platform first), 6 s: Newmark
// and HHT (alpha -0.1) at dt 0.05 s, IDA, CVODE and ESDIRK (rtol 1e-6) against Newmark at dt 0.0125 s in pitch.
TEST(StructureCoupled, EveryIntegratorRunsTheFlexibleTowerDeck) {
  const auto run = [](const std::string& integrator, double dt) {
    RunOptions options;
    options.keep_series = true;
    return run_simulation(validation_deck(tower_deck, {"simulation.integrator=" + integrator,
                                                       "simulation.dt=" + std::to_string(dt), "simulation.duration=6",
                                                       "simulation.output_dt=0.25",
                                                       "simulation.initial.offset=[0,0,0,0,2,0]"}),
                          options);
  };
  const RunSummary reference = run("newmark", 0.0125);
  for (const std::string integrator : {"newmark", "hht", "ida", "cvode", "esdirk"}) {
    const RunSummary r = run(integrator, integrator == "newmark" || integrator == "hht" ? 0.05 : 0.0);
    ASSERT_EQ(r.series.position.size(), reference.series.position.size());
    double worst = 0.0, amplitude = 0.0;
    for (size_t k = 0; k < r.series.position.size(); ++k) {
      worst = std::max(worst, std::abs(r.series.position[k][4] - reference.series.position[k][4]));
      amplitude = std::max(amplitude, std::abs(reference.series.position[k][4]));
    }
    std::printf("[ structure ] %-7s pitch within %.2e of its amplitude %.4f rad; steps %ld, Jacobians %ld, "
                "residuals %ld\n", integrator.c_str(), worst / amplitude, amplitude, r.statistics.steps,
                r.statistics.jacobian_evaluations, r.statistics.residual_evaluations);
    EXPECT_GT(amplitude, 0.03);
    EXPECT_LT(worst / amplitude, 5e-4) << integrator;  // measured 5.9e-5, 7.4e-5, 3.9e-6, 3.9e-6
  }
}

// A 1 s run of the tower deck with sets (output every 0.5 s: three rows) into a temporary file; returns its path.
std::string run_tower_deck_for_a_second(const std::vector<std::string>& sets, const std::string& file) {
  const std::string path = (std::filesystem::temp_directory_path() / file).string();
  RunOptions options;
  options.output_path = path;
  std::vector<std::string> run_sets = sets;
  for (const char* set : {"simulation.duration=1", "simulation.output_dt=0.5"}) run_sets.push_back(set);
  run_simulation(validation_deck(tower_deck, run_sets), options);
  return path;
}

// The tower deck with the detailed RNA's centre of gravity off the tower axis, at its still-water equilibrium q (at
// rest), its structure outputs there and the structure's coordinates qs (the clamped node's from the body's).
struct TowerAtRest {
  std::vector<std::string> sets = {"structure.point_masses[0].offset=[-0.405,0,1.966]"};
  BuiltModel model = build_model(validation_deck(tower_deck, sets), SeaCondition::still_water);
  Eigen::VectorXd q = model.system->solve_equilibrium(Vector6::Zero());
  StructureOutput out = structure_output(*model.system, 0.0, q, zero(), zero());
  Eigen::VectorXd qs = structure_coordinates();

  const CoupledSystem& system() const { return *model.system; }
  Eigen::VectorXd zero() const { return Eigen::VectorXd::Zero(q.size()); }
  Eigen::VectorXd structure_coordinates() const {
    Eigen::VectorXd qs_, vs, as;
    model.system->structure().structure_state(q, zero(), zero(), qs_, vs, as);
    return qs_;
  }
};

// The tower-base loads (structure_output) at the still-water equilibrium with the detailed RNA's centre of gravity
// off the tower axis, against the tower's free-body balance: the platform carries the structure's weight,
// F = W e_z, and the moment of every mass's weight about the clamp point, M = sum (x_i - x_c) x m_i g e_z (node
// masses at the nodes' positions, the RNA at x_top + R_top d); and a run writes them with their units.
TEST(StructureCoupled, TowerBaseLoadsBalanceTheStructuresWeightAndARunWritesThem) {
  const TowerAtRest rest;
  const std::vector<std::string>& sets = rest.sets;
  const StructureOutput& out = rest.out;
  const StructureAssembly& s = rest.system().structure();
  const Eigen::VectorXd& q = rest.q;
  const Eigen::VectorXd& qs = rest.qs;
  const double g = 9.80665, rna = 350000.0;
  const Vector3 x_c = qs.segment<3>(6 * s.clamp_node());
  double weight = 0.0;
  Vector3 moment = Vector3::Zero();
  for (int i = 0; i < s.structure().nodes(); ++i) {
    const bool top = s.node_name(i) == "tower_top";
    const double mass = s.structure().node_mass(i) - (top ? rna : 0.0);
    weight += mass * g;
    moment += (qs.segment<3>(6 * i) - x_c).cross(Vector3(0.0, 0.0, mass * g));
    if (top) {
      const Vector3 x_rna = qs.segment<3>(6 * i) + s.structure().node_rotation(i, qs) * Vector3(-0.405, 0.0, 1.966);
      weight += rna * g;
      moment += (x_rna - x_c).cross(Vector3(0.0, 0.0, rna * g));
    }
  }
  const Matrix3 R = rotation_matrix<double>(Vector3(q.segment<3>(3)));
  const Vector3 F = R * out.clamp_load.head<3>(), M = R * out.clamp_load.tail<3>();
  std::printf("[ structure ] tower base at equilibrium: axial %.6e N (weight %.6e N), fore-aft bending %.6e N m "
              "(balance %.6e N m), tower-top fore-aft deflection %.3e m\n", out.clamp_load[2], weight,
              out.clamp_load[4], moment.y(), out.deflection[3]);
  EXPECT_LT((F - Vector3(0.0, 0.0, weight)).norm(), 1e-9 * weight);
  EXPECT_LT((M - moment).norm(), 1e-9 * weight * 10.0);
  EXPECT_GT(std::abs(out.clamp_load[4]), 1e6);  // the RNA's offset bends the tower
  EXPECT_LT(out.deflection[3], 0.0);              // and its top leans towards the RNA's side (x < 0)

  const std::string path = run_tower_deck_for_a_second(sets, "floatdyn_structure_outputs.h5");
  std::vector<hsize_t> dims;
  const std::vector<double> load = read_dataset(path, "structure/clamp_load", &dims);
  ASSERT_EQ(dims.size(), 2u);
  EXPECT_EQ(dims[0], 3u);
  EXPECT_EQ(dims[1], 6u);
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(load[static_cast<size_t>(k)], out.clamp_load[k], 1e-6 * weight) << k;
  EXPECT_EQ(read_string_attribute(path, "structure/clamp_load", "units"), "N, N, N, N m, N m, N m");
  const std::vector<double> deflection = read_dataset(path, "structure/deflection", &dims);
  EXPECT_EQ(dims[1], static_cast<hsize_t>(3 * s.structure().nodes()));
  EXPECT_NEAR(deflection[3], out.deflection[3], 1e-9);
  EXPECT_EQ(read_string_attribute(path, "structure", "nodes").rfind("tower_base, tower_top, tower.1", 0), 0u);
  std::filesystem::remove(path);
}

// Every element's section forces (structure_output) at the still-water equilibrium with the RNA off the tower
// axis, against the free-body balance of the part of the tower beyond the element's midpoint: the force the
// upper side exerts on the lower, R_m [N, V2, V3], is that part's weight, -W_above e_z, and the moment about the
// midpoint, R_m [T, M2, M3], is the moment of those weights, sum (x_i - x_m) x (-m_i g e_z) (the RNA at
// x_top + R_top d); the tower is in compression, most at its base. A run writes them with their units.
TEST(StructureCoupled, SectionForcesBalanceTheWeightBeyondEachElement) {
  const TowerAtRest rest;
  const std::vector<std::string>& sets = rest.sets;
  const StructureOutput& out = rest.out;
  const StructureAssembly& s = rest.system().structure();
  const BeamStructure& tower = s.structure();
  const Eigen::VectorXd& qs = rest.qs;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(qs.size());
  const double g = 9.80665, rna = 350000.0;
  const Vector3 rna_offset(-0.405, 0.0, 1.966);
  ASSERT_EQ(out.section_forces.size(), static_cast<size_t>(6 * tower.elements()));
  double total_weight = 0.0, largest_error = 0.0, largest_moment_error = 0.0;
  for (int i = 0; i < tower.nodes(); ++i) total_weight += tower.node_mass(i) * g;
  for (int e = 0; e < tower.elements(); ++e) {
    const int a = tower.element_spec(e).node_a, b = tower.element_spec(e).node_b;
    // The side of node b: the nodes whose reference height is at or beyond b's, along a -> b.
    const double za = tower.node(a).position.z(), zb = tower.node(b).position.z();
    const Vector3 x_m = 0.5 * (qs.segment<3>(6 * a) + qs.segment<3>(6 * b));
    Vector3 force = Vector3::Zero(), moment = Vector3::Zero();  // of the weights on b's side, about x_m
    for (int i = 0; i < tower.nodes(); ++i) {
      const double zi = tower.node(i).position.z();
      if ((zi - 0.5 * (za + zb)) * (zb - za) <= 0.0) continue;
      const bool top = s.node_name(i) == "tower_top";
      const double mass = tower.node_mass(i) - (top ? rna : 0.0);
      const Vector3 w(0.0, 0.0, -mass * g);
      force += w;
      moment += (qs.segment<3>(6 * i) - x_m).cross(w);
      if (top) {
        const Vector3 w_rna(0.0, 0.0, -rna * g);
        force += w_rna;
        moment += (qs.segment<3>(6 * i) + tower.node_rotation(i, qs) * rna_offset - x_m).cross(w_rna);
      }
    }
    const BeamResultants r = tower.resultants(e, qs, zero);
    const Vector3 n(out.section_forces[static_cast<size_t>(6 * e)], out.section_forces[static_cast<size_t>(6 * e + 1)],
                    out.section_forces[static_cast<size_t>(6 * e + 2)]);
    const Vector3 mm(out.section_forces[static_cast<size_t>(6 * e + 3)],
                     out.section_forces[static_cast<size_t>(6 * e + 4)],
                     out.section_forces[static_cast<size_t>(6 * e + 5)]);
    // b's side is held by the cut: -R_m n + weights = 0 and -R_m m + their moment = 0.
    largest_error = std::max(largest_error, (r.frame * n - force).norm());
    largest_moment_error = std::max(largest_moment_error, (r.frame * mm - moment).norm());
    if ((zb - za) > 0.0) {
      EXPECT_LT(n[0], 0.0) << "element " << e << " is in compression";
    }
  }
  std::printf("[ structure ] section forces at equilibrium: largest force error %.2e N, moment error %.2e N m "
              "(structure weight %.6e N)\n", largest_error, largest_moment_error, total_weight);
  EXPECT_LT(largest_error, 1e-9 * total_weight);
  EXPECT_LT(largest_moment_error, 1e-9 * total_weight * 10.0);

  const std::string path = run_tower_deck_for_a_second(sets, "floatdyn_section_forces.h5");
  std::vector<hsize_t> dims;
  const std::vector<double> written = read_dataset(path, "structure/section_forces", &dims);
  ASSERT_EQ(dims.size(), 2u);
  EXPECT_EQ(dims[0], 3u);
  EXPECT_EQ(dims[1], static_cast<hsize_t>(6 * tower.elements()));
  for (size_t k = 0; k < out.section_forces.size(); ++k)
    EXPECT_NEAR(written[k], out.section_forces[k], 1e-6 * total_weight) << k;
  EXPECT_EQ(read_string_attribute(path, "structure/section_forces", "units"), "N, N, N, N m, N m, N m");
  EXPECT_EQ(read_string_attribute(path, "structure", "elements").rfind("tower_base-tower.1, tower.1-tower.2", 0), 0u);
  std::filesystem::remove(path);
}

// Bad input: one line naming the file and the key, exit status 2, no output file.
class StructureInput : public testing::InputFilesTest {
 protected:
  // The tower deck's text with `what` replaced by `with`, extending the rigid deck by its absolute path.
  std::filesystem::path deck(const std::string& what, const std::string& with) const {
    const std::string cases = std::string(FLOATDYN_SOURCE_DIR) + "/validation/cases/";
    std::ifstream in(cases + tower_deck);
    std::stringstream s;
    s << in.rdbuf();
    std::string text = s.str();
    text.replace(text.find("extends: oc4-semi.yaml"), 22, "extends: " + cases + "oc4-semi.yaml");
    const std::size_t at = text.find(what);
    EXPECT_NE(at, std::string::npos) << what;
    if (at != std::string::npos) text.replace(at, what.size(), with);
    return write("bad.yaml", text);
  }
  void expect_refused(const std::filesystem::path& model, const std::vector<std::string>& parts) const {
    const std::filesystem::path out = dir_ / "out.h5";
    const std::string line = std::string("timeout 20 ") + FLOATDYN_BINARY + " run " + model.string() + " -o " +
                             out.string() + " >/dev/null 2>" + (dir_ / "stderr").string();
    const int raw = std::system(line.c_str());
    std::ifstream in(dir_ / "stderr");
    std::stringstream s;
    s << in.rdbuf();
    const std::string err = s.str();
    EXPECT_EQ(WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, 2) << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
    EXPECT_EQ(err.rfind("floatdyn: " + model.string() + ": ", 0), 0u) << err;
    for (const std::string& part : parts) EXPECT_NE(err.find(part), std::string::npos) << part << " in " << err;
    EXPECT_FALSE(std::filesystem::exists(out));
  }
};

TEST_F(StructureInput, ASectionWithoutStiffnessIsRefused) {
  expect_refused(deck("E: 2.1e11", "E: 0"), {"structure.sections[0].E", "expected"});
}

TEST_F(StructureInput, ANodeThatNoElementUsesIsRefused) {
  expect_refused(deck("    - {name: tower_top, position: [0, 0, 87.6]}     # [R14]",
                      "    - {name: tower_top, position: [0, 0, 87.6]}\n    - {name: spare, position: [0, 0, 50]}"),
                 {"structure.nodes[2].name", "nothing uses node \"spare\""});
}

TEST_F(StructureInput, ASpringBetweenTwoDistinctPointsIsRefused) {
  expect_refused(deck("  clamp: {node: tower_base, to: platform}",
                      "  clamp: {node: tower_base, to: platform}\n  springs:\n"
                      "    - {name: s, nodes: [tower_base, tower_top], stiffness: [1, 1, 1, 1, 1, 1]}"),
                 {"structure.springs[0].nodes", "same position", "77.6"});
}

TEST_F(StructureInput, ASpringOnAnUnknownNodeIsRefused) {
  expect_refused(deck("  clamp: {node: tower_base, to: platform}",
                      "  clamp: {node: tower_base, to: platform}\n  springs:\n"
                      "    - {name: s, node: tower_bottom, stiffness: [1, 1, 1, 1, 1, 1]}"),
                 {"structure.springs[0].node", "unknown node \"tower_bottom\""});
}

TEST_F(StructureInput, AnAsymmetricSpringStiffnessIsRefused) {
  expect_refused(deck("  clamp: {node: tower_base, to: platform}",
                      "  clamp: {node: tower_base, to: platform}\n  springs:\n"
                      "    - {name: s, node: tower_top, stiffness: [[1, 2, 0, 0, 0, 0], [0, 1, 0, 0, 0, 0], "
                      "[0, 0, 1, 0, 0, 0], [0, 0, 0, 1, 0, 0], [0, 0, 0, 0, 1, 0], [0, 0, 0, 0, 0, 1]]}"),
                 {"structure.springs[0].stiffness", "symmetric"});
}

TEST_F(StructureInput, AStructureAttachedToNothingIsRefused) {
  expect_refused(deck("  clamp: {node: tower_base, to: platform}", ""), {"structure.clamp", "attached to nothing"});
}

TEST_F(StructureInput, AClampOnAnUnknownNodeIsRefused) {
  expect_refused(deck("clamp: {node: tower_base", "clamp: {node: tower_bottom"), {"structure.clamp.node", "tower_bottom"});
}

// Submerged elements (structure_hydrodynamics.hpp): a node in the water under an element without Cd or Ca, CdAx
// without Cd or Ca, a D on a tube's element. (An element that pierces the surface is cut there: the tests above.)
TEST_F(StructureInput, ADryElementOnAWetNodeIsRefused) {
  expect_refused(deck("{name: tower_base, position: [0, 0, 10]}", "{name: tower_base, position: [0, 0, -30]}"),
                 {"structure.nodes[0].position", "only submerged elements", "\"tower\""});
}

TEST_F(StructureInput, AxialCoefficientsWithoutCdOrCaAreRefused) {
  expect_refused(deck("section: tower_tube, divisions: 10}", "section: tower_tube, divisions: 10, CdAx: 0.5}"),
                 {"structure.elements[0].CdAx", "submerged element"});
}

TEST_F(StructureInput, ADiameterOnATubesElementIsRefused) {
  expect_refused(deck("section: tower_tube, divisions: 10}", "section: tower_tube, divisions: 10, Cd: 1, D: 3}"),
                 {"structure.elements[0].D", "tube's outer diameter"});
}

}  // namespace
}  // namespace floatdyn
