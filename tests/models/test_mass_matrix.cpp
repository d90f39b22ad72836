// The rigid-body mass matrix about the origin (MassProperties::mass_matrix).
//
// Independent value: the kinetic energy of the body for a generalised velocity (u, w), computed from its
// definition, (1/2) m |u + w x c|^2 + (1/2) w^T I_G w + ... = (1/2) m |u|^2 + m u . (w x c) + (1/2) w^T I_O w,
// must equal (1/2) qdot^T M qdot for any qdot.
#include <gtest/gtest.h>

#include <random>

#include "models/structure/mass_properties.hpp"

namespace floatdyn {

TEST(MassMatrix, KineticEnergyOfAnyVelocity) {
  MassProperties p;
  p.mass = 1.4e7;
  p.centre_of_gravity = Vector3(0.3, -0.2, -9.9);
  p.inertia_about_cog << 1.1e10, 2.0e7, -3.0e7, 2.0e7, 1.2e10, 1.0e7, -3.0e7, 1.0e7, 1.3e10;
  const Matrix6 M = p.mass_matrix();
  EXPECT_LT((M - M.transpose()).cwiseAbs().maxCoeff(), 1e-6);
  std::mt19937_64 random(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int n = 0; n < 5; ++n) {
    Vector6 qdot;
    for (int i = 0; i < 6; ++i) qdot[i] = u(random);
    const Vector3 v = qdot.head<3>(), w = qdot.tail<3>();
    const Vector3 v_g = v + w.cross(p.centre_of_gravity);  // velocity of the centre of gravity
    const double energy = 0.5 * p.mass * v_g.squaredNorm() + 0.5 * w.dot(p.inertia_about_cog * w);
    EXPECT_NEAR(0.5 * qdot.dot(M * qdot), energy, 1e-12 * energy);
  }
  EXPECT_NEAR(M(0, 4), p.mass * p.centre_of_gravity.z(), 1e-6);  // m z_g
}

}  // namespace floatdyn
