// The shipped OC4 DeepCwind deck against the published reference values of MODEL §6-7: displaced volume,
// heave restoring, mooring pretension and stiffness, static equilibrium; and the exact Jacobian of the whole
// coupled system against central differences.
#include <gtest/gtest.h>

#include "src/io/model_reader.hpp"
#include "src/system/model_builder.hpp"
#include "src/system/static_equilibrium.hpp"
#include "tests/support/finite_difference.hpp"

namespace floatdyn {
namespace {

const std::string oc4 = std::string(FLOATDYN_SOURCE_DIR) + "/validation/cases/oc4-semi.yaml";
const std::string oc4_regular = std::string(FLOATDYN_SOURCE_DIR) + "/validation/cases/oc4-semi-regular.yaml";

BodyMotion<double> pose(const Vector6& q) {
  return BodyMotion<double>::from_coordinates(q, Vector6::Zero(), Vector6::Zero());
}

// d Q / d q of one load at rest in pose q, by dual numbers.
Matrix6 stiffness_of(const BodyLoad& load, const Vector6& q) {
  Vec6<BodyDual> qd = q.cast<BodyDual>();
  for (int j = 0; j < 6; ++j) qd[j].d[j] = 1.0;
  const Vec6<BodyDual> zero = Vec6<BodyDual>::Zero();
  const Vec6<BodyDual> Q = load.generalized_force(0.0, BodyMotion<BodyDual>::from_coordinates(qd, zero, zero));
  Matrix6 K;
  for (int i = 0; i < 6; ++i) K.row(i) = -Q[i].d.transpose();
  return K;
}

TEST(Oc4, DisplacedVolumeAndHeaveRestoring) {
  const BuiltModel m = build_model(read_model_file(oc4), SeaCondition::still_water);
  // 13,917 m^3 [Robertson et al. 2014]
  EXPECT_NEAR(m.hydrodynamics->submerged_volume(0.0, pose(Vector6::Zero())) / 13917.0, 1.0, 5e-3);
  // C33 = 3.836e6 N/m: the waterplane stiffness, from the exact derivative of the hydrostatic load.
  const Matrix6 K = stiffness_of(*m.hydrodynamics, Vector6::Zero());
  EXPECT_NEAR(K(2, 2) / 3.836e6, 1.0, 2e-2);
}

TEST(Oc4, StaticEquilibriumAndMooring) {
  const ModelDescription model = read_model_file(oc4);
  BuiltModel m = build_model(model, SeaCondition::still_water);
  const StaticResult eq = solve_static_equilibrium(*m.system, Eigen::VectorXd::Zero(6));
  const double weight = combine(model.masses).mass * model.environment.g;
  EXPECT_LT(eq.residual_norm, 1e-9 * weight);
  // Symmetric mooring: no offset beyond the heave that balances the weight (a few mm).
  EXPECT_LT(std::abs(eq.q[0]), 1e-2);
  EXPECT_LT(std::abs(eq.q[2]), 5e-2);
  for (const CatenarySolution& s : m.mooring->line_states(pose(eq.q))) {
    EXPECT_NEAR(std::hypot(s.fairlead_h, s.fairlead_v) / 1.0985e6, 1.0, 5e-3);  // MODEL §7: 1098.5 kN
    EXPECT_NEAR(s.seabed_length / 245.1, 1.0, 1e-2);
  }
  // Linearised mooring stiffness of Robertson et al. 2014 (MODEL §6): K11 = K22 = 7.08e4 N/m, K33 = 1.91e4 N/m.
  const Matrix6 K = stiffness_of(*m.mooring, eq.q);
  EXPECT_NEAR(K(0, 0) / 7.08e4, 1.0, 3e-2);
  EXPECT_NEAR(K(1, 1) / 7.08e4, 1.0, 3e-2);
  EXPECT_NEAR(K(2, 2) / 1.91e4, 1.0, 3e-2);
}

// J = c_q dR/dq + c_v dR/dv + c_a dR/da of the coupled problem in waves, against central differences.
TEST(Oc4, CoupledJacobianMatchesFiniteDifferences) {
  BuiltModel m = build_model(read_model_file(oc4_regular));
  SecondOrderProblem& p = *m.system;
  Eigen::VectorXd q(6), v(6), a(6);
  q << 2.1, -0.3, 0.4, 0.02, 0.04, -0.01;
  v << 0.5, 0.1, -0.3, 0.01, -0.02, 0.003;
  a << -0.1, 0.05, 0.2, -0.003, 0.004, 0.001;
  const double t = 47.3;
  const double c[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int which = 0; which < 3; ++which) {
    SparseMatrix J = p.pattern().make_matrix();
    ASSERT_EQ(p.jacobian(t, q, v, a, c[which][0], c[which][1], c[which][2], J), Status::ok);
    const auto f = [&](const Eigen::VectorXd& x) -> Eigen::VectorXd {
      Eigen::VectorXd qq = q, vv = v, aa = a, r(6);
      (which == 0 ? qq : which == 1 ? vv : aa) = x;
      EXPECT_EQ(p.residual(t, qq, vv, aa, r), Status::ok);
      return r;
    };
    const Eigen::VectorXd x = which == 0 ? q : which == 1 ? v : a;
    EXPECT_LT(testing::relative_difference(Eigen::MatrixXd(J), testing::central_difference(f, x, 1e-7)), 1e-6)
        << "block " << which;
  }
}

}  // namespace
}  // namespace floatdyn
