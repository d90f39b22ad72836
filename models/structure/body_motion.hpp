// Kinematics of a rigid body described by six generalised coordinates
//
//     q = [x, y, z, phi, theta, psi]   (m, m, m, rad, rad, rad), v = q', a = q''
//
// Tait-Bryan angles with the rotation R = Rz(psi) Ry(theta) Rx(phi) from body to world frame (roll about
// x, then pitch about y, then yaw about z, all about fixed world axes). The world angular velocity is
// omega = E(phi, theta, psi) [phi', theta', psi']; E is singular only at theta = +-90 deg, far from any
// floating platform's attitude. The body frame's origin is the platform reference point (on the still
// water level above the centre column when the platform is at rest).
//
// A body point with body coordinates p has world position r = x + R p, velocity r' = x' + omega x (R p)
// and acceleration r'' = x'' + alpha x (R p) + omega x (omega x R p), alpha = E theta'' + E' theta'.
// A world force F at r does the virtual work dW = F . dx + (rho x F) . omega dt, so its generalised
// force is Q = [F; E^T (rho x F)], rho = r - x; a moment M gives Q = [0; E^T M].
#pragma once

#include <cmath>

#include "models/common/vec.hpp"

namespace floatdyn {

// R = Rz(psi) Ry(theta) Rx(phi) for angles = [phi, theta, psi] (rad).
template <class T>
Mat3<T> rotation_matrix(const Vec3<T>& angles) {
  using std::cos;
  using std::sin;
  const T cf = cos(angles[0]), sf = sin(angles[0]);
  const T ct = cos(angles[1]), st = sin(angles[1]);
  const T cp = cos(angles[2]), sp = sin(angles[2]);
  Mat3<T> R;
  R << cp * ct, cp * st * sf - sp * cf, cp * st * cf + sp * sf,
       sp * ct, sp * st * sf + cp * cf, sp * st * cf - cp * sf,
       -st,     ct * sf,                ct * cf;
  return R;
}

// E with omega = E [phi', theta', psi']: columns Rz Ry e_x, Rz e_y, e_z (world axes of the three rates).
template <class T>
Mat3<T> angular_rate_matrix(const Vec3<T>& angles) {
  using std::cos;
  using std::sin;
  const T ct = cos(angles[1]), st = sin(angles[1]);
  const T cp = cos(angles[2]), sp = sin(angles[2]);
  Mat3<T> E;
  E << cp * ct, -sp, T(0.0),
       sp * ct, cp,  T(0.0),
       -st,     T(0.0), T(1.0);
  return E;
}

// E' times the angle rates: dE/dt [phi', theta', psi'] with dE/dt = dE/dtheta theta' + dE/dpsi psi'.
template <class T>
Vec3<T> angular_rate_matrix_rate_times(const Vec3<T>& angles, const Vec3<T>& rates) {
  using std::cos;
  using std::sin;
  const T ct = cos(angles[1]), st = sin(angles[1]);
  const T cp = cos(angles[2]), sp = sin(angles[2]);
  const T& fd = rates[0];
  const T& td = rates[1];
  const T& pd = rates[2];
  // Column derivatives: d(E e1)/dt = [-sp ct pd - cp st td, cp ct pd - sp st td, -ct td],
  // d(E e2)/dt = [-cp pd, -sp pd, 0], d(E e3)/dt = 0.
  Vec3<T> out;
  out[0] = (-sp * ct * pd - cp * st * td) * fd - cp * pd * td;
  out[1] = (cp * ct * pd - sp * st * td) * fd - sp * pd * td;
  out[2] = -ct * td * fd;
  return out;
}

// World position, velocity and acceleration of one material point.
template <class T>
struct PointMotion {
  Vec3<T> position;
  Vec3<T> velocity;
  Vec3<T> acceleration;
};

template <class T>
struct BodyMotion {
  Vec3<T> position;       // x, world position of the reference point (m)
  Vec3<T> velocity;       // x' (m/s)
  Vec3<T> acceleration;   // x'' (m/s^2)
  Mat3<T> rotation;       // R, body to world
  Mat3<T> rate_matrix;    // E, omega = E theta'
  Vec3<T> omega;          // world angular velocity (rad/s)
  Vec3<T> alpha;          // world angular acceleration (rad/s^2)
  Vec6<T> coordinates;    // q itself, for loads defined directly on the coordinates
  Vec6<T> rates;          // v
  Vec6<T> accelerations;  // a

  // From generalised coordinates q, velocities v and accelerations a (6 each).
  static BodyMotion from_coordinates(const Vec6<T>& q, const Vec6<T>& v, const Vec6<T>& a) {
    BodyMotion m;
    const Vec3<T> angles = q.template tail<3>();
    const Vec3<T> rates = v.template tail<3>();
    m.coordinates = q;
    m.rates = v;
    m.accelerations = a;
    m.position = q.template head<3>();
    m.velocity = v.template head<3>();
    m.acceleration = a.template head<3>();
    m.rotation = rotation_matrix(angles);
    m.rate_matrix = angular_rate_matrix(angles);
    m.omega = m.rate_matrix * rates;
    m.alpha = m.rate_matrix * a.template tail<3>() + angular_rate_matrix_rate_times(angles, rates);
    return m;
  }

  // The world offset R p of body point p from the reference point.
  Vec3<T> offset(const Vector3& body_point) const { return rotation * body_point.cast<T>(); }
  // A body-fixed direction in world coordinates.
  Vec3<T> direction(const Vector3& body_direction) const { return rotation * body_direction.cast<T>(); }
  Vec3<T> point_position(const Vector3& body_point) const { return position + offset(body_point); }

  PointMotion<T> point(const Vector3& body_point) const {
    const Vec3<T> rho = offset(body_point);
    const Vec3<T> omega_x_rho = omega.cross(rho);
    return {position + rho, velocity + omega_x_rho,
            acceleration + alpha.cross(rho) + omega.cross(omega_x_rho)};
  }

  // Q = [F; E^T (rho x F)] for a world force F applied at world point r.
  Vec6<T> generalized_force(const Vec3<T>& point, const Vec3<T>& force) const {
    return generalized_wrench(force, (point - position).cross(force));
  }
  // Q = [F; E^T M] for a force F and a moment M about the reference point (world frame).
  Vec6<T> generalized_wrench(const Vec3<T>& force, const Vec3<T>& moment) const {
    Vec6<T> Q;
    Q.template head<3>() = force;
    Q.template tail<3>() = rate_matrix.transpose() * moment;
    return Q;
  }
};

}  // namespace floatdyn
