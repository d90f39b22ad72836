// Weight of the rigid masses: F = -m g e_z at the centre of gravity (N).
#pragma once

#include "models/structure/body_load.hpp"
#include "models/structure/mass_properties.hpp"

namespace floatdyn {

class GravityLoad : public BodyLoadFor<GravityLoad> {
 public:
  GravityLoad(const MassProperties& properties, double g)
      : weight_(properties.mass * g), cog_(properties.centre_of_gravity) {}
  std::string name() const override { return "gravity"; }

  template <class T>
  Vec6<T> evaluate(double /*t*/, const BodyMotion<T>& m) const {
    const Vec3<T> force(T(0.0), T(0.0), T(-weight_));
    return m.generalized_force(m.point_position(cog_), force);
  }

 private:
  double weight_;  // N
  Vector3 cog_;    // m, body frame
};

}  // namespace floatdyn
