// Natural periods (issue 6): free-decay runs of the shipped OC4 deck against the OC4 Phase II reference
// (MODEL §6: surge 107 s, heave 17.3 s, pitch 26.8 s), the heave plates' tilting inertia, and the time-domain decay periods against the coupled
// rigid-body modes of `floatdyn check` (K phi = w^2 (M + A) phi), two independent routes to the same numbers.
#include <gtest/gtest.h>

#include <cmath>

#include "src/io/model_reader.hpp"
#include "src/system/decay_study.hpp"
#include "src/system/model_check.hpp"

namespace floatdyn {
namespace {

const std::string oc4 = std::string(FLOATDYN_SOURCE_DIR) + "/validation/cases/oc4-semi.yaml";

// dt 0.1 s: 170 steps in the shortest (heave) period; six periods of each decay.
ModelDescription oc4_model() {
  YamlReader reader = YamlReader::from_file(oc4);
  reader.set("simulation.dt=0.1");
  reader.set("simulation.output_dt=0.5");
  return read_model(reader);
}

std::vector<DecayResult> oc4_decays() {
  static const std::vector<DecayResult> results =
      run_decays(oc4_model(), {{0, 10.0, 6 * 110.0}, {2, 1.0, 6 * 17.2}, {4, 0.05, 6 * 25.5}});
  return results;
}

TEST(NaturalPeriods, Oc4SurgeHeaveAndPitchWithinFivePercentOfPhaseII) {
  const std::vector<DecayResult> r = oc4_decays();
  EXPECT_NEAR(r[0].analysis.period / 107.0, 1.0, 0.05) << "surge " << r[0].analysis.period << " s";
  EXPECT_NEAR(r[1].analysis.period / 17.3, 1.0, 0.05) << "heave " << r[1].analysis.period << " s";
  EXPECT_NEAR(r[2].analysis.period / 26.8, 1.0, 0.05) << "pitch " << r[2].analysis.period << " s";
}

// The deck's CaEndRot = 4/pi on the three heave plates (D 24 m) adds Lamb's (16/45) rho (D/2)^5 each to the roll
// and pitch inertia and nothing else.
TEST(NaturalPeriods, Oc4HeavePlatesAddLambsTiltingInertia) {
  YamlReader reader = YamlReader::from_file(oc4);
  reader.set("platform.members[1].CaEndRot=[0, 0, 0, 0]");
  const ModelCheck without = check_model(read_model(reader));
  const ModelCheck with = check_model(oc4_model());
  const double expected = 3 * 16.0 / 45.0 * 1025.0 * std::pow(12.0, 5);
  Matrix6 difference = with.mass_matrix - without.mass_matrix;
  EXPECT_NEAR(difference(3, 3), expected, 1e-6 * expected);
  EXPECT_NEAR(difference(4, 4), expected, 1e-6 * expected);
  difference(3, 3) = difference(4, 4) = 0.0;
  EXPECT_LT(difference.cwiseAbs().maxCoeff(), 1e-6 * expected);
}

TEST(NaturalPeriods, Oc4DecayPeriodsAreTheCoupledModePeriods) {
  const ModelCheck c = check_model(oc4_model());
  const std::vector<DecayResult> r = oc4_decays();
  for (const DecayResult& d : r) {
    const CoupledMode& mode = c.coupled_modes[static_cast<size_t>(d.request.dof)];
    ASSERT_EQ(mode.dominant_dof, d.request.dof);
    EXPECT_NEAR(d.analysis.period / mode.period, 1.0, 1e-2) << "dof " << d.request.dof;
  }
}

}  // namespace
}  // namespace floatdyn
