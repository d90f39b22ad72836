// A load on a rigid body, as a generalised force Q (6) on its coordinates: the translational part is the
// world force (N), the rotational part E^T M (N m per rad/s of angle rate; see body_motion.hpp).
//
// Each load is written once as a template `evaluate<T>(t, motion)`; BodyLoadFor<Derived> provides the two
// virtual entry points: double for the residual and BodyDual for its exact Jacobian.
#pragma once

#include <string>

#include "models/structure/body_motion.hpp"

namespace floatdyn {

class BodyLoad {
 public:
  virtual ~BodyLoad() = default;
  virtual std::string name() const = 0;
  virtual Vector6 generalized_force(double t, const BodyMotion<double>& motion) const = 0;
  virtual Vec6<BodyDual> generalized_force(double t, const BodyMotion<BodyDual>& motion) const = 0;
};

template <class Derived>
class BodyLoadFor : public BodyLoad {
 public:
  Vector6 generalized_force(double t, const BodyMotion<double>& motion) const final {
    return static_cast<const Derived&>(*this).template evaluate<double>(t, motion);
  }
  Vec6<BodyDual> generalized_force(double t, const BodyMotion<BodyDual>& motion) const final {
    return static_cast<const Derived&>(*this).template evaluate<BodyDual>(t, motion);
  }
};

}  // namespace floatdyn
