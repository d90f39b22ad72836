// The seabed a dynamic mooring line rests on (MODEL §4): a plane, and the two ways a node touches it.
//
// Geometry: a plane through `point` with unit normal n pointing into the water; a node at x is at the
// distance d(x) = n . (x - point) above it (d < 0: penetration delta = -d).
//
// (a) Smoothed penalty, per node of tributary (unstretched) length l_i (DESIGN.md, numerical notes):
//       F_n = F_e phi(b v_n),   F_e = k l_i eps softplus(delta / eps)                       N, along n
//     with softplus(s) = ln(1 + e^s), v_n = n . x' (m/s), b (s/m) the damping coefficient. The elastic
//     force F_e tends to k l_i delta once delta >> eps and to 0 above the plane, smoothly: no jump in
//     force or Jacobian at touchdown. The damping is of the Hunt & Crossley (1975) kind, proportional to
//     the elastic force, so it is gated by the same softplus:
//       phi(x) = softplus(kappa (1 - lambda x)) / softplus(kappa),  kappa = 4,
//     lambda = softplus(kappa) / (kappa sigmoid(kappa)) so that phi(0) = 1, phi'(0) = -1: phi ~ 1 - x for
//     x < 1/2 (the linear damper k l_i delta b at the penetration delta) and phi -> 0 for fast lift-off
//     (the seabed never pulls). A linear damper c v_n gated by sigmoid(delta / eps) instead jumps by c v_n
//     within eps at touchdown, and made Newton cycle across it. Static penetration: w / k for a line of
//     weight w (N/m) in water; eps must be a few % of it, else the smoothing becomes a modelling error.
// (b) Unilateral constraint: a node on the seabed keeps d(x) = 0 through an algebraic row; its contact
//     force is the reaction, the residual of the dropped normal equation of motion. The bookkeeping of
//     which nodes are held is ContactSet below; the events and their handler live in DynamicLine.
//
// Friction in both modes, regularised anisotropic Coulomb on the in-plane velocity v_t = P_n x'
// (P_n = I - n n^T), split along the line's direction on the plane (unit t) and across it:
//       F_f = -F_n [mu_a (t . v_t) t + mu_t (v_t - (t . v_t) t)] / sqrt(|v_t|^2 + v_c^2)      N
// with F_n the elastic normal force (penalty) or the reaction (constraint) and v_c (m/s) the
// regularisation speed: below it friction is viscous, above it Coulomb-like. At rest friction vanishes,
// so no static friction is modelled. A penalty seabed may instead carry the stick-slip law of
// stick_slip_friction.hpp (Seabed::with_stick_slip): a bristle state per node that holds a lying chain at rest.
#pragma once

#include <optional>
#include <vector>

#include "models/common/vec.hpp"
#include "models/mooring/stick_slip_friction.hpp"

namespace floatdyn {

struct SeabedPlane {
  Vector3 point = Vector3::Zero();  // m, a point of the plane
  Vector3 normal = Vector3::UnitZ();  // unit normal into the water

  // z = -depth (depth > 0, m), normal +z.
  static SeabedPlane flat(double depth);
  // Plane through point with the given normal (normalised; its z component must be > 0).
  static SeabedPlane sloped(const Vector3& point, const Vector3& normal);

  double distance(const Vector3& x) const { return normal.dot(x - point); }  // m, > 0 above
  // Orthonormal in-plane directions t1, t2 with t1 x t2 = n (t1 = e_x, t2 = e_y for a flat seabed).
  Vector3 tangent1() const;
  Vector3 tangent2() const { return normal.cross(tangent1()); }
};

struct SeabedPenalty {
  double stiffness = 0.0;  // N/m^2, k: normal force per unit penetration and unit unstretched length
  double smoothing = 0.0;  // m, eps
  double damping = 0.0;    // s/m, b: the damping force is -F_e b v_n for slow normal speeds v_n

  // k = w / delta_s (static penetration delta_s, m, of a line of weight w N/m in water),
  // eps = smoothing_fraction delta_s, b = 2 zeta sqrt(m / k) / delta_s: at the static penetration the
  // damping k delta_s b = 2 zeta sqrt(k m) per unit length gives a node of mass m kg/m on the penalty
  // spring the damping ratio zeta.
  static SeabedPenalty for_line(double weight_in_water, double mass_per_length, double static_penetration,
                                double damping_ratio = 1.0, double smoothing_fraction = 0.05);
};

// Normal penalty force on one node and its partial derivatives (see the header comment).
struct PenaltyNormalForce {
  double elastic;          // N, F_e = k l eps softplus(delta / eps)
  double total;            // N, F_e phi(b v_n)
  double d_elastic_d_distance;  // N/m
  double d_total_d_distance;    // N/m
  double d_total_d_normal_velocity;  // N s/m
};

PenaltyNormalForce penalty_normal_force(const SeabedPenalty& p, double tributary_length, double distance,
                                        double normal_velocity);

// Friction force on one node and its partial derivatives.
struct FrictionForce {
  Vector3 force;             // N
  Vector3 d_normal_force;    // dF/dF_n, -
  Matrix3 d_velocity;        // dF/dx', N s/m
  Matrix3 d_chord;           // dF/dc, N/m, with c the chord fixing the line's direction t = P_n c / |P_n c|
};

// The anisotropic coefficients of a node's friction, A = (mu_a - mu_t) t t^T + mu_t P_n, with t the unit direction
// of P_n c on the plane (a chord normal to the plane leaves no axial direction: then A = mu_t P_n), and for a
// friction F = -s A b the derivative dF/dc = -s (mu_a - mu_t) [(t . b) I + t b^T] (I - t t^T) P_n / |P_n c|.
struct FrictionAnisotropy {
  Matrix3 projection;     // P_n = I - n n^T
  Vector3 axis;           // t (zero without an axis)
  double mu_difference;   // mu_a - mu_t (0 without an axis)
  Matrix3 coefficients;   // A
  Matrix3 axis_d_chord;   // dt/dc = (I - t t^T) P_n / |P_n c| (zero when mu_difference is 0)

