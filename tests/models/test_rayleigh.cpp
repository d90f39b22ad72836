// Rayleigh damping (MODEL Eq. 5-6).
//
// Independent values: hand-computed coefficients; the modal damping ratios of a 2-DOF system from its
// generalised eigenproblem K phi = w^2 M phi (Eigen's solver), z_i = phi_i^T C phi_i / (2 w_i phi_i^T M phi_i).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <stdexcept>

#include <Eigen/Eigenvalues>

#include "models/common/vec.hpp"
#include "models/structure/rayleigh_damping.hpp"

namespace floatdyn {

TEST(Rayleigh, HandComputedCoefficients) {
  // w1 = 1, w2 = 2, z1 = z2 = 0.05: alpha = 4 (0.1 - 0.05) / 3, beta = 2 (0.1 - 0.05) / 3.
  const RayleighCoefficients c = rayleigh_coefficients(1.0, 0.05, 2.0, 0.05);
  EXPECT_NEAR(c.alpha, 0.2 / 3.0, 1e-16);
  EXPECT_NEAR(c.beta, 0.1 / 3.0, 1e-16);
  // Order of the two targets does not matter.
  const RayleighCoefficients r = rayleigh_coefficients(2.0, 0.05, 1.0, 0.05);
  EXPECT_NEAR(r.alpha, c.alpha, 1e-16);
  EXPECT_NEAR(r.beta, c.beta, 1e-16);
  // Pure stiffness-proportional: z1 / w1 = z2 / w2 gives alpha = 0, beta = 2 z / w.
  const RayleighCoefficients s = rayleigh_coefficients(0.5, 0.01, 1.5, 0.03);
  EXPECT_NEAR(s.alpha, 0.0, 1e-17);
  EXPECT_NEAR(s.beta, 0.04, 1e-16);
  // z1 w2 < z2 w1: alpha < 0, negative damping below sqrt(-alpha / beta).
  const RayleighCoefficients n = rayleigh_coefficients(0.24, 0.02, 0.36, 0.05);
  EXPECT_LT(n.alpha, 0.0);
  EXPECT_LT(rayleigh_damping_ratio(n, 0.5 * std::sqrt(-n.alpha / n.beta)), 0.0);
}

TEST(Rayleigh, ReproducesTheTargetsOfTheFormula) {
  for (const auto& [w1, z1, w2, z2] : {std::array<double, 4>{0.36, 0.02, 0.23, 0.05},
                                       std::array<double, 4>{1.3, 0.08, 7.0, 0.01},
                                       std::array<double, 4>{2.0, 0.0, 3.0, 0.04}}) {
    const RayleighCoefficients c = rayleigh_coefficients(w1, z1, w2, z2);
    EXPECT_NEAR(rayleigh_damping_ratio(c, w1), z1, 1e-15);
    EXPECT_NEAR(rayleigh_damping_ratio(c, w2), z2, 1e-15);
  }
}

// A 2-DOF chain (masses 3 and 1.5 kg, springs 400 and 250 N/m): the damping matrix built from its two
// natural frequencies gives each mode its target ratio and leaves the modes uncoupled.
TEST(Rayleigh, ModalDampingOfATwoDofSystem) {
  Eigen::Matrix2d m, k;
  m << 3.0, 0.0, 0.0, 1.5;
  k << 650.0, -250.0, -250.0, 250.0;
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix2d> modes(k, m);
  ASSERT_EQ(modes.info(), Eigen::Success);
  const double w1 = std::sqrt(modes.eigenvalues()[0]), w2 = std::sqrt(modes.eigenvalues()[1]);
  const double z1 = 0.02, z2 = 0.07;
  const Eigen::Matrix2d c = rayleigh_damping(rayleigh_coefficients(w1, z1, w2, z2), m, k);
  const Eigen::Matrix2d phi = modes.eigenvectors();
  const Eigen::Matrix2d modal = phi.transpose() * c * phi;  // phi^T M phi = I
  EXPECT_NEAR(modal(0, 0) / (2.0 * w1), z1, 1e-14);
  EXPECT_NEAR(modal(1, 1) / (2.0 * w2), z2, 1e-14);
  EXPECT_NEAR(modal(0, 1), 0.0, 1e-12 * modal.norm());

  // 6x6: C = alpha M + beta K entry by entry.
  Matrix6 m6 = Matrix6::Identity() * 2.0e7, k6 = Matrix6::Zero();
  m6(0, 4) = m6(4, 0) = -1.5e8;
  k6.diagonal() << 7.0e4, 7.0e4, 3.8e6, 4.0e8, 4.0e8, 9.0e7;
  const RayleighCoefficients rc = rayleigh_coefficients(0.36, 0.02, 0.23, 0.05);
  const Matrix6 c6 = rayleigh_damping(rc, m6, k6);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) EXPECT_EQ(c6(i, j), rc.alpha * m6(i, j) + rc.beta * k6(i, j));
}

TEST(Rayleigh, RejectsBadTargets) {
  EXPECT_THROW(rayleigh_coefficients(1.0, 0.05, 1.0, 0.05), std::invalid_argument);
  EXPECT_THROW(rayleigh_coefficients(0.0, 0.05, 1.0, 0.05), std::invalid_argument);
  EXPECT_THROW(rayleigh_coefficients(1.0, -0.05, 2.0, 0.05), std::invalid_argument);
  EXPECT_THROW(rayleigh_damping_ratio({0.1, 0.1}, 0.0), std::invalid_argument);
}

}  // namespace floatdyn
