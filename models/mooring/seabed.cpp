#include "models/mooring/seabed.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace floatdyn {

namespace {

// softplus(s) = ln(1 + e^s) and its derivative sigmoid(s) = 1 / (1 + e^-s), from one exponential e^{-|s|}
// (without overflow for large |s|).
struct Softplus {
  double value, slope;
};
Softplus softplus_and_sigmoid(double s) {
  const double e = std::exp(-std::abs(s));
  return {std::max(s, 0.0) + std::log1p(e), s >= 0.0 ? 1.0 / (1.0 + e) : e / (1.0 + e)};
}
double softplus(double s) { return softplus_and_sigmoid(s).value; }
double sigmoid(double s) { return softplus_and_sigmoid(s).slope; }

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

}  // namespace

SeabedPlane SeabedPlane::flat(double depth) {
  require(std::isfinite(depth) && depth > 0.0, "seabed depth must be finite and > 0 m (got " + std::to_string(depth) + ")");
  return SeabedPlane{Vector3(0.0, 0.0, -depth), Vector3::UnitZ()};
}

SeabedPlane SeabedPlane::sloped(const Vector3& point, const Vector3& normal) {
  require(point.allFinite() && normal.allFinite(), "seabed point and normal must be finite");
  const double length = normal.norm();
  require(length > 0.0 && normal.z() > 0.0, "seabed normal must point up (z component > 0)");
  return SeabedPlane{point, normal / length};
}

Vector3 SeabedPlane::tangent1() const {
  // e_x projected on the plane; e_y if the plane is nearly vertical to x.
  Vector3 t = Vector3::UnitX() - normal.x() * normal;
  if (t.norm() < 1e-3) t = Vector3::UnitY() - normal.y() * normal;
  return t.normalized();
}

SeabedPenalty SeabedPenalty::for_line(double weight_in_water, double mass_per_length, double static_penetration,
                                      double damping_ratio, double smoothing_fraction) {
  require(weight_in_water > 0.0 && mass_per_length > 0.0 && static_penetration > 0.0 && damping_ratio >= 0.0 &&
              smoothing_fraction > 0.0,
          "SeabedPenalty::for_line: weight, mass, penetration and smoothing fraction must be > 0, damping ratio >= 0");
  SeabedPenalty p;
  p.stiffness = weight_in_water / static_penetration;
  p.smoothing = smoothing_fraction * static_penetration;
  p.damping = 2.0 * damping_ratio * std::sqrt(mass_per_length / p.stiffness) / static_penetration;
  return p;
}

PenaltyNormalForce penalty_normal_force(const SeabedPenalty& p, double tributary_length, double distance,
                                        double normal_velocity) {
  // phi(x) = softplus(kappa (1 - lambda x)) / softplus(kappa), phi'(x) = -kappa lambda sigmoid(.) / softplus(kappa).
  constexpr double kappa = 4.0;
  static const double softplus_kappa = softplus(kappa);
  static const double lambda = softplus_kappa / (kappa * sigmoid(kappa));
  const double s = -distance / p.smoothing;  // delta / eps
  const double k = p.stiffness * tributary_length;  // N/m
  const double y = kappa * (1.0 - lambda * p.damping * normal_velocity);
  const Softplus sp_y = softplus_and_sigmoid(y), sp_s = softplus_and_sigmoid(s);
  const double phi = sp_y.value / softplus_kappa;
  const double dphi_dv = -kappa * lambda * p.damping * sp_y.slope / softplus_kappa;  // s/m
  PenaltyNormalForce f;
  f.elastic = k * p.smoothing * sp_s.value;
  f.total = f.elastic * phi;
  f.d_elastic_d_distance = -k * sp_s.slope;
  f.d_total_d_distance = f.d_elastic_d_distance * phi;
  f.d_total_d_normal_velocity = f.elastic * dphi_dv;
  return f;
}

// With A = (mu_a - mu_t) t t^T + mu_t P_n and s = sqrt(|P_n v|^2 + v_c^2): F = -(F_n / s) A v,
//   dF/dF_n = -A v / s,   dF/dv = -(F_n / s) A + (F_n / s^3) (A v) (P_n v)^T,
//   dF/dc = -(F_n / s) (mu_a - mu_t) [(t . v) I + t v^T] (I - t t^T) P_n / |P_n c|.
FrictionAnisotropy friction_anisotropy(const Vector3& n, double mu_a, double mu_t, const Vector3& chord) {
  FrictionAnisotropy f;
  f.projection = Matrix3::Identity() - n * n.transpose();
  const Vector3 u = f.projection * chord;
  const double u_norm = u.norm();
  const bool has_axis = u_norm > 1e-12 * (chord.norm() + 1e-300);
  f.axis = has_axis ? Vector3(u / u_norm) : Vector3::Zero();
  f.mu_difference = has_axis ? mu_a - mu_t : 0.0;
  f.coefficients = f.mu_difference * f.axis * f.axis.transpose() + mu_t * f.projection;
  f.axis_d_chord = f.mu_difference != 0.0
                       ? Matrix3((Matrix3::Identity() - f.axis * f.axis.transpose()) * f.projection / u_norm)
                       : Matrix3::Zero();
  return f;
}

