// User-given linear generalised damping and stiffness: Q = -C v - K (q - q_0) (units of the coordinates:
// N/m, N s/m for translations, N m/rad, N m s/rad for rotations; off-diagonal terms mix them).
#pragma once

#include <string>

#include "models/structure/body_load.hpp"

namespace floatdyn {

class LinearLoad : public BodyLoadFor<LinearLoad> {
 public:
  LinearLoad(std::string name, const Matrix6& damping, const Matrix6& stiffness,
             const Vector6& reference = Vector6::Zero())
      : name_(std::move(name)), damping_(damping), stiffness_(stiffness), reference_(reference) {}
  std::string name() const override { return name_; }

  template <class T>
  Vec6<T> evaluate(double /*t*/, const BodyMotion<T>& m) const {
    const Vec6<T> dq = m.coordinates - reference_.cast<T>();
    return -(damping_.cast<T>() * m.rates) - stiffness_.cast<T>() * dq;
  }

 private:
  std::string name_;
  Matrix6 damping_;
  Matrix6 stiffness_;
  Vector6 reference_;
};

}  // namespace floatdyn
