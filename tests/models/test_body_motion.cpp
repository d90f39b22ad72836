// Rigid-body kinematics against finite differences in time, and generalised forces against virtual work.
#include <gtest/gtest.h>

#include "models/structure/body_motion.hpp"
#include "tests/support/finite_difference.hpp"

namespace floatdyn {
namespace {

// A smooth trajectory q(t) with all six coordinates moving.
Vector6 trajectory(double t) {
  Vector6 q;
  q << 1.0 + 0.3 * std::sin(0.7 * t), -0.5 * t, 0.2 * std::cos(1.1 * t), 0.15 * std::sin(0.9 * t),
      -0.1 + 0.2 * std::cos(0.4 * t), 0.8 * std::sin(0.3 * t);
  return q;
}

Vector6 derivative(const std::function<Vector6(double)>& f, double t, double h = 1e-5) {
  return (f(t + h) - f(t - h)) / (2.0 * h);
}

BodyMotion<double> motion_at(double t) {
  const auto dq = [](double s) { return derivative(trajectory, s); };
  return BodyMotion<double>::from_coordinates(trajectory(t), dq(t), derivative(dq, t, 1e-4));
}

TEST(BodyMotion, RotationIsProperOrthogonal) {
  const Matrix3 R = rotation_matrix<double>(Vector3(0.3, -0.2, 1.4));
  EXPECT_LT((R * R.transpose() - Matrix3::Identity()).norm(), 1e-14);
  EXPECT_NEAR(R.determinant(), 1.0, 1e-14);
}

TEST(BodyMotion, AngularVelocityMatchesRotationRate) {
  // [omega]x = R' R^T, with R' by central differences along the trajectory.
  const double t = 0.8, h = 1e-6;
  const auto R = [](double s) { return rotation_matrix<double>(Vector3(trajectory(s).tail<3>())); };
  const Matrix3 W = (R(t + h) - R(t - h)) / (2.0 * h) * R(t).transpose();
  const BodyMotion<double> m = motion_at(t);
  EXPECT_NEAR(W(2, 1), m.omega.x(), 1e-8);
  EXPECT_NEAR(W(0, 2), m.omega.y(), 1e-8);
  EXPECT_NEAR(W(1, 0), m.omega.z(), 1e-8);
}

TEST(BodyMotion, PointVelocityAndAccelerationMatchFiniteDifferences) {
  const Vector3 p(12.0, -4.0, 7.5);
  const double t = 1.3, h = 1e-4;
  const auto position = [&](double s) { return motion_at(s).point_position(p); };
  const auto velocity = [&](double s) { return motion_at(s).point(p).velocity; };
  const PointMotion<double> pm = motion_at(t).point(p);
  EXPECT_LT((pm.velocity - (position(t + h) - position(t - h)) / (2 * h)).norm(), 1e-6);
  EXPECT_LT((pm.acceleration - (velocity(t + h) - velocity(t - h)) / (2 * h)).norm(), 1e-5);
}

TEST(BodyMotion, GeneralisedForceIsTheVirtualWorkOfTheForce) {
  // For a constant force F at body point p, Q_i = F . dr/dq_i.
  const Vector3 p(-3.0, 5.0, -14.0), F(1.0e5, -2.0e4, 3.0e5);
  const Vector6 q = trajectory(0.4);
  const Vector6 zero = Vector6::Zero();
  const BodyMotion<double> m = BodyMotion<double>::from_coordinates(q, zero, zero);
  const Vector6 Q = m.generalized_force(m.point_position(p), F);
  const auto work = [&](const Eigen::VectorXd& x) {
    const Vector6 qq = x;
    Eigen::VectorXd w(1);
    w[0] = F.dot(BodyMotion<double>::from_coordinates(qq, zero, zero).point_position(p));
    return w;
  };
  const Eigen::MatrixXd dW = testing::central_difference(work, q);
  EXPECT_LT(testing::relative_difference(Q.transpose(), dW), 1e-8);
}

}  // namespace
}  // namespace floatdyn
