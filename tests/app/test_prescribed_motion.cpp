// The prescribed-motion mode (issue 4): the platform translates as given and the dynamic line (or the
// quasi-static catenary) follows. Driven
// slowly, the line's fairlead tension is the elastic catenary's at the instantaneous fairlead position (the
// quasi-static limit); the run writes tensions and node positions.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "src/io/hdf5_file.hpp"
#include "src/io/input_error.hpp"
#include "src/io/model_reader.hpp"
#include "src/system/model_builder.hpp"
#include "src/system/simulation.hpp"
#include "tests/support/hanging_catenary.hpp"

namespace floatdyn {
namespace {

const std::string surge_case = std::string(FLOATDYN_SOURCE_DIR) + "/validation/cases/oc4-line-surge.yaml";

ModelDescription model(const std::vector<std::string>& sets) {
  YamlReader reader = YamlReader::from_file(surge_case);
  for (const std::string& s : sets) reader.set(s);
  return read_model(reader);
}

TEST(PrescribedMotion, SlowSurgeFollowsTheQuasiStaticCatenary) {
  // A quarter of a 2000 s period, ramped in over 300 s: the fairlead moves 0 -> 10 m slowly and smoothly enough
  // for inertia and drag to vanish.
  const ModelDescription slow = model({"simulation.prescribed_motion={type: harmonic, amplitude: [10, 0, 0], period: 2000, ramp_time: 300}",
                                       "simulation.duration=500", "simulation.dt=0.5", "simulation.output_dt=50"});
  RunOptions options;
  options.keep_series = true;
  const RunSummary run = run_simulation(slow, options);
  ASSERT_EQ(run.series.fairlead_tension.size(), 1u);
  ModelDescription quasi_static = slow;
  quasi_static.mooring.model = "quasi-static";
  quasi_static.simulation.prescribed.type = "none";
  const BuiltModel qs = build_model(quasi_static, SeaCondition::still_water);
  for (size_t i = 0; i < run.series.time.size(); ++i) {
    const Vector6 pose = run.series.position[i];
    const CatenarySolution c =
        qs.mooring->line_states(BodyMotion<double>::from_coordinates(pose, Vector6::Zero(), Vector6::Zero()))[0];
    const double expected = std::hypot(c.fairlead_h, c.fairlead_v);
    EXPECT_NEAR(run.series.fairlead_tension[0][i] / expected, 1.0, 2e-3) << "t = " << run.series.time[i];
  }
  EXPECT_NEAR(run.series.position.back()[0], 10.0 * std::sin(2 * std::numbers::pi * 500 / 2000), 1e-9);
}

// Quasi-static lines under the same prescribed motion: each output is the catenary at the instantaneous fairlead
// (nothing is integrated), so it matches the slowly driven dynamic line as the catenary does above.
TEST(PrescribedMotion, QuasiStaticLinesFollowTheMotionAsCatenaries) {
  const std::vector<std::string> motion = {
      "simulation.prescribed_motion={type: harmonic, amplitude: [10, 0, 0], period: 2000, ramp_time: 300}",
      "simulation.duration=500", "simulation.dt=0.5", "simulation.output_dt=50"};
  RunOptions options;
  options.keep_series = true;
  const RunSummary dynamic = run_simulation(model(motion), options);
  ModelDescription catenaries = model(motion);  // the deck's line types carry dynamic-only keys: set it here
  catenaries.mooring.model = "quasi-static";
  const RunSummary quasi_static = run_simulation(catenaries, options);
  EXPECT_EQ(quasi_static.statistics.steps, 0);
  ASSERT_EQ(quasi_static.series.time.size(), dynamic.series.time.size());
  ASSERT_EQ(quasi_static.series.fairlead_tension.size(), 1u);
  for (size_t i = 0; i < dynamic.series.time.size(); ++i) {
    EXPECT_NEAR(quasi_static.series.position[i][0], dynamic.series.position[i][0], 1e-12);
    EXPECT_NEAR(quasi_static.series.fairlead_tension[0][i] / dynamic.series.fairlead_tension[0][i], 1.0, 2e-3)
        << "t = " << dynamic.series.time[i];
  }
}

TEST(PrescribedMotion, RunWritesTensionsAndNodePositions) {
  const std::filesystem::path file = std::filesystem::temp_directory_path() / "floatdyn-prescribed.h5";
  RunOptions options;
  options.output_path = file.string();
  run_simulation(model({"simulation.duration=20", "simulation.output={line_nodes_every: 4, line_tensions: true}",
                        "mooring.lines[0].elements=10"}),
                 options);
  std::vector<hsize_t> dims;
  read_dataset(file.string(), "mooring/line1/fairlead_tension", &dims);
  EXPECT_EQ(dims.at(0), 41u);
  const std::vector<double> nodes = read_dataset(file.string(), "mooring/line1/node_positions", &dims);
  EXPECT_EQ(dims, (std::vector<hsize_t>{41, 33}));
  EXPECT_NEAR(nodes[0], -837.6, 1e-9);       // row 0: the anchor first
  EXPECT_TRUE(std::isnan(nodes[33]));         // row 1 is not one of every 4th
  read_dataset(file.string(), "mooring/line1/element_tension", &dims);
  EXPECT_EQ(dims, (std::vector<hsize_t>{41, 10}));
  EXPECT_GE(read_dataset(file.string(), "mooring/line1/nodes_in_contact").at(0), 1.0);
  std::filesystem::remove(file);
}

// A jumper: the OC4 chain, 180 m, from a fixed point 140 m above the seabed to the platform point 100 m away and
// 46 m higher, longer than span + height (146 m), so no seabed catenary exists. A dynamic line is accepted (its
// statics hangs it freely), and the run starts from the hanging elastic catenary's tension (the closed form,
// within the truss's O(l^2) at 40 elements) and completes.
TEST(PrescribedMotion, JumperLongerThanSpanPlusHeightRunsFromItsHangingCatenary) {
  const ModelDescription jumper = model({"mooring.points=[{name: anchor1, type: fixed, position: [-140.868, 0, -60]}, "
                                         "{name: fairlead1, type: body, position: [-40.868, 0, -14]}]",
                                         "mooring.lines[0].length=180", "mooring.lines[0].elements=40",
                                         "simulation.duration=10"});
  RunOptions options;
  options.keep_series = true;
  const RunSummary run = run_simulation(jumper, options);
  ASSERT_EQ(run.series.time.size(), 21u);
  const LineTypeDescription& chain = jumper.mooring.line_types.at(0);
  const double w = submerged_weight(chain, jumper.environment.rho, jumper.environment.g);
  const testing::HangingLine exact = testing::hanging_elastic_catenary(100.0, 46.0, 180.0, w, chain.axial_stiffness);
  const double tension = std::hypot(exact.h, exact.v_fairlead);
  EXPECT_NEAR(run.series.fairlead_tension[0][0], tension, 2.5e-4 * tension);
  for (double t : run.series.fairlead_tension[0]) EXPECT_GT(t, 0.5 * tension);
}

// The first row of a prescribed-motion run with an output file (element tensions on), and the run's summary.
struct FirstRow {
  std::vector<double> element_tension;  // N
  double fairlead_tension = 0.0;        // N
};

FirstRow first_row_of_run(const ModelDescription& m, const std::string& name) {
  const std::filesystem::path file = std::filesystem::temp_directory_path() / name;
  RunOptions options;
  options.output_path = file.string();
  run_simulation(m, options);
  std::vector<hsize_t> dims;
  const std::vector<double> tensions = read_dataset(file.string(), "mooring/line1/element_tension", &dims);
  FirstRow row;
  row.element_tension.assign(tensions.begin(), tensions.begin() + static_cast<long>(dims.at(1)));
  row.fairlead_tension = read_dataset(file.string(), "mooring/line1/fairlead_tension").at(0);
  std::filesystem::remove(file);
  return row;
}

// A prescribed-motion run starts, as a coupled run, from the lines' static equilibrium in still water: with a 10 m
// wave at full height from t = 0 (no ramp) the start succeeds and the line's element tensions at t = 0 are those
// of the still-water run (the fairlead's, -R_N, adds the fairlead node's share of the wave's Morison load).
TEST(PrescribedMotion, StartsFromTheStillWaterEquilibriumInAnyWave) {
  const std::vector<std::string> short_run = {"simulation.duration=1", "simulation.output={line_tensions: true}"};
  std::vector<std::string> wavy = short_run;
  wavy.push_back("environment.waves={type: regular, height: 10, period: 10, ramp_time: 0}");
  const FirstRow still = first_row_of_run(model(short_run), "floatdyn-prescribed-still.h5");
  const FirstRow waves = first_row_of_run(model(wavy), "floatdyn-prescribed-waves.h5");
  ASSERT_EQ(waves.element_tension.size(), still.element_tension.size());
  for (size_t e = 0; e < still.element_tension.size(); ++e)
    EXPECT_NEAR(waves.element_tension[e], still.element_tension[e], 1e-9 * still.element_tension[e]) << e;
  EXPECT_NEAR(waves.fairlead_tension, still.fairlead_tension, 2e-3 * still.fairlead_tension);
}

// The platform is not modelled in the prescribed-motion mode, so its force components do not exist: refused at input.
TEST(PrescribedMotion, ForceComponentsAreRefusedAtInput) {
  try {
    model({"simulation.output={force_components: true}"});
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("simulation.output.force_components"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace floatdyn
