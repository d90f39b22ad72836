// Radiation and Rayleigh damping from the model file raise the free-decay damping ratio by what a linear
// damper predicts: delta zeta = C_ii / (2 w_n (M + A)_ii) (MODEL §2.6), and Rayleigh's targets are met.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <sstream>

#include "src/io/model_reader.hpp"
#include "src/system/decay_study.hpp"
#include "src/system/model_check.hpp"

namespace floatdyn {
namespace {

const std::string oc4 = std::string(FLOATDYN_SOURCE_DIR) + "/validation/cases/oc4-semi-1to50.yaml";

ModelDescription model_with(const std::vector<std::string>& sets) {
  YamlReader reader = YamlReader::from_file(oc4);
  for (const std::string& s : sets) reader.set(s);
  return read_model(reader);
}

// The linear part zeta_1 of the linear-plus-quadratic decay fit: what a linear damper adds to, whatever the
// amplitude-dependent drag contributes.
double decay_ratio(const ModelDescription& m, int dof, double amplitude, double periods) {
  const ModelCheck c = check_model(m);
  const std::vector<DecayResult> r = run_decays(m, {{dof, amplitude, periods * c.natural_periods[dof]}}, 1);
  return r[0].analysis.linear_damping_ratio;
}

std::string text(double x) {
  std::ostringstream out;
  out.precision(17);
  out << x;
  return out.str();
}

TEST(Damping, RadiationDampingRaisesTheSwayDecayDampingAsALinearDamperPredicts) {
  // dt 0.0175 s is 140 steps per sway period of 2.5 s: plenty, and the test stays quick.
  const ModelDescription plain = model_with({"simulation.dt=0.0175"});
  const ModelCheck c = check_model(plain);
  const double w = 2 * std::numbers::pi / c.natural_periods[1];
  const double B = 0.04 * 2 * w * c.mass_matrix(1, 1);  // a damper worth 4 % of critical
  const ModelDescription damped = model_with({"simulation.dt=0.0175", "hydro.radiation_damping.sway=" + text(B)});
  EXPECT_NEAR(check_model(damped).radiation_damping[1], B, 1e-9 * B);
  // Small amplitude (2 cm at model scale) keeps the quadratic drag's share small and alike in both runs.
  const double without = decay_ratio(plain, 1, 0.02, 5);
  const double with = decay_ratio(damped, 1, 0.02, 5);
  EXPECT_NEAR(with - without, 0.04, 0.1 * 0.04) << "without " << without << ", with " << with;
}

TEST(Damping, RayleighDampingMeetsItsTargetRatioInHeave) {
  const ModelDescription plain = model_with({});
  const ModelCheck c = check_model(plain);
  const double Th = c.natural_periods[2], Tp = c.natural_periods[4];
  const ModelDescription damped = model_with(
      {"hydro.rayleigh_damping={modes: [{period: " + text(Th) + ", ratio: 0.03}, {period: " +
       text(Tp) + ", ratio: 0.03}]}"});
  const double without = decay_ratio(plain, 2, 0.002, 6);
  const double with = decay_ratio(damped, 2, 0.002, 6);
  EXPECT_NEAR(with - without, 0.03, 0.1 * 0.03) << "without " << without << ", with " << with;
}

}  // namespace
}  // namespace floatdyn