  Matrix3 force_d_chord(double scale, const Vector3& b) const;  // dF/dc of F = -scale A b
};
FrictionAnisotropy friction_anisotropy(const Vector3& normal, double mu_a, double mu_t, const Vector3& chord);

// mu_a, mu_t: axial and transverse coefficients; v_c > 0 (m/s); normal_force F_n (N); velocity x' of the
// node (m/s); chord c (m) along the line at the node (x_{i+1} - x_{i-1}). A chord normal to the plane
// leaves no axial direction: then mu_t applies in every direction.
FrictionForce seabed_friction(const SeabedPlane& plane, double mu_a, double mu_t, double v_c, double normal_force,
                              const Vector3& velocity, const Vector3& chord);

struct SeabedPenalty;

// Penalty mode: the whole seabed load on one line node (normal penalty force plus friction) and its partial
// derivatives, shared by the truss line (dynamic_line.hpp) and the beam line (beam_line.hpp).
struct PenaltyNodeLoad {
  Vector3 force = Vector3::Zero();  // N, on the node
  double normal = 0.0;              // N, the penalty normal force F_n
  Matrix3 d_position = Matrix3::Zero();  // dF/dx_i, N/m
  Matrix3 d_velocity = Matrix3::Zero();  // dF/dx'_i, N s/m
  Matrix3 d_chord = Matrix3::Zero();     // dF/dc, N/m, c = x_{i+1} - x_{i-1}
};

// A node more than 745 smoothing lengths above the plane: e^{-d / eps} underflows to 0, so the softplus, the
// sigmoid and with them the normal force, the friction and every derivative are exactly 0 (the node load is zero).
inline bool beyond_penalty_reach(const SeabedPlane& plane, const SeabedPenalty& penalty, const Vector3& x) {
  constexpr double underflow = 746.0;
  return plane.distance(x) > underflow * penalty.smoothing;
}

// For a node at x moving at v with tributary length l (m), friction coefficients mu_a, mu_t and the chord c
// along the line at the node; derivatives only if asked for.
PenaltyNodeLoad seabed_penalty_node_load(const SeabedPlane& plane, const SeabedPenalty& penalty, double friction_velocity,
                                         double tributary_length, double mu_a, double mu_t, const Vector3& x,
                                         const Vector3& v, const Vector3& chord, bool derivatives);

enum class SeabedContact {
  none,        // no seabed
  penalty,     // (a) smoothed penalty
  constraint,  // (b) unilateral constraint with events
};

class Seabed {
 public:
  Seabed() = default;  // no seabed
  static Seabed penalty(const SeabedPlane& plane, const SeabedPenalty& penalty, double friction_velocity = 0.01);
  static Seabed constraint(const SeabedPlane& plane, double friction_velocity = 0.01);

  SeabedContact contact() const { return contact_; }
  const SeabedPlane& plane() const { return plane_; }
  const SeabedPenalty& penalty_settings() const { return penalty_; }
  double friction_velocity() const { return friction_velocity_; }  // m/s, v_c
  // The same seabed with stick-slip friction instead of the regularised law (penalty contact only; throws
  // std::invalid_argument otherwise or for a bad law).
  Seabed with_stick_slip(const StickSlipFriction& law) const;
  const StickSlipFriction* stick_slip() const { return stick_slip_ ? &*stick_slip_ : nullptr; }

 private:
  SeabedContact contact_ = SeabedContact::none;
  SeabedPlane plane_{};
  SeabedPenalty penalty_{};
  double friction_velocity_ = 0.01;
  std::optional<StickSlipFriction> stick_slip_;
};

// Constraint mode: which nodes are held on the seabed (node indices 0..N of one line).
class ContactSet {
 public:
  ContactSet() = default;
  explicit ContactSet(int nodes) : held_(static_cast<size_t>(nodes), 0) {}
  int nodes() const { return static_cast<int>(held_.size()); }
  bool held(int node) const { return held_[static_cast<size_t>(node)] != 0; }
  void hold(int node) { held_[static_cast<size_t>(node)] = 1; }
  void release(int node) { held_[static_cast<size_t>(node)] = 0; }
  int count() const;

 private:
  std::vector<char> held_;
};

}  // namespace floatdyn
