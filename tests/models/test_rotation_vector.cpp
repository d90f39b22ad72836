// Rotation vectors (rotation_vector.hpp): exp and log inverse to each other on both sides of the series
// switch; the tangent T against central differences of exp (dR R^T = skew(T dpsi)); T^-1 T = I;
// T' psi' against central differences of T psi' along psi(t); dual derivatives of log at the identity.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

#include "models/structure/rotation_vector.hpp"

namespace floatdyn {
namespace {

const Vector3 axis = Vector3(0.3, -0.5, 0.8).normalized();

// Rotation vectors of several sizes, from tiny (series) to 3 rad (closed forms).
std::vector<Vector3> samples() {
  return {axis * 1e-9, axis * 1e-3, axis * 0.3, axis * 0.49, axis * 0.51, axis * 1.2, axis * 2.5, axis * 3.0,
          Vector3(0.7, 1.1, -0.4)};
}

TEST(RotationVector, ExpIsARotationAndLogInvertsIt) {
  for (const Vector3& psi : samples()) {
    const Matrix3 R = rotation_from_vector<double>(psi);
    EXPECT_LT((R.transpose() * R - Matrix3::Identity()).norm(), 1e-15);
    EXPECT_NEAR(R.determinant(), 1.0, 1e-15);
    // The axis is invariant, and the angle is the angle: R e = e cos a + (n x e) sin a for e normal to n.
    const double a = psi.norm();
    const Vector3 n = psi / a;
    const Vector3 e = n.cross(Vector3(1.0, 0.0, 0.0)).normalized();
    EXPECT_LT((R * n - n).norm(), 1e-15);
    EXPECT_LT((R * e - (e * std::cos(a) + n.cross(e) * std::sin(a))).norm(), 1e-15);
    // Near a = pi the logarithm from sin a loses digits as 1 / sin a (the header's stated limit).
    const double log_tolerance = 2e-15 * (1.0 + a) / std::min(1.0, std::sin(a) / std::sin(0.1));
    EXPECT_LT((rotation_vector_of<double>(R) - psi).norm(), log_tolerance) << a;
  }
}

TEST(RotationVector, TangentIsTheDerivativeOfExp) {
  for (const Vector3& psi : samples()) {
    const Matrix3 T = rotation_tangent<double>(psi);
    const Matrix3 R = rotation_from_vector<double>(psi);
    for (int j = 0; j < 3; ++j) {
      const double h = 1e-6;
      Vector3 p = psi, m = psi;
      p[j] += h;
      m[j] -= h;
      const Matrix3 dR = (rotation_from_vector<double>(p) - rotation_from_vector<double>(m)) / (2.0 * h);
      const Vector3 spin = vee<double>(dR * R.transpose());
      EXPECT_LT((spin - T.col(j)).norm(), 1e-9) << psi.transpose();
    }
    EXPECT_LT((rotation_tangent_inverse<double>(psi) * T - Matrix3::Identity()).norm(), 1e-14) << psi.transpose();
  }
}

TEST(RotationVector, TangentRateIsTheTimeDerivativeOfT) {
  const Vector3 rate(0.4, -1.3, 0.9);
  for (const Vector3& psi : samples()) {
    const double h = 1e-6;
    const Vector3 numeric =
        (rotation_tangent<double>(psi + h * rate) - rotation_tangent<double>(psi - h * rate)) / (2.0 * h) * rate;
    EXPECT_LT((rotation_tangent_rate_times<double>(psi, rate) - numeric).norm(), 1e-8) << psi.transpose();
  }
}

TEST(RotationVector, DualLogAtTheIdentityGivesTheSpin) {
  // R(t) = exp(t w) R0 with R0 = I: d log(R)/dt = w at t = 0, exactly through the series branch.
  using D = Dual<1>;
  const Vector3 w(0.2, -0.7, 1.1);
  Vec3<D> psi;
  for (int i = 0; i < 3; ++i) psi[i] = D(0.0, Eigen::Matrix<double, 1, 1>(w[i]));
  const Vec3<D> back = rotation_vector_of<D>(rotation_from_vector<D>(psi));
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(back[i].v, 0.0);
    EXPECT_NEAR(back[i].d[0], w[i], 1e-15);
  }
}

}  // namespace
}  // namespace floatdyn
