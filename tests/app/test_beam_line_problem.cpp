// A beam line (beam_line.hpp) in the prescribed-motion LineProblem: with EI -> 0 it agrees with the truss line
// of the same chain in statics and along a short forced-surge run (Newmark); the model file's EI key and its
// errors (coupled runs: tests/app/test_beam_line_coupled.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "integrators/block_tridiagonal_solver.hpp"
#include "integrators/newmark.hpp"
#include "tests/support/oc4_line.hpp"
#include "src/io/input_error.hpp"
#include "src/io/model_reader.hpp"
#include "src/system/simulation.hpp"
#include "src/system/line_problem.hpp"
#include "src/system/static_equilibrium.hpp"
#include "tests/support/sea_states.hpp"

namespace floatdyn {
namespace {

constexpr double rho = 1025.0;
constexpr double g = 9.80665;
using testing::oc4_anchor;
using testing::oc4_fairlead;

// The OC4 chain (MODEL §6) with Morison coefficients and a nearly zero EI = 10 N m^2 (sqrt(EI / T) ~ 4 mm).
LineType chain() {
  LineType t;
  t.diameter = 0.0766;
  t.mass_per_length = 113.35;
  t.axial_stiffness = 7.536e8;
  t.added_mass_normal = 1.0;
  t.drag_normal = 1.2;
  t.bending_stiffness = 10.0;
  return t;
}

using testing::still_water;

Seabed seabed() {
  const LineType t = chain();
  return Seabed::penalty(SeabedPlane::flat(200.0),
                         SeabedPenalty::for_line(t.weight_in_water(rho, g), t.mass_per_length, 0.01));
}

// Surge 5 m, period 20 s, ramped over 10 s.
PrescribedMotion surge() { return PrescribedMotion::harmonic(oc4_fairlead, Vector3(5.0, 0.0, 0.0), 20.0, 0.0, 10.0); }

LineProblem truss_problem() {
  DynamicLine line({LineSection{chain(), 835.5, 20}}, oc4_anchor, seabed());
  std::vector<DrivenLine> lines;
  lines.push_back({"chain", std::move(line), surge()});
  return LineProblem(std::move(lines), still_water());
}

LineProblem beam_problem() {
  BeamLine beam({LineSection{chain(), 835.5, 20}}, oc4_anchor, oc4_fairlead, seabed());
  std::vector<DrivenLine> lines;
  lines.push_back({"cable", beam.truss(), surge(), std::move(beam)});
  return LineProblem(std::move(lines), still_water());
}

// Fairlead tension (N) at every step of Newmark (1/4, 1/2), h, to t_end, from the static equilibrium.
std::vector<double> fairlead_tensions(LineProblem& problem, double h, double t_end) {
  const StaticResult rest = problem.solve_static();
  NewmarkSettings settings;
  settings.step = h;
  NewmarkIntegrator integrator(problem, settings);
  integrator.initialise(0.0, rest.q, Eigen::VectorXd::Zero(problem.size()));
  std::vector<double> tension;
  const long steps = std::lround(t_end / h);
  for (long k = 0; k <= steps; ++k) {
    if (k > 0) integrator.advance_to(static_cast<double>(k) * h);
    Eigen::VectorXd r(problem.size());
    EXPECT_EQ(problem.residual(integrator.time(), integrator.q(), integrator.v(), integrator.a(), r), Status::ok);
    tension.push_back(problem.evaluation(0).fairlead_tension());
  }
  return tension;
}

// A truss line's iteration matrix is block tridiagonal in blocks of 3 (each node's x, y, z, coupled only to its
// neighbours'), which DirectSolver's block LU solves (integrators/direct_solver.hpp); a beam line's, with a
// rotation vector on each element, is not, and goes to KLU.
TEST(BeamLineProblem, OnlyTheTrussLinesMatrixIsBlockTridiagonal) {
  EXPECT_EQ(BlockTridiagonalSolver::block_size_of(truss_problem().pattern()), 3);
  EXPECT_EQ(BlockTridiagonalSolver::block_size_of(beam_problem().pattern()), 0);
}

TEST(BeamLineProblem, NamesTheRotationCoordinates) {
  LineProblem problem = beam_problem();
  EXPECT_EQ(problem.size(), 3 * 19 + 3 * 21);
  EXPECT_EQ(problem.coordinate_name(0), "cable.node1.x");
  EXPECT_EQ(problem.coordinate_name(3 * 19), "cable.node0.psi_x");
  EXPECT_EQ(problem.coordinate_name(3 * 19 + 3 * 20 + 2), "cable.node20.psi_z");
}

TEST(BeamLineProblem, TinyBendingStiffnessAgreesWithTheTrussLineInStaticsAndForcedSurge) {
  LineProblem truss = truss_problem();
  LineProblem beam = beam_problem();
  const StaticResult truss_rest = truss.solve_static();
  const StaticResult beam_rest = beam.solve_static();
  const double position_error =
      (beam_rest.q.head(truss.size()) - truss_rest.q).cwiseAbs().maxCoeff() / truss.line(0).unstretched_length();
  EXPECT_LT(position_error, 1e-4);

  const std::vector<double> t_truss = fairlead_tensions(truss, 0.05, 8.0);
  const std::vector<double> t_beam = fairlead_tensions(beam, 0.05, 8.0);
  ASSERT_EQ(t_truss.size(), t_beam.size());
  double worst = 0.0, largest = 0.0, smallest = 1e300;
  for (size_t k = 0; k < t_truss.size(); ++k) {
    worst = std::max(worst, std::abs(t_beam[k] - t_truss[k]));
    largest = std::max(largest, t_truss[k]);
    smallest = std::min(smallest, t_truss[k]);
  }
  std::printf("[ beam line ] EI -> 0: statics positions within %.2e of the length; forced surge, fairlead tension "
              "%.1f .. %.1f kN, within %.2e of its largest\n",
              position_error, 1e-3 * smallest, 1e-3 * largest, worst / largest);
  EXPECT_GT(largest - smallest, 1e4);  // the surge does change the tension
  EXPECT_LT(worst / largest, 1e-4);
}

const std::string surge_case = std::string(FLOATDYN_SOURCE_DIR) + "/validation/cases/oc4-line-surge.yaml";

ModelDescription surge_model(const std::vector<std::string>& sets) {
  YamlReader reader = YamlReader::from_file(surge_case);
  for (const std::string& s : sets) reader.set(s);
  return read_model(reader);
}

// The model file's EI key: the OC4 surge deck (reduced: 20 elements, 10 s) with EI = 10 N m^2 runs as a beam line
// and gives the truss line's fairlead tension.
TEST(BeamLineProblem, ModelFileWithEIRunsAsABeamLineAndMatchesTheTrussLine) {
  const std::vector<std::string> reduced = {"mooring.lines[0].elements=20", "simulation.duration=10",
                                            "simulation.output_dt=0.5"};
  std::vector<std::string> with_ei = reduced;
  with_ei.push_back("mooring.line_types[0].EI=10");
  RunOptions options;
  options.keep_series = true;
  const RunSummary truss = run_simulation(surge_model(reduced), options);
  // With EI -> 0 an end's fixity carries no moment: clamped at the anchor, or at the fairlead (holding the line's
  // departure direction at rest while it surges), the line moves as the pinned one. (Clamped at both ends, with the
  // bending length sqrt(EI / T) ~ 3 mm far below the 42 m elements, the elements' rotations cannot meet both clamps
  // at no shear: the tension then differs by up to 1.6e-4; docs/architecture.md.)
  std::vector<std::string> anchor_clamped = with_ei, fairlead_clamped = with_ei;
  anchor_clamped.push_back("mooring.lines[0].anchor_end=clamped");
  fairlead_clamped.push_back("mooring.lines[0].fairlead_end=clamped");
  for (const std::vector<std::string>& sets : {with_ei, anchor_clamped, fairlead_clamped}) {
    const RunSummary beam = run_simulation(surge_model(sets), options);
    ASSERT_EQ(beam.series.fairlead_tension.size(), 1u);
    ASSERT_EQ(beam.series.time.size(), truss.series.time.size());
    for (size_t i = 0; i < truss.series.time.size(); ++i)
      EXPECT_NEAR(beam.series.fairlead_tension[0][i] / truss.series.fairlead_tension[0][i], 1.0, 1e-4)
          << "t = " << truss.series.time[i] << (sets.size() > with_ei.size() ? ", " + sets.back() : "");
  }
}

// Bad EI / GJ / anchor_end / fairlead_end: one InputError naming the key.
TEST(BeamLineProblem, BadBendingStiffnessIsAnInputErrorNamingTheKey) {
  const auto message = [](const std::vector<std::string>& sets, const std::string& deck = surge_case) -> std::string {
    try {
      YamlReader reader = YamlReader::from_file(deck);
      for (const std::string& s : sets) reader.set(s);
      read_model(reader);
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_NE(message({"mooring.line_types[0].EI=-1"}).find("mooring.line_types[0].EI"), std::string::npos);
  EXPECT_NE(message({"mooring.line_types[0].GJ=5"}).find("mooring.line_types[0].GJ"), std::string::npos);
  const std::string quasi_static = message({"mooring.model=quasi-static", "mooring.line_types[0]={name: chain, "
                                            "diameter: 0.0766, mass_per_length: 113.35, EA: 7.536e8, EI: 1e4}"});
  EXPECT_NE(quasi_static.find("mooring.line_types[0].EI"), std::string::npos) << quasi_static;
  EXPECT_NE(quasi_static.find("quasi-static"), std::string::npos) << quasi_static;
  const std::string oc4 = std::string(FLOATDYN_SOURCE_DIR) + "/validation/cases/oc4-semi.yaml";
  EXPECT_EQ(message({"mooring.model=dynamic", "mooring.line_types[0].EI=1e4"}, oc4), "no error");  // coupled
  const std::string power =
      message({"mooring.model=dynamic", "mooring.line_types[0].EI=1e4", "simulation.output.power=true"}, oc4);
  EXPECT_NE(power.find("simulation.output.power"), std::string::npos) << power;
  EXPECT_NE(power.find("beam line"), std::string::npos) << power;
  // anchor_end: clamped only on a beam line; an unknown value names the choices.
  const std::string truss_clamp = message({"mooring.lines[0].anchor_end=clamped"});
  EXPECT_NE(truss_clamp.find("mooring.lines[0].anchor_end"), std::string::npos) << truss_clamp;
  EXPECT_NE(truss_clamp.find("EI > 0"), std::string::npos) << truss_clamp;
  EXPECT_EQ(message({"mooring.lines[0].anchor_end=clamped", "mooring.line_types[0].EI=1e4"}), "no error");
  const std::string welded = message({"mooring.lines[0].anchor_end=welded", "mooring.line_types[0].EI=1e4"});
  EXPECT_NE(welded.find("mooring.lines[0].anchor_end"), std::string::npos) << welded;
  EXPECT_NE(welded.find("clamped"), std::string::npos) << welded;
  const std::string truss_fairlead = message({"mooring.lines[0].fairlead_end=clamped"});
  EXPECT_NE(truss_fairlead.find("mooring.lines[0].fairlead_end"), std::string::npos) << truss_fairlead;
  EXPECT_EQ(message({"mooring.lines[0].fairlead_end=clamped", "mooring.line_types[0].EI=1e4"}), "no error");
  // anchor_end: free on a dynamic line (a beam line with its fairlead clamped), not on a quasi-static catenary.
  EXPECT_EQ(message({"mooring.lines[0].anchor_end=free"}), "no error");
  const std::string free_beam = message({"mooring.lines[0].anchor_end=free", "mooring.line_types[0].EI=1e4"});
  EXPECT_NE(free_beam.find("mooring.lines[0].anchor_end"), std::string::npos) << free_beam;
  EXPECT_NE(free_beam.find("fairlead_end: clamped"), std::string::npos) << free_beam;
  EXPECT_EQ(message({"mooring.lines[0].anchor_end=free", "mooring.lines[0].fairlead_end=clamped",
                     "mooring.line_types[0].EI=1e4"}),
            "no error");
  const std::string free_catenary = message({"mooring.lines[0].anchor_end=free"}, oc4);  // oc4-semi.yaml: quasi-static
  EXPECT_NE(free_catenary.find("mooring.lines[0].anchor_end"), std::string::npos) << free_catenary;
  EXPECT_NE(free_catenary.find("dynamic"), std::string::npos) << free_catenary;
}

}  // namespace
}  // namespace floatdyn
