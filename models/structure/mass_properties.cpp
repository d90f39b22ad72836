#include "models/structure/mass_properties.hpp"

namespace floatdyn {

Matrix3 MassProperties::inertia_about_origin() const {
  const Vector3& c = centre_of_gravity;
  return inertia_about_cog + mass * (c.squaredNorm() * Matrix3::Identity() - c * c.transpose());
}

Matrix6 MassProperties::mass_matrix() const {
  const Vector3& c = centre_of_gravity;
  Matrix3 cross;
  cross << 0.0, -c.z(), c.y(), c.z(), 0.0, -c.x(), -c.y(), c.x(), 0.0;
  Matrix6 M = Matrix6::Zero();
  M.topLeftCorner<3, 3>() = mass * Matrix3::Identity();
  M.topRightCorner<3, 3>() = -mass * cross;
  M.bottomLeftCorner<3, 3>() = mass * cross;
  M.bottomRightCorner<3, 3>() = inertia_about_origin();
  return M;
}

MassProperties combine(const std::vector<RigidMass>& masses) {
  MassProperties total;
  Vector3 first_moment = Vector3::Zero();
  Matrix3 inertia_origin = Matrix3::Zero();
  for (const RigidMass& m : masses) {
    total.mass += m.properties.mass;
    first_moment += m.properties.mass * m.properties.centre_of_gravity;
    inertia_origin += m.properties.inertia_about_origin();
  }
  if (total.mass <= 0.0) return total;
  total.centre_of_gravity = first_moment / total.mass;
  const Vector3& c = total.centre_of_gravity;
  total.inertia_about_cog =
      inertia_origin - total.mass * (c.squaredNorm() * Matrix3::Identity() - c * c.transpose());
  return total;
}

}  // namespace floatdyn
