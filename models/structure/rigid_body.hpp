// A rigid body in six coordinates (body_motion.hpp) with its mass properties and the loads acting on it.
//
// Equations of motion (d'Alembert, projected on the generalised coordinates):
//
//     R(t, q, v, a) = G^T [F_in; M_in] - sum_k Q_k(t, q, v, a) = 0,     G = diag(I, E)
//     F_in = m (x'' + alpha x c + omega x (omega x c)),                  c = R c_b (N)
//     M_in = m c x x'' + I_O alpha + omega x (I_O omega),                I_O = R I_O,b R^T (N m)
//
// about the reference point O, with c_b the body-frame centre of gravity and I_O,b the inertia about O.
// Gravity and hydrodynamic added mass enter as loads (the latter through the strip accelerations), so M(q)
// need not be formed. G^T makes the rotational rows Lagrange's equations in the Tait-Bryan angles.
#pragma once

#include <memory>
#include <vector>

#include "models/structure/body_load.hpp"
#include "models/structure/mass_properties.hpp"

namespace floatdyn {

class RigidBody {
 public:
  explicit RigidBody(MassProperties properties);

  const MassProperties& mass_properties() const { return properties_; }
  void add_load(std::unique_ptr<BodyLoad> load) { loads_.push_back(std::move(load)); }
  const std::vector<std::unique_ptr<BodyLoad>>& loads() const { return loads_; }

  // G^T [F_in; M_in] (see above).
  template <class T>
  Vec6<T> inertial_force(const BodyMotion<T>& m) const {
    const Vec3<T> c = m.rotation * properties_.centre_of_gravity.cast<T>();
    const Mat3<T> I_O = m.rotation * inertia_origin_.cast<T>() * m.rotation.transpose();
    const Vec3<T> force =
        properties_.mass * (m.acceleration + m.alpha.cross(c) + m.omega.cross(m.omega.cross(c)));
    const Vec3<T> moment = properties_.mass * c.cross(m.acceleration) + I_O * m.alpha +
                           m.omega.cross(I_O * m.omega);
    return m.generalized_wrench(force, moment);
  }

  // R(t, q, v, a) for T = double, or its directional derivatives for T = BodyDual.
  template <class T>
  Vec6<T> residual(double t, const Vec6<T>& q, const Vec6<T>& v, const Vec6<T>& a) const {
    const BodyMotion<T> m = BodyMotion<T>::from_coordinates(q, v, a);
    Vec6<T> r = inertial_force(m);
    for (const auto& load : loads_) r -= load->generalized_force(t, m);
    return r;
  }

 private:
  MassProperties properties_;
  Matrix3 inertia_origin_;
  std::vector<std::unique_ptr<BodyLoad>> loads_;
};

}  // namespace floatdyn
