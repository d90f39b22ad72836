// The quadratic drag law's velocity term |w| w (m^2/s^2), for Morison drag 1/2 rho Cd A |w| w on a strip or an
// element (member_loads.hpp, surface_piercing_element.hpp).
#pragma once

#include <cmath>

#include "models/common/dual.hpp"
#include "models/common/vec.hpp"

namespace floatdyn {

// |w| w, with the derivative's limit 0 at w = 0 (sqrt would give 0/0 there). T is double or a dual number.
template <class T>
Vec3<T> signed_square(const Vec3<T>& w) {
  using std::sqrt;
  const T n2 = w.squaredNorm();
  if (!(value_of(n2) > 0.0)) return Vec3<T>::Zero();
  return sqrt(n2) * w;
}

}  // namespace floatdyn
