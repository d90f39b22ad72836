// Hydrodynamic and hydrostatic loads on a structure element that may cross the water surface (issue 13): a column,
// a tower base or an inclined brace of a flexible platform, cut at the instantaneous incident-wave surface as the
// platform's strips are (member_loads.hpp, MODEL §2.1-2.5).
//
// The element is a sealed cylinder of outer diameter D (m) on the chord from node A (x_A) to node B (x_B), reference
// length L (m), axis e = (x_B - x_A) / l, l = |x_B - x_A|. Its wetted part runs along the chord from s_low to s_high
// (fractions of the way from A to B): the whole chord when both ends are below the surface, nothing when both are
// above, else from the low end to the crossing s* of surface_crossing.hpp. With the wetted fraction f = s_high - s_low,
// its centre s_c = (s_low + s_high) / 2 at x_c = x_A + s_c (x_B - x_A), V_w = pi D^2 / 4 f L, the flow u, u' at x_c,
// the chord's velocity and acceleration there x'_c = (1 - s_c) x'_A + s_c x'_B (x''_c likewise), w = u - x'_c,
// w_n = P w, w_t = E w (E = e e^T, P = I - E):
//
//   F = rho V_w [(1 + Ca) P u' + (1 + CaAx) E u'] - rho V_w (Ca P + CaAx E) x''_c          Froude-Krylov, added mass
//     + 1/2 rho Cd D f L |w_n| w_n + 1/2 rho CdAx pi D f L |w_t| w_t                          drag
//     + rho g V_w e_z                                                                        buoyancy       (N)
//
// acting at x_c, so it is shared by the lever rule, F_A = (1 - s_c) F and F_B = s_c F (their resultant and moment
// are F's at x_c). While the surface cuts the element, its waterplane adds the moment of a cylinder cut obliquely,
// M = rho g (pi D^4 / 64) (e_up x e_z) (e_up: e oriented upwards; the platform's strips have the same), a world
// moment at the crossing shared by the lever rule too, M_A = (1 - s*) M and M_B = s* M, on the nodes' rotations: so
// as the surface passes a node from one element to the next, the moment stays on that node (a couple of forces on
// each element's own two nodes would jump there). All of it is continuous as the surface passes a node (for
// elements in line; a kink between two elements turns M with e_up), and zero on a dry element. T is double or a
// dual number (the exact partials through the crossing, the lever and the flow).
#pragma once

#include <cmath>
#include <numbers>

#include "models/common/vec.hpp"
#include "models/hydro/quadratic_drag.hpp"
#include "models/hydro/surface_crossing.hpp"
#include "models/mooring/line_type.hpp"
#include "models/waves/sea_state.hpp"

namespace floatdyn {

template <class T>
struct PiercingElementLoad {
  Vec3<T> force_a = Vec3<T>::Zero(), force_b = Vec3<T>::Zero();    // N, on nodes A and B
  Vec3<T> moment_a = Vec3<T>::Zero(), moment_b = Vec3<T>::Zero();  // N m, world, on nodes A and B (waterplane)
  T wetted_fraction = T(0.0);                                     // f
};

// The loads above on an element with coefficients c (diameter D, added_mass_normal Ca, added_mass_tangential CaAx,
// drag_normal Cd, drag_tangential CdAx), reference length L (m), in the sea at time t (s).
template <class T>
PiercingElementLoad<T> surface_piercing_element_load(const LineType& c, double L, const SeaState& sea, double t,
                                                     const Vec3<T>& xa, const Vec3<T>& xb, const Vec3<T>& va,
                                                     const Vec3<T>& vb, const Vec3<T>& aa, const Vec3<T>& ab) {
  using std::sqrt;
  PiercingElementLoad<T> out;
  const double ha = value_of(height_above_surface(sea, xa, t)), hb = value_of(height_above_surface(sea, xb, t));
  if (ha > 0.0 && hb > 0.0) return out;  // dry
  const bool crosses = (ha > 0.0) != (hb > 0.0);
  T s_low = T(0.0), s_high = T(1.0), s_cross = T(0.0);
  if (crosses) {
    s_cross = surface_crossing(sea, xa, xb, ha, hb, t);
    if (ha <= hb) s_high = s_cross;  // A is under water
    else s_low = s_cross;
  }
  const T f = s_high - s_low, sc = 0.5 * (s_low + s_high);
  const Vec3<T> d = xb - xa;
  const T l = sqrt(d.dot(d));
  const Vec3<T> e = d / l;
  const auto axial = [&e](const Vec3<T>& y) -> Vec3<T> { return e * e.dot(y); };
  const Vec3<T> centre = xa + d * sc;
  const FlowAt<T> flow = sea.flow(centre, t);
  const Vec3<T> velocity = va * (T(1.0) - sc) + vb * sc;
  const Vec3<T> acceleration = aa * (T(1.0) - sc) + ab * sc;
  const double rho = sea.rho();
  const T volume = T(c.area() * L) * f;  // m^3, V_w
  const double ca = c.added_mass_normal, ca_ax = c.added_mass_tangential;

  const Vec3<T> du_t = axial(flow.acceleration), du_n = flow.acceleration - du_t;
  const Vec3<T> dv_t = axial(acceleration), dv_n = acceleration - dv_t;
  Vec3<T> force = (rho * volume) * (T(1.0 + ca) * du_n + T(1.0 + ca_ax) * du_t - T(ca) * dv_n - T(ca_ax) * dv_t);
  const Vec3<T> w = flow.velocity - velocity;
  const Vec3<T> w_t = axial(w), w_n = w - w_t;
  const double drag_normal = 0.5 * rho * c.drag_normal * c.diameter * L;                       // kg/m
  const double drag_axial = 0.5 * rho * c.drag_tangential * std::numbers::pi * c.diameter * L;  // kg/m
  force += (drag_normal * f) * signed_square(w_n);
  force += (drag_axial * f) * signed_square(w_t);
  force.z() += rho * sea.g() * volume;
  out.force_a = force * (T(1.0) - sc);
  out.force_b = force * sc;
  out.wetted_fraction = f;
  if (crosses) {
    const Vec3<T> e_up = value_of(e.z()) >= 0.0 ? e : Vec3<T>(-e);
    const double second_moment = std::numbers::pi * std::pow(c.diameter, 4) / 64.0;  // m^4
    const Vec3<T> moment = T(rho * sea.g() * second_moment) * e_up.cross(Vec3<T>(T(0.0), T(0.0), T(1.0)));
    out.moment_a = moment * (T(1.0) - s_cross);
    out.moment_b = moment * s_cross;
  }
  return out;
}

}  // namespace floatdyn
