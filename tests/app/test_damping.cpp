// Radiation and Rayleigh damping from the model file raise the free-decay damping ratio by what a linear
// damper predicts: delta zeta = C_ii / (2 w_n (M + A)_ii) (MODEL §2.6), and Rayleigh's targets are met.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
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

DecayAnalysis decay_of(const ModelDescription& m, int dof, double amplitude, double periods) {
  const ModelCheck c = check_model(m);
  return run_decays(m, {{dof, amplitude, periods * c.natural_periods[dof]}}, 1)[0].analysis;
}

// Sway: the log-decrement ratio of the first three cycles of a 5 mm decay, where the drag adds only 0.2 % of
// critical, about the same with and without the extra damper. (The linear-plus-quadratic fit is ill-conditioned
// there: with so little drag, the quadratic coefficient it finds is of either sign.)
double log_decrement_ratio(const ModelDescription& m, int dof, double amplitude, double periods) {
  return decay_of(m, dof, amplitude, periods).damping_ratio;
}

// Heave: the heave plates' axial drag (C_d 9.6) dominates even at 2 mm, and falls as the extra damper shrinks
// the amplitudes faster, so the log decrement understates what a linear damper adds (2.7 instead of 3 points);
// the linear part zeta_1 of the linear-plus-quadratic fit separates the two.
double linear_fit_ratio(const ModelDescription& m, int dof, double amplitude, double periods) {
  return decay_of(m, dof, amplitude, periods).linear_damping_ratio;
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
  const double without = log_decrement_ratio(plain, 1, 0.005, 5);
  const double with = log_decrement_ratio(damped, 1, 0.005, 5);
  std::cout << "1/50 OC4 sway decay from 5 mm: damping ratio " << 100 * without << " %, with a damper of 4 % of critical "
            << 100 * with << " %\n";  // docs/validation.md quotes these (tests/docs/doc_claims.py)
  EXPECT_NEAR(with - without, 0.04, 0.1 * 0.04) << "without " << without << ", with " << with;
}

// Paper case 2.2 on the tank model (MODEL §2.6): the paper's 4.1 kg/s of radiation damping in sway raises the
// sway free-decay damping ratio (CAsT: 5.35 % -> 9.46 %). At the paper's 0.1 m release the drag is strongly
// amplitude dependent and the sway mode carries 0.33 rad of roll per m, so the rise of the first-three-cycle
// log decrement is positive but below the linear damper's own ratio C / (2 w (M + A)) (4.05 points here).
TEST(Damping, PaperCase22RadiationDampingRaisesTheTankModelsSwayDamping) {
  const std::string deck = std::string(FLOATDYN_SOURCE_DIR) + "/validation/cases/case2-2-radiation.yaml";
  const auto decay = [&](const std::string& radiation) {
    YamlReader reader = YamlReader::from_file(deck);
    reader.set("simulation.dt=0.02");  // 325 steps per sway period
    reader.set("hydro.radiation_damping.sway=" + radiation);
    const ModelDescription m = read_model(reader);
    return std::pair{run_decays(m, {{1, 0.1, 40.0}}, 1)[0].analysis.damping_ratio, check_model(m)};
  };
  const auto [with, damped] = decay("4.1");
  const auto [without, plain] = decay("0");
  const double w = 2 * std::numbers::pi / damped.coupled_modes[1].period;
  const double linear = 4.1 / (2 * w * damped.mass_matrix(1, 1));
  EXPECT_GT(with - without, 0.25 * linear) << "without " << without << ", with " << with;
  EXPECT_LT(with - without, linear) << "without " << without << ", with " << with;
}

TEST(Damping, RayleighDampingMeetsItsTargetRatioInHeave) {
  const ModelDescription plain = model_with({});
  const ModelCheck c = check_model(plain);
  const double Th = c.natural_periods[2], Tp = c.natural_periods[4];
  const ModelDescription damped = model_with(
      {"hydro.rayleigh_damping={modes: [{period: " + text(Th) + ", ratio: 0.03}, {period: " +
       text(Tp) + ", ratio: 0.03}]}"});
  const double without = linear_fit_ratio(plain, 2, 0.002, 6);
  const double with = linear_fit_ratio(damped, 2, 0.002, 6);
  EXPECT_NEAR(with - without, 0.03, 0.1 * 0.03) << "without " << without << ", with " << with;
}

}  // namespace
}  // namespace floatdyn
