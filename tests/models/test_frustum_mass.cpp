// Mass properties of frustums (models/structure/frustum_mass.hpp) against closed forms: a thick-walled tube, a solid
// cone (the centroid a quarter of the height up, the tabulated moments of inertia), and invariance of the inertia
// tensor under rotating and moving the body.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "models/structure/frustum_mass.hpp"

namespace floatdyn {
namespace {

constexpr double pi = std::numbers::pi;

// A tube of outer radius R, inner radius r, length L along z from z0: m = rho pi (R^2 - r^2) L,
// I_zz = m (R^2 + r^2) / 2, I_xx = I_yy = m (3 (R^2 + r^2) + L^2) / 12 about its centre.
TEST(FrustumMass, HollowCylinderMatchesClosedForm) {
  const double rho = 7850.0, R = 6.0, r = 5.94, L = 26.0, z0 = -14.0;
  const Vector3 a(28.868, 0.0, z0), b(28.868, 0.0, z0 + L);
  const MassProperties p = (solid_frustum(rho, a, b, 2 * R, 2 * R) - solid_frustum(rho, a, b, 2 * r, 2 * r)).properties();
  const double m = rho * pi * (R * R - r * r) * L;
  EXPECT_NEAR(p.mass / m, 1.0, 1e-12);
  EXPECT_NEAR((p.centre_of_gravity - Vector3(28.868, 0.0, z0 + L / 2)).norm(), 0.0, 1e-10);
  EXPECT_NEAR(p.inertia_about_cog(2, 2) / (m * (R * R + r * r) / 2), 1.0, 1e-10);
  EXPECT_NEAR(p.inertia_about_cog(0, 0) / (m * (3 * (R * R + r * r) + L * L) / 12), 1.0, 1e-10);
  EXPECT_NEAR(p.inertia_about_cog(1, 1) / (m * (3 * (R * R + r * r) + L * L) / 12), 1.0, 1e-10);
  EXPECT_NEAR(p.inertia_about_cog(0, 1), 0.0, 1e-6 * m);
}

// A solid cone of base radius r and height h: V = pi r^2 h / 3, centroid h / 4 above the base, I_axis = 3/10 m r^2,
// I_transverse about the centroid = 3/80 m (4 r^2 + h^2).
TEST(FrustumMass, SolidConeMatchesClosedForm) {
  const double rho = 1025.0, r = 3.0, h = 7.0;
  const MassProperties p = solid_frustum(rho, Vector3(0, 0, 1), Vector3(0, 0, 1 + h), 2 * r, 0.0).properties();
  const double m = rho * pi * r * r * h / 3.0;
  EXPECT_NEAR(p.mass / m, 1.0, 1e-12);
  EXPECT_NEAR(p.centre_of_gravity.z(), 1.0 + h / 4.0, 1e-12);
  EXPECT_NEAR(p.inertia_about_cog(2, 2) / (0.3 * m * r * r), 1.0, 1e-12);
  EXPECT_NEAR(p.inertia_about_cog(0, 0) / (3.0 / 80.0 * m * (4 * r * r + h * h)), 1.0, 1e-12);
}

// The same frustum along z and along a tilted axis: I_tilted = Q I Q^T for the rotation Q between them, and the
// centre moves with it.
TEST(FrustumMass, InertiaRotatesWithTheBody) {
  const double rho = 7850.0, da = 24.0, db = 12.0, L = 6.0;
  const MassProperties upright = solid_frustum(rho, Vector3::Zero(), Vector3(0, 0, L), da, db).properties();
  const Matrix3 Q = (Eigen::AngleAxisd(0.7, Vector3(1, 2, 0.5).normalized())).toRotationMatrix();
  const Vector3 shift(3.25, -1.0, -16.2);
  const MassProperties tilted = solid_frustum(rho, shift, shift + Q * Vector3(0, 0, L), da, db).properties();
  EXPECT_NEAR(tilted.mass / upright.mass, 1.0, 1e-12);
  EXPECT_NEAR((tilted.centre_of_gravity - (shift + Q * upright.centre_of_gravity)).norm(), 0.0, 1e-10);
  EXPECT_NEAR((tilted.inertia_about_cog - Q * upright.inertia_about_cog * Q.transpose()).norm() /
                  upright.inertia_about_cog.norm(), 0.0, 1e-12);
}

}  // namespace
}  // namespace floatdyn
