// Steady current: a horizontal velocity added to the wave velocity (no acceleration), MODEL §3.
#pragma once

#include <cmath>

#include "models/common/dual.hpp"
#include "models/common/vec.hpp"

namespace floatdyn {

class Current {
 public:
  Current() = default;  // none
  // U(z) = speed along heading (m/s, rad), at every depth.
  static Current uniform(double speed, double heading);
  // U(z) = U0 ((h + z) / h)^p, the power law of MODEL §3 with p = 1/7 by default; h the depth (m,
  // finite and > 0, else std::invalid_argument), U0 the surface speed (m/s).
  static Current power_law(double surface_speed, double heading, double depth, double exponent = 1.0 / 7.0);

  // Velocity (m/s) at height z (m); z above the SWL is taken as 0, z at or below the seabed gives 0
  // for the power law.
  template <class T>
  Vec3<T> velocity(const T& z) const {
    using std::pow;
    if (none()) return Vec3<T>::Zero();
    T speed(speed_);
    if (profile_ == Profile::power_law) {
      const T zc = value_of(z) > 0.0 ? T(0.0) : z;
      const T s = (zc + depth_) / depth_;  // (h + z) / h
      speed = value_of(s) > 0.0 ? T(pow(s, exponent_) * speed_) : T(0.0);
    }
    return Vec3<T>(speed * cos_b_, speed * sin_b_, T(0.0));
  }
  bool none() const { return profile_ == Profile::none || speed_ == 0.0; }

 private:
  enum class Profile { none, uniform, power_law };
  Profile profile_ = Profile::none;
  double speed_ = 0.0;     // m/s, uniform or surface speed
  double cos_b_ = 1.0;
  double sin_b_ = 0.0;
  double depth_ = 1.0;     // m
  double exponent_ = 0.0;  // power-law exponent p
};

}  // namespace floatdyn
