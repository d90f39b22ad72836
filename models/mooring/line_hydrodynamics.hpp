// Morison loads on one truss element of a dynamic mooring line (MODEL §2.1 and §4), split into the
// parts normal and tangential to the element, with their partial derivatives.
//
// Element from node A (x_A) to node B (x_B): axis e = (x_B - x_A) / l, l = |x_B - x_A|, E = e e^T,
// P = I - E; unstretched length L, volume V = pi d^2 / 4 L. Undisturbed flow u, u' (m/s, m/s^2) at the
// midpoint (x_A + x_B) / 2; the element's velocity is the mean of its nodes', v_m = (x'_A + x'_B) / 2,
// the relative velocity w = u - v_m, with w_n = P w, w_t = E w. On the element (N):
//
//   F_FK = rho V [(1 + Can) P u' + (1 + Cat) E u']          Froude-Krylov (rho V u', the closed-element
//                                                            accounting of MODEL §2.4; buoyancy is in the
//                                                            line's weight in water) plus the fluid part
//                                                            rho V Ca u' of the added-mass force
//   F_D  = 1/2 rho Cdn d L |w_n| w_n + 1/2 rho Cdt pi d L |w_t| w_t      drag, normal on the projected
//                                                                        area, tangential on the surface
// each half to each node, and on node A (B likewise) the added-mass inertia
//
//   F_a,A = -rho V (Can P + Cat E) (m_own a_A + m_other a_B)
//
// with the same distribution as the structural mass: (m_own, m_other) = (1/2, 0) lumped, (1/3, 1/6)
// consistent. Areas and volume use the unstretched length (the strain is below 1 %). The element is
// taken as submerged (the flow above the surface is zero, but the buoyancy is not cut).
#pragma once

#include <array>
#include <cmath>
#include <numbers>

#include "models/common/dual.hpp"
#include "models/common/vec.hpp"
#include "models/mooring/line_type.hpp"
#include "models/waves/sea_state.hpp"