Matrix3 FrictionAnisotropy::force_d_chord(double scale, const Vector3& b) const {
  if (mu_difference == 0.0) return Matrix3::Zero();
  return -scale * mu_difference * (axis.dot(b) * Matrix3::Identity() + axis * b.transpose()) * axis_d_chord;
}

FrictionForce seabed_friction(const SeabedPlane& plane, double mu_a, double mu_t, double v_c, double normal_force,
                              const Vector3& velocity, const Vector3& chord) {
  const FrictionAnisotropy an = friction_anisotropy(plane.normal, mu_a, mu_t, chord);
  const Matrix3& pn = an.projection;
  const Matrix3& A = an.coefficients;
  const Vector3 vt = pn * velocity;
  const double s = std::sqrt(vt.squaredNorm() + v_c * v_c);
  const Vector3 av = A * velocity;
  FrictionForce f;
  f.force = -(normal_force / s) * av;
  f.d_normal_force = -av / s;
  f.d_velocity = -(normal_force / s) * A + (normal_force / (s * s * s)) * av * vt.transpose();
  f.d_chord = an.force_d_chord(normal_force / s, velocity);
  return f;
}

Seabed Seabed::penalty(const SeabedPlane& plane, const SeabedPenalty& penalty, double friction_velocity) {
  require(std::isfinite(penalty.stiffness) && penalty.stiffness > 0.0, "seabed penalty stiffness must be > 0 N/m^2");
  require(std::isfinite(penalty.smoothing) && penalty.smoothing > 0.0, "seabed penalty smoothing must be > 0 m");
  require(std::isfinite(penalty.damping) && penalty.damping >= 0.0, "seabed penalty damping must be >= 0 s/m");
  require(std::isfinite(friction_velocity) && friction_velocity > 0.0, "seabed friction velocity must be > 0 m/s");
  Seabed s;
  s.contact_ = SeabedContact::penalty;
  s.plane_ = plane;
  s.penalty_ = penalty;
  s.friction_velocity_ = friction_velocity;
  return s;
}

Seabed Seabed::constraint(const SeabedPlane& plane, double friction_velocity) {
  require(std::isfinite(friction_velocity) && friction_velocity > 0.0, "seabed friction velocity must be > 0 m/s");
  Seabed s;
  s.contact_ = SeabedContact::constraint;
  s.plane_ = plane;
  s.friction_velocity_ = friction_velocity;
  return s;
}

Seabed Seabed::with_stick_slip(const StickSlipFriction& law) const {
  require(contact_ == SeabedContact::penalty, "stick-slip seabed friction needs the penalty contact");
  law.check();
  Seabed s = *this;
  s.stick_slip_ = law;
  return s;
}

int ContactSet::count() const { return static_cast<int>(std::count(held_.begin(), held_.end(), char{1})); }

PenaltyNodeLoad seabed_penalty_node_load(const SeabedPlane& plane, const SeabedPenalty& penalty, double friction_velocity,
                                         double tributary_length, double mu_a, double mu_t, const Vector3& x,
                                         const Vector3& v, const Vector3& chord, bool derivatives) {
  const Vector3& n = plane.normal;
  if (beyond_penalty_reach(plane, penalty, x)) return PenaltyNodeLoad{};
  const PenaltyNormalForce pf = penalty_normal_force(penalty, tributary_length, plane.distance(x), n.dot(v));
  const bool friction = mu_a > 0.0 || mu_t > 0.0;
  PenaltyNodeLoad load;
  load.normal = pf.total;
  load.force = pf.total * n;
  FrictionForce ff{};
  if (friction) {
    ff = seabed_friction(plane, mu_a, mu_t, friction_velocity, pf.elastic, v, chord);
    load.force += ff.force;
  }
  if (!derivatives) return load;
  load.d_position = pf.d_total_d_distance * n * n.transpose();
  load.d_velocity = pf.d_total_d_normal_velocity * n * n.transpose();
  if (friction) {
    load.d_position += pf.d_elastic_d_distance * ff.d_normal_force * n.transpose();
    load.d_velocity += ff.d_velocity;
    load.d_chord = ff.d_chord;
  }
  return load;
}

}  // namespace floatdyn
