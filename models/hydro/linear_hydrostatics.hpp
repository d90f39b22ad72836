// Linear hydrostatics of a floating body from a potential-flow (BEM) solution, as HydroDyn applies a WAMIT
// .hst (issue 14):
//
//     Q = F_0 - C q                                                                      N, N m
//
// C the hydrostatic restoring matrix about the reference point (waterplane and buoyancy terms, not the
// weight: wamit_hydrostatics_file.hpp), q the body's coordinates from its mean position (q = 0), and
// F_0 the buoyancy of the mean position, rho g V_0 upwards at the centre of buoyancy (x_b, y_b):
// F_0 = [0, 0, rho g V_0, rho g V_0 y_b, -rho g V_0 x_b, 0]. Linear: the instantaneous wetted surface and
// the incident wave are not in it (the wave's pressure is the excitation's).
#pragma once

#include <string>

#include "models/structure/body_load.hpp"

namespace floatdyn {

class LinearHydrostatics : public BodyLoadFor<LinearHydrostatics> {
 public:
  LinearHydrostatics(const Matrix6& stiffness, const Vector6& mean_buoyancy)
      : stiffness_(stiffness), mean_buoyancy_(mean_buoyancy) {}
  std::string name() const override { return "linear_hydrostatics"; }

  const Matrix6& stiffness() const { return stiffness_; }
  const Vector6& mean_buoyancy() const { return mean_buoyancy_; }

  template <class T>
  Vec6<T> evaluate(double /*t*/, const BodyMotion<T>& m) const {
    return mean_buoyancy_.cast<T>() - stiffness_.cast<T>() * m.coordinates;
  }

 private:
  Matrix6 stiffness_;
  Vector6 mean_buoyancy_;
};

}  // namespace floatdyn
