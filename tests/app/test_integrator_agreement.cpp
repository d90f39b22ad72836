// Issue 3: on a short OC4 run in waves, IDA at rtol 1e-8 and Newmark at dt 0.005 s agree to 1e-4 relative in
// platform motion; CVODE at 1e-8 too; and the fixed-step error falls as dt^2.
#include <gtest/gtest.h>

#include <cmath>

#include "src/io/model_reader.hpp"
#include "src/system/convergence_study.hpp"

namespace floatdyn {
namespace {

const std::string oc4 = std::string(FLOATDYN_SOURCE_DIR) + "/validation/cases/oc4-semi-regular.yaml";

ModelDescription short_run() {
  YamlReader reader = YamlReader::from_file(oc4);
  reader.set("simulation.duration=30");
  reader.set("simulation.output_dt=0.1");
  reader.set("environment.waves.ramp_time=10");
  return read_model(reader);
}

TEST(IntegratorAgreement, IdaAndNewmarkAgreeOnAShortOc4Run) {
  const ConvergenceStudy s =
      run_convergence_study(short_run(), {{"newmark", 0.005}, {"cvode", 1e-8}}, {"ida", 1e-8});
  EXPECT_LT(s.runs[0].motion_error, 1e-4);
  EXPECT_LT(s.runs[1].motion_error, 1e-4);
  EXPECT_GT(s.reference_amplitude[0], 0.1);  // surge moves (m)
}

// Observed order 2.00 +- 0.05 on the coupled model (it was 1.3 in pitch while the wetted volume jumped as the
// surface passed strip boundaries).
TEST(IntegratorAgreement, NewmarkIsSecondOrderOnOc4) {
  const ConvergenceStudy s = run_convergence_study(short_run(), {{"newmark", 0.05}, {"newmark", 0.025}}, {"ida", 1e-10});
  for (int dof : {0, 2, 4}) {
    const double order = std::log2(s.runs[0].error_max[dof] / s.runs[1].error_max[dof]);
    EXPECT_NEAR(order, 2.0, 0.05) << s.signals[dof];
  }
}

}  // namespace
}  // namespace floatdyn
