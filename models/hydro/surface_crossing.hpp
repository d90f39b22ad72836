// Where a straight segment meets the instantaneous incident-wave surface eta(x, y, t): the platform's strips
// (member_loads.hpp) and the structure's surface-piercing elements (structure_hydrodynamics.hpp) are cut there.
//
//   h(p) = z - eta(x, y, t)                  height of a point above the surface (m)
//   s*: h(a + s* (b - a)) = 0, 0 < s* < 1    the crossing, as a fraction of the way from a to b
//
// For T a dual number the root carries its exact first derivatives with respect to a and b (and to whatever
// they depend on) by the implicit-function theorem: the root is found in double, then one Newton step is taken
// in T, s* - h_T(s*) / h_s(s*), which leaves the value and gives ds* = -dh / h_s.
#pragma once

#include <cmath>

#include "models/common/dual.hpp"
#include "models/common/vec.hpp"
#include "models/waves/sea_state.hpp"

namespace floatdyn {

template <class T>
T height_above_surface(const SeaState& sea, const Vec3<T>& p, double t) {
  return p.z() - sea.elevation(p.x(), p.y(), t);
}

// The root s* of h(a + s (b - a)) = 0 between ends of heights ha, hb (m) of opposite sign: Illinois regula falsi
// in double to rounding, then the Newton step in T.
template <class T>
T surface_crossing(const SeaState& sea, const Vec3<T>& a, const Vec3<T>& b, double ha, double hb, double t) {
  const Vector3 av = values_of(a), bv = values_of(b);
  const auto h = [&](double s) { return height_above_surface<double>(sea, av + (bv - av) * s, t); };
  double s0 = 0.0, s1 = 1.0, h0 = ha, h1 = hb, s = ha / (ha - hb);
  for (int k = 0; k < 60; ++k) {
    const double hs = h(s);
    if (std::abs(hs) <= 1e-14 * (1.0 + (bv - av).norm()) || s1 - s0 <= 1e-15) break;
    if ((hs > 0.0) == (h0 > 0.0)) {
      s0 = s;
      h0 = hs;
      h1 *= 0.5;  // Illinois: halve the retained end's value so the bracket shrinks from both sides
    } else {
      s1 = s;
      h1 = hs;
      h0 *= 0.5;
    }
    s = s0 - h0 * (s1 - s0) / (h1 - h0);
  }
  using D1 = Dual<1>;
  const Vec3<D1> along = av.cast<D1>() + (bv - av).cast<D1>() * D1::variable(s, 0);
  const double slope = height_above_surface<D1>(sea, along, t).d[0];
  const Vec3<T> point = a + (b - a) * s;
  return T(s) - height_above_surface<T>(sea, point, t) / slope;
}

}  // namespace floatdyn
