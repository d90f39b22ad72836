// Natural periods (issue 6): free-decay runs of the shipped OC4 deck against the OC4 Phase II reference
// (MODEL §6: surge 107 s, heave 17.3 s, pitch 26.8 s), and the time-domain decay periods against the coupled
// rigid-body modes of `floatdyn check` (K phi = w^2 (M + A) phi), two independent routes to the same numbers.
#include <gtest/gtest.h>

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

TEST(NaturalPeriods, Oc4SurgeAndHeaveWithinFivePercentOfPhaseII) {
  const std::vector<DecayResult> r = oc4_decays();
  EXPECT_NEAR(r[0].analysis.period / 107.0, 1.0, 0.05) << "surge " << r[0].analysis.period << " s";
  EXPECT_NEAR(r[1].analysis.period / 17.3, 1.0, 0.05) << "heave " << r[1].analysis.period << " s";
}

// Pitch is 5.3 % short of 26.8 s (25.38 s): outside the 5 % band. Strip theory leaves out the rotational
// added inertia of the heave plates about their diameters ((16/45) rho a^5 each, Lamb §373: 2.7e8 kg m^2 for
// the three, +0.8 % on the period) and their pressure moment; see docs/validation.md. This test states the
// known gap as it is, so that a change that moves pitch either way shows up.
TEST(NaturalPeriods, Oc4PitchIsKnownToBeFiveToSixPercentShortOfPhaseII) {
  const std::vector<DecayResult> r = oc4_decays();
  const double shortfall = 1.0 - r[2].analysis.period / 26.8;
  EXPECT_GT(shortfall, 0.05) << "pitch " << r[2].analysis.period << " s: now inside the 5 % band, update the note";
  EXPECT_LT(shortfall, 0.06) << "pitch " << r[2].analysis.period << " s";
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
