// Froude scaling (issue 6): the 1/50 OC4 deck, the same physics with scaled inputs, has the full-scale
// natural periods divided by sqrt(50), from free-decay runs of surge, heave and pitch.
#include <gtest/gtest.h>

#include <cmath>

#include "src/io/model_reader.hpp"
#include "src/system/decay_study.hpp"

namespace floatdyn {
namespace {

const std::string cases = std::string(FLOATDYN_SOURCE_DIR) + "/validation/cases/";

TEST(FroudeScaling, NaturalPeriodsScaleWithTheSquareRootOfTheScale) {
  const double scale = 50.0, root = std::sqrt(scale);
  const ModelDescription full = read_model_file(cases + "oc4-semi.yaml");
  const ModelDescription model = read_model_file(cases + "oc4-semi-1to50.yaml");
  // Offsets scale like lengths; angles do not. Six periods of each decay give the period and the first three cycles of damping.
  const std::vector<DecayRequest> full_requests = {{0, 5.0, 6 * 126.0}, {2, 1.0, 6 * 17.2}, {4, 0.05, 6 * 25.6}};
  std::vector<DecayRequest> model_requests;
  for (DecayRequest r : full_requests) {
    if (r.dof < 3) r.amplitude /= scale;
    r.duration /= root;
    model_requests.push_back(r);
  }
  const std::vector<DecayResult> a = run_decays(full, full_requests);
  const std::vector<DecayResult> b = run_decays(model, model_requests);
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_NEAR(b[i].analysis.period * root / a[i].analysis.period, 1.0, 1e-2) << "dof " << a[i].request.dof;
    EXPECT_NEAR(b[i].analysis.damping_ratio / a[i].analysis.damping_ratio, 1.0, 5e-2)
        << "dof " << a[i].request.dof << ": " << b[i].analysis.damping_ratio << " vs " << a[i].analysis.damping_ratio
        << ", periods " << b[i].analysis.period * root << " vs " << a[i].analysis.period;
  }
}

}  // namespace
}  // namespace floatdyn
