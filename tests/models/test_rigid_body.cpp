// The rigid body's equations against Lagrange's equations of a cloud of point masses, evaluated by finite
// differences of the kinetic energy T(q, v) = 1/2 sum_k m_k |r_k'|^2; and its dual-number Jacobian.
#include <gtest/gtest.h>

#include "models/structure/gravity_load.hpp"
#include "models/structure/linear_load.hpp"
#include "models/structure/rigid_body.hpp"
#include "tests/support/finite_difference.hpp"

namespace floatdyn {
namespace {

std::vector<RigidMass> point_cloud() {
  const std::vector<std::pair<double, Vector3>> points = {
      {1.0e6, {10.0, 2.0, -15.0}}, {2.0e6, {-12.0, 4.0, -5.0}}, {0.5e6, {3.0, -9.0, 20.0}},
      {3.0e5, {0.0, 0.0, 90.0}},   {1.5e6, {-2.0, -3.0, -18.0}}};
  std::vector<RigidMass> out;
  for (const auto& [m, p] : points) out.push_back({"point", {m, p, Matrix3::Zero()}});
  return out;
}

double kinetic_energy(const std::vector<RigidMass>& cloud, const Vector6& q, const Vector6& v) {
  const BodyMotion<double> m = BodyMotion<double>::from_coordinates(q, v, Vector6::Zero());
  double T = 0.0;
  for (const RigidMass& p : cloud)
    T += 0.5 * p.properties.mass * m.point(p.properties.centre_of_gravity).velocity.squaredNorm();
  return T;
}

TEST(RigidBody, CombinedMassPropertiesKeepMassAndFirstMoment) {
  const MassProperties total = combine(point_cloud());
  double m = 0.0;
  Vector3 first = Vector3::Zero();
  for (const RigidMass& p : point_cloud()) {
    m += p.properties.mass;
    first += p.properties.mass * p.properties.centre_of_gravity;
  }
  EXPECT_DOUBLE_EQ(total.mass, m);
  EXPECT_LT((total.centre_of_gravity - first / m).norm(), 1e-12);
}

TEST(RigidBody, InertialForceSatisfiesLagrangesEquations) {
  const std::vector<RigidMass> cloud = point_cloud();
  const RigidBody body(combine(cloud));
  Vector6 q, v, a;
  q << 1.0, -2.0, 0.5, 0.2, -0.15, 0.7;
  v << 0.3, 0.1, -0.2, 0.05, -0.08, 0.12;
  a << -0.1, 0.2, 0.05, -0.02, 0.03, 0.04;
  // p(q, v) = dT/dv and dT/dq by central differences (T is quadratic in v, so dT/dv is exact to rounding).
  const auto momentum = [&](const Vector6& qq, const Vector6& vv) {
    Vector6 p;
    for (int i = 0; i < 6; ++i) {
      const double h = 1e-4;
      Vector6 vp = vv, vm = vv;
      vp[i] += h;
      vm[i] -= h;
      p[i] = (kinetic_energy(cloud, qq, vp) - kinetic_energy(cloud, qq, vm)) / (2 * h);
    }
    return p;
  };
  const double h = 1e-5;
  const Vector6 dp_dt = (momentum(q + h * v, v + h * a) - momentum(q - h * v, v - h * a)) / (2 * h);
  Vector6 dT_dq;
  for (int i = 0; i < 6; ++i) {
    Vector6 qp = q, qm = q;
    qp[i] += h;
    qm[i] -= h;
    dT_dq[i] = (kinetic_energy(cloud, qp, v) - kinetic_energy(cloud, qm, v)) / (2 * h);
  }
  const Vector6 lagrange = dp_dt - dT_dq;
  const Vector6 ours = body.residual<double>(0.0, q, v, a);
  EXPECT_LT((ours - lagrange).cwiseAbs().maxCoeff() / lagrange.cwiseAbs().maxCoeff(), 1e-6)
      << "ours " << ours.transpose() << "\nLagrange " << lagrange.transpose();
}

TEST(RigidBody, GravityIsMinusTheGradientOfThePotential) {
  const MassProperties mp = combine(point_cloud());
  const GravityLoad gravity(mp, 9.80665);
  Vector6 q;
  q << 1.0, -2.0, 0.5, 0.2, -0.15, 0.7;
  const Vector6 zero = Vector6::Zero();
  const Vector6 Q = gravity.generalized_force(0.0, BodyMotion<double>::from_coordinates(q, zero, zero));
  const auto potential = [&](const Eigen::VectorXd& x) {
    const BodyMotion<double> m = BodyMotion<double>::from_coordinates(Vector6(x), zero, zero);
    Eigen::VectorXd V(1);
    V[0] = mp.mass * 9.80665 * m.point_position(mp.centre_of_gravity).z();
    return V;
  };
  EXPECT_LT(testing::relative_difference(Q.transpose(), -testing::central_difference(potential, q)), 1e-8);
}

// J = c_q dR/dq + c_v dR/dv + c_a dR/da from one dual pass, against central differences of the residual.
TEST(RigidBody, DualJacobianMatchesFiniteDifferences) {
  RigidBody body(combine(point_cloud()));
  body.add_load(std::make_unique<GravityLoad>(body.mass_properties(), 9.80665));
  Vector6 q, v, a;
  q << 1.0, -2.0, 0.5, 0.2, -0.15, 0.7;
  v << 0.3, 0.1, -0.2, 0.05, -0.08, 0.12;
  a << -0.1, 0.2, 0.05, -0.02, 0.03, 0.04;
  for (int which = 0; which < 3; ++which) {
    Vec6<BodyDual> qd, vd, ad;
    for (int j = 0; j < 6; ++j) {
      qd[j] = BodyDual(q[j]);
      vd[j] = BodyDual(v[j]);
      ad[j] = BodyDual(a[j]);
      (which == 0 ? qd : which == 1 ? vd : ad)[j].d[j] = 1.0;
    }
    const Vec6<BodyDual> rd = body.residual<BodyDual>(0.0, qd, vd, ad);
    Eigen::MatrixXd J(6, 6);
    for (int i = 0; i < 6; ++i) J.row(i) = rd[i].d.transpose();
    const auto f = [&](const Eigen::VectorXd& x) -> Eigen::VectorXd {
      Vector6 qq = q, vv = v, aa = a;
      (which == 0 ? qq : which == 1 ? vv : aa) = x;
      return body.residual<double>(0.0, qq, vv, aa);
    };
    const Vector6 x = which == 0 ? q : which == 1 ? v : a;
    EXPECT_LT(testing::relative_difference(J, testing::central_difference(f, x)), 1e-7) << "block " << which;
  }
}

}  // namespace
}  // namespace floatdyn