namespace floatdyn {

// Forces on the two nodes of an element (index 0 = A, 1 = B) and their derivatives
// d_position[a][b] = dF_a / dx_b (N/m), d_velocity (N s/m), d_acceleration (N s^2/m = kg).
struct ElementLoad {
  std::array<Vector3, 2> force;
  std::array<std::array<Matrix3, 2>, 2> d_position, d_velocity, d_acceleration;
};

// Undisturbed flow at a point and its spatial gradients d u / d x, d u' / d x (1/s, 1/s^2).
struct ElementFlow {
  Vector3 velocity = Vector3::Zero();
  Vector3 acceleration = Vector3::Zero();
  Matrix3 velocity_gradient = Matrix3::Zero();
  Matrix3 acceleration_gradient = Matrix3::Zero();
  bool has_gradients = false;  // the two gradients were sampled (else they are zero and unused)
};

// The flow of sea at point p and time t; the gradients (one Dual<3> evaluation) only if asked for.
inline ElementFlow sample_element_flow(const SeaState& sea, const Vector3& p, double t, bool gradients) {
  ElementFlow f;
  if (!gradients) {
    const FlowAt<double> u = sea.flow(p, t);
    f.velocity = u.velocity;
    f.acceleration = u.acceleration;
    return f;
  }
  Vec3<Dual<3>> pd;
  for (int k = 0; k < 3; ++k) pd[k] = Dual<3>::variable(p[k], k);
  const FlowAt<Dual<3>> u = sea.flow(pd, t);
  f.has_gradients = true;
  for (int i = 0; i < 3; ++i) {
    f.velocity[i] = u.velocity[i].v;
    f.acceleration[i] = u.acceleration[i].v;
    f.velocity_gradient.row(i) = u.velocity[i].d.transpose();
    f.acceleration_gradient.row(i) = u.acceleration[i].d.transpose();
  }
  return f;
}

namespace line_hydro_detail {

// d(|y| y)/dy = |y| I + y y^T / |y| (zero at y = 0, where |y| y is differentiable with derivative 0).
inline Matrix3 quadratic_drag_derivative(const Vector3& y) {
  const double n = y.norm();
  if (n == 0.0) return Matrix3::Zero();
  return n * Matrix3::Identity() + y * y.transpose() / n;
}

}  // namespace line_hydro_detail

// The loads of the header comment on an element of type `type`, unstretched length L (m), in water of
// density rho (kg/m^3) with the flow sampled at its midpoint; mass_own, mass_other the added-mass
// distribution. The element's axis is given: e the unit vector from A to B and l = |x_B - x_A| > 0 (m), which
// the caller has already formed. Derivatives are filled only when `derivatives` is set.
inline void morison_element_load_on_axis(const LineType& type, double L, double rho, const ElementFlow& flow,
                                         const Vector3& e, double l, const Vector3& va, const Vector3& vb,
                                         const Vector3& aa, const Vector3& ab, double mass_own, double mass_other,
                                         bool derivatives, ElementLoad& out) {
  using line_hydro_detail::quadratic_drag_derivative;
  const double rho_v = rho * type.area() * L;
  const double can = type.added_mass_normal, cat = type.added_mass_tangential;
  const double cn = 0.5 * rho * type.drag_normal * type.diameter * L;                          // kg/m
  const double ct = 0.5 * rho * type.drag_tangential * std::numbers::pi * type.diameter * L;  // kg/m

  // The forces with the projections applied to vectors (E w = e (e . w), P w = w - E w); the matrices
  // E = e e^T, P = I - E and the added mass are formed for the derivatives only.
  const Vector3 w = flow.velocity - 0.5 * (va + vb);
  const double s = e.dot(w);  // w_t = s e, |w_t| = |s|
  const Vector3 wt = s * e;
  const Vector3 wn = w - wt;
  const double wn_norm = wn.norm();
  const Vector3 drag = cn * wn_norm * wn + ct * std::abs(s) * wt;
  const Vector3& du = flow.acceleration;
  const Vector3 froude_krylov = rho_v * ((1.0 + can) * du + (cat - can) * e.dot(du) * e);
  const Vector3 half = 0.5 * (drag + froude_krylov);

  // Added mass rho V (Can I + (Cat - Can) E) times each node's share b of the element's acceleration, N.
  const auto added_mass_force = [&](const Vector3& b) -> Vector3 {
    return rho_v * (can * b + (cat - can) * e.dot(b) * e);
  };
  const Vector3 ba = mass_own * aa + mass_other * ab;
  const Vector3 bb = mass_other * aa + mass_own * ab;
  out.force[0] = half - added_mass_force(ba);
  out.force[1] = half - added_mass_force(bb);
  if (!derivatives) return;

  const Matrix3 E = e * e.transpose();
  const Matrix3 P = Matrix3::Identity() - E;
  const Matrix3 added = rho_v * (can * Matrix3::Identity() + (cat - can) * E);  // kg
  // Through the axis: d(E y)/dx_B = [(e . y) I + e y^T] de/dx_B with de/dx_B = P / l = -de/dx_A, and y^T P = (P y)^T.
  const auto axis_derivative = [&](const Vector3& y) -> Matrix3 {
    return (e.dot(y) * P + e * (P * y).transpose()) / l;
  };
  // Drag: D(y) = d(|y| y)/dy = |y| I + y y^T / |y|. With w_n = P w, D(w_n) P = |w_n| P + w_n w_n^T / |w_n|; with
  // w_t = s e (s = e . w), D(w_t) = |s| (I + E) and D(w_t) E = 2 |s| E. dF_D/dw = cn D(w_n) P + ct D(w_t) E, and
  // through the axis (d w_t = -d w_n = d(E w)) dF_D/dx_B = (ct D(w_t) - cn D(w_n)) d(E w)/dx_B.
  Matrix3 drag_dw = (2.0 * ct * std::abs(s)) * E;
  if (wn_norm > 0.0) drag_dw += cn * (wn_norm * P + wn * wn.transpose() / wn_norm);
  const Matrix3 drag_axis = ct * std::abs(s) * (Matrix3::Identity() + E) - cn * quadratic_drag_derivative(wn);
  const Matrix3 axis_dxb = drag_axis * axis_derivative(w)                     // drag through e
                           + rho_v * (cat - can) * axis_derivative(du);      // F_FK through e
  Matrix3 half_dxa = -0.5 * axis_dxb, half_dxb = 0.5 * axis_dxb;
  if (flow.has_gradients) {  // through the midpoint flow: dp_m/dx_A = dp_m/dx_B = I / 2
    const Matrix3 flow_dx = 0.5 * (drag_dw * flow.velocity_gradient +
                                   rho_v * ((1.0 + can) * Matrix3::Identity() + (cat - can) * E) *
                                       flow.acceleration_gradient);
    half_dxa += 0.5 * flow_dx;
    half_dxb += 0.5 * flow_dx;
  }
  // Added mass through the axis: d(-rho V (Cat - Can) E b)/dx_B = -rho V (Cat - Can) d(E b)/dx_B.
  const Matrix3 added_a_dxb = -rho_v * (cat - can) * axis_derivative(ba);
  const Matrix3 added_b_dxb = -rho_v * (cat - can) * axis_derivative(bb);
  out.d_position[0][0] = half_dxa - added_a_dxb;
  out.d_position[0][1] = half_dxb + added_a_dxb;
  out.d_position[1][0] = half_dxa - added_b_dxb;
  out.d_position[1][1] = half_dxb + added_b_dxb;
  const Matrix3 half_dv = -0.25 * drag_dw;  // dw/dx'_A = dw/dx'_B = -I / 2, half to each node
  for (auto& row : out.d_velocity) row = {half_dv, half_dv};
  out.d_acceleration[0] = {-mass_own * added, -mass_other * added};
  out.d_acceleration[1] = {-mass_other * added, -mass_own * added};
}

// The same with the element given by its end positions x_A, x_B (l > 0).
inline void morison_element_load(const LineType& type, double L, double rho, const ElementFlow& flow,
                                 const Vector3& xa, const Vector3& xb, const Vector3& va, const Vector3& vb,
                                 const Vector3& aa, const Vector3& ab, double mass_own, double mass_other,
                                 bool derivatives, ElementLoad& out) {
  const Vector3 d = xb - xa;
  const double l = d.norm();
  morison_element_load_on_axis(type, L, rho, flow, d / l, l, va, vb, aa, ab, mass_own, mass_other, derivatives, out);
}

}  // namespace floatdyn
