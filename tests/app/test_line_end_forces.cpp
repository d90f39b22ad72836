// The force vectors of the mooring lines at both ends (issue 10 item 5), written per line as
// /mooring/<line>/fairlead_force and anchor_force: for quasi-static and dynamic lines, in coupled and
// prescribed-motion runs. The fairlead force's norm is the fairlead tension; at the static equilibrium the
// fairlead forces add up to the mooring force on the platform; a resting line without friction carries H to
// its anchor, flat on the seabed; a line hanging free has the closed-form catenary's forces at both ends.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "src/io/hdf5_file.hpp"
#include "src/io/model_reader.hpp"
#include "src/system/model_builder.hpp"
#include "src/system/simulation.hpp"
#include "tests/support/hanging_catenary.hpp"
#include "tests/support/validation_deck.hpp"

namespace floatdyn {
namespace {

// Row `row` of every column of a dataset.
std::vector<double> row_of(const std::string& file, const std::string& dataset, size_t row) {
  std::vector<hsize_t> dims;
  const std::vector<double> all = read_dataset(file, dataset, &dims);
  const size_t width = dims.size() > 1 ? dims[1] : 1;
  return {all.begin() + static_cast<long>(row * width), all.begin() + static_cast<long>((row + 1) * width)};
}

Vector3 vector_of(const std::vector<double>& row) { return {row.at(0), row.at(1), row.at(2)}; }

std::string run_to_file(const ModelDescription& m, const std::string& name) {
  const std::string file = (std::filesystem::temp_directory_path() / name).string();
  RunOptions options;
  options.output_path = file;
  run_simulation(m, options);
  return file;
}

// The OC4 semi in still water from its static equilibrium, with the platform's force components written.
void expect_fairlead_forces_add_up_to_the_mooring_force(const std::vector<std::string>& sets, const std::string& name) {
  std::vector<std::string> all = {"simulation.duration=0.5", "simulation.output_dt=0.25",
                                  "simulation.output.force_components=true"};
  all.insert(all.end(), sets.begin(), sets.end());
  const ModelDescription m = validation_deck("oc4-semi.yaml", all);
  const std::string file = run_to_file(m, name);
  const std::vector<std::string> lines = {"line1", "line2", "line3"};
  for (size_t row : {size_t{0}, size_t{2}}) {
    Vector3 sum = Vector3::Zero();
    for (const std::string& line : lines) {
      const Vector3 fairlead = vector_of(row_of(file, "mooring/" + line + "/fairlead_force", row));
      const double tension = row_of(file, "mooring/" + line + "/fairlead_tension", row).at(0);
      EXPECT_NEAR(fairlead.norm(), tension, 1e-12 * tension) << line << " row " << row;
      EXPECT_LT(fairlead.z(), -0.1 * tension) << "the line pulls the fairlead down";
      sum += fairlead;
    }
    if (row > 0) continue;  // the equilibrium: the mooring force on the platform is the fairleads' sum
    const Vector3 mooring = vector_of(row_of(file, "platform/force/mooring", row));
    EXPECT_NEAR((sum - mooring).norm(), 0.0, 1e-9 * mooring.norm()) << name;
  }
  std::filesystem::remove(file);
}

TEST(LineEndForces, QuasiStaticFairleadForcesAddUpToTheMooringForce) {
  expect_fairlead_forces_add_up_to_the_mooring_force({}, "floatdyn-end-forces-qs.h5");
}

TEST(LineEndForces, DynamicFairleadForcesAddUpToTheMooringForce) {
  expect_fairlead_forces_add_up_to_the_mooring_force(
      {"mooring.model=dynamic", "mooring.lines[0].elements=20", "mooring.lines[1].elements=20",
       "mooring.lines[2].elements=20"},
      "floatdyn-end-forces-dynamic.h5");
}

// A quasi-static line resting on a frictionless seabed: the anchor is pulled along the seabed, towards its
// fairlead, by the fairlead's horizontal tension H, with no vertical force.
TEST(LineEndForces, QuasiStaticRestingLineCarriesHToItsAnchor) {
  const ModelDescription m = validation_deck("oc4-semi.yaml", {"simulation.duration=0.25", "simulation.output_dt=0.25"});
  const std::string file = run_to_file(m, "floatdyn-end-forces-anchor.h5");
  for (size_t k = 0; k < 3; ++k) {
    const std::string line = "line" + std::to_string(k + 1);
    const MooringLineDescription& l = m.mooring.lines[k];
    const Vector3 anchor_point = m.mooring.points[static_cast<size_t>(l.anchor_index)].position;
    const Vector3 fairlead_point = m.mooring.points[static_cast<size_t>(l.fairlead_index)].position;
    const Vector3 fairlead = vector_of(row_of(file, "mooring/" + line + "/fairlead_force", 0));
    const Vector3 anchor = vector_of(row_of(file, "mooring/" + line + "/anchor_force", 0));
    const double h = std::hypot(fairlead.x(), fairlead.y());
    EXPECT_NEAR(std::hypot(anchor.x(), anchor.y()), h, 1e-9 * h) << line;
    EXPECT_EQ(anchor.z(), 0.0) << line;
    Vector3 towards = fairlead_point - anchor_point;
    towards.z() = 0.0;
    EXPECT_GT(anchor.dot(towards.normalized()), 0.999 * h) << line;
    EXPECT_NEAR(anchor.norm(), row_of(file, "mooring/" + line + "/anchor_tension", 0).at(0), 1e-9 * h) << line;
  }
  std::filesystem::remove(file);
}

// The 180 m jumper of test_prescribed_motion.cpp (a prescribed-motion run, 40 elements): the end forces at t = 0
// against the hanging elastic catenary, H at both ends (equal and opposite) and each end's vertical tension, to
// the truss's O(l^2).
TEST(LineEndForces, HangingJumperHasTheCatenaryForcesAtBothEnds) {
  const ModelDescription m = validation_deck("oc4-line-surge.yaml",
                                  {"mooring.points=[{name: anchor1, type: fixed, position: [-140.868, 0, -60]}, "
                                   "{name: fairlead1, type: body, position: [-40.868, 0, -14]}]",
                                   "mooring.lines[0].length=180", "mooring.lines[0].elements=40",
                                   "simulation.duration=1"});
  const std::string file = run_to_file(m, "floatdyn-end-forces-jumper.h5");
  const LineTypeDescription& chain = m.mooring.line_types.at(0);
  const double w = submerged_weight(chain, m.environment.rho, m.environment.g);
  const testing::HangingLine exact = testing::hanging_elastic_catenary(100.0, 46.0, 180.0, w, chain.axial_stiffness);
  const Vector3 fairlead = vector_of(row_of(file, "mooring/line1/fairlead_force", 0));
  const Vector3 anchor = vector_of(row_of(file, "mooring/line1/anchor_force", 0));
  const double tolerance = 1e-4 * w * 180.0;  // the truss's O(l^2) at 40 elements (test_line_problem.cpp)
  EXPECT_NEAR(-fairlead.x(), exact.h, tolerance);  // the fairlead is pulled back towards the anchor
  EXPECT_NEAR(anchor.x(), exact.h, tolerance);
  EXPECT_NEAR(-fairlead.z(), exact.v_fairlead, tolerance);
  EXPECT_NEAR(anchor.z(), exact.v_anchor, tolerance);  // < 0: the line leaves the anchor downwards
  EXPECT_EQ(fairlead.y(), 0.0);
  EXPECT_NEAR(fairlead.norm(), row_of(file, "mooring/line1/fairlead_tension", 0).at(0), 1e-9 * fairlead.norm());
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace floatdyn