namespace floatdyn {
namespace {

// Q = -C v - K (q - q0) and its exact derivatives -K, -C.
TEST(LinearLoad, GeneralisedForceAndJacobian) {
  Matrix6 C = Matrix6::Random(), K = Matrix6::Random();
  Vector6 q0 = Vector6::Random(), q = Vector6::Random(), v = Vector6::Random();
  const LinearLoad load("linear", C, K, q0);
  const Vector6 Q = load.generalized_force(0.0, BodyMotion<double>::from_coordinates(q, v, Vector6::Zero()));
  EXPECT_LT((Q - (-C * v - K * (q - q0))).norm(), 1e-12);
  Vec6<BodyDual> qd = q.cast<BodyDual>(), vd = v.cast<BodyDual>();
  for (int j = 0; j < 6; ++j) {
    qd[j].d[j] = 1.0;
    vd[j].d[j] = 2.0;  // seeded as c_q = 1, c_v = 2: the derivative is -(K + 2 C)
  }
  const Vec6<BodyDual> Qd =
      load.generalized_force(0.0, BodyMotion<BodyDual>::from_coordinates(qd, vd, Vec6<BodyDual>::Zero()));
  Matrix6 J;
  for (int i = 0; i < 6; ++i) J.row(i) = Qd[i].d.transpose();
  EXPECT_LT((J + K + 2.0 * C).norm(), 1e-12);
}

}  // namespace
}  // namespace floatdyn
