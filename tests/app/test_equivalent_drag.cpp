// The equivalent drag of MODEL §2.7 (Eq. 9-11) against closed forms: for a line descending monotonically from
// its fairlead to the seabed the projected vertical lengths add up to the height, so
//   uniform current:  F_D,lines = 1/2 rho C_D U^2 D (z_f - z_a) per line,
//   power law:        F_D,lines = 1/2 rho C_D D U0^2 h/(1 + 2p) ((h + z_f)/h)^(1 + 2p) per line (from the seabed),
// and for a single vertical column S = D times its draft.
#include <gtest/gtest.h>

#include <cmath>

#include "src/io/model_reader.hpp"
#include "src/system/equivalent_drag.hpp"
#include "src/system/model_builder.hpp"

namespace floatdyn {
namespace {

const std::string oc4 = std::string(FLOATDYN_SOURCE_DIR) + "/validation/cases/oc4-semi.yaml";

ModelDescription model(const std::vector<std::string>& sets) {
  YamlReader reader = YamlReader::from_file(oc4);
  for (const std::string& s : sets) reader.set(s);
  return read_model(reader);
}

constexpr double rho = 1025.0, Cd = 1.2, D = 0.0766, U = 0.5, h = 200.0, z_f = -14.0;

TEST(EquivalentDrag, UniformCurrentOnTheOc4Lines) {
  const EquivalentDrag d = equivalent_drag(model({"environment.current={type: uniform, speed: 0.5}"}), U);
  const double per_line = 0.5 * rho * Cd * U * U * D * (z_f + h);
  EXPECT_NEAR(d.line_force / (3 * per_line), 1.0, 2e-3);
  EXPECT_NEAR(d.mooring_cd, d.line_force / (0.5 * rho * U * U * d.projected_area), 1e-12);
  EXPECT_NEAR(d.quasi_static_cd, d.platform_cd + d.mooring_cd, 1e-12);
}

TEST(EquivalentDrag, PowerLawCurrentOnTheOc4Lines) {
  const double p = 1.0 / 7.0;
  const EquivalentDrag d = equivalent_drag(model({}), U);  // no current in the model: the paper's 1/7 law
  const double per_line = 0.5 * rho * Cd * D * U * U * h / (1 + 2 * p) * std::pow((h + z_f) / h, 1 + 2 * p);
  EXPECT_NEAR(d.line_force / (3 * per_line), 1.0, 2e-3);
}

TEST(EquivalentDrag, ProjectedAreaOfAVerticalColumn) {
  const ModelDescription m = model(
      {"platform.members=[{name: column, rA: [0, 0, -20], rB: [0, 0, 10], stations: [0, 1], d: 30, Cd: 0.8}]"});
  BuiltModel still = build_model(m, SeaCondition::still_water);
  const double heave = still.system->solve_equilibrium(Vector6::Zero())[2];
  const EquivalentDrag d = equivalent_drag(m, U);
  EXPECT_NEAR(d.projected_area, 30.0 * (20.0 - heave), 1e-6);  // the draft shrinks as the column rises
  EXPECT_NEAR(d.platform_cd, 0.8, 1e-12);
}

}  // namespace
}  // namespace floatdyn
