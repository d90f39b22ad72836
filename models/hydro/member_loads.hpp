// Hydrodynamic and hydrostatic loads on the platform's members, strip by strip (MODEL §2.1-2.5).
//
// Pressure accounting (MODEL §2.4), "closed element": every strip is a closed body cut at the
// instantaneous incident-wave surface eta(x, y, t). With V_w its volume below eta, e its axis, u, u' the
// undisturbed flow at the centre of the wetted part, r', r'' the strip's velocity and acceleration there,
// and subscript n the part normal to e:
//
//   buoyancy        F_B  = rho g V_w e_z                                   at the wetted centroid
//   Froude-Krylov   F_FK = rho V_w u'_n  +  rho V_w (u'.e) e               (second term: axial, "DynPre")
//   added mass      F_A  = rho Ca V_w (u'_n - r''_n)
//   drag            F_D  = 1/2 rho Cd D L_w |u_n - r'_n| (u_n - r'_n)
//
// Internal faces between strips cancel, so the axial Froude-Krylov sum over a member equals the dynamic
// pressure on its end faces and steps (the p_b, p_t terms of the paper's Eq. 3 for a heave plate), and the
// buoyancy plus the vertical Froude-Krylov load of a vertical column of draft d equals A [rho g d + p_d(-d)].
// Faces (member ends and steps) add the axial added mass and drag of the end coefficients:
//
//   F_E = [rho CaEnd V_E ((u' - r'').e) + 1/2 rho CdEnd A_E |(u - r').e| (u - r').e] e,
//
// only while the face centre is below the surface. A strip crossing the surface contributes its waterplane's
// own second moment: the centroid of a cylinder cut obliquely by a plane moves towards the low side, which is
// the moment rho g (pi D^4 / 64) (e_up x e_z) about the wetted centre (e_up: the axis oriented upwards).
#pragma once

#include <memory>
#include <vector>

#include "models/hydro/member.hpp"
#include "models/hydro/quadratic_drag.hpp"
#include "models/hydro/surface_crossing.hpp"
#include "models/structure/body_load.hpp"
#include "models/waves/sea_state.hpp"

namespace floatdyn {

// The parts of one strip's load, world frame (N): for reports and for the paper's force-component figures.
template <class T>
struct StripLoad {
  bool wet = false;       // some of the strip is at or below the surface
  Vec3<T> point;          // where the forces act: centre of the wetted part
  T wetted_volume;        // m^3
  Vec3<T> buoyancy;
  Vec3<T> froude_krylov;  // normal and axial parts together
  Vec3<T> added_mass;
  Vec3<T> drag;
  Vec3<T> waterplane_moment;  // N m, about `point`
  Vec3<T> force() const { return buoyancy + froude_krylov + added_mass + drag; }
};

// What a MemberLoads takes of its members (hybrid potential-flow members, Member::potential_flow):
//   strip_theory                     every member's full Morison load; potential_flow members' strips drag only
//                                    (transverse Cd, and CdEnd on their faces: no added mass, Froude-Krylov,
//                                    buoyancy or tilting inertia), as HydroDyn's PropPot
//   potential_flow_hydrostatics      only the potential_flow members, buoyancy and waterplane moments only, no
//                                    faces: their hydrostatics from the wetted geometry (build it with a still-
//                                    water sea, so the incident wave, which the excitation carries, is not
//                                    counted twice)
enum class MemberLoadTerms { strip_theory, potential_flow_hydrostatics };

class MemberLoads : public BodyLoadFor<MemberLoads> {
 public:
  MemberLoads(std::shared_ptr<const SeaState> sea, std::vector<Member> members,
              MemberLoadTerms terms = MemberLoadTerms::strip_theory);
  std::string name() const override {
    return terms_ == MemberLoadTerms::strip_theory ? "hydrodynamics" : "potential_flow_member_hydrostatics";
  }

  const std::vector<Member>& members() const { return members_; }
  const std::vector<Strip>& strips() const { return strips_; }
  const std::vector<Face>& faces() const { return faces_; }

  template <class T>
  Vec6<T> evaluate(double t, const BodyMotion<T>& m) const {
    Vec6<T> Q = Vec6<T>::Zero();
    for (const Strip& s : strips_) {
      const auto load = strip_load(s, t, m);
      if (!load.wet) continue;
      Q += m.generalized_force(load.point, load.force());
      Q += m.generalized_wrench(Vec3<T>::Zero(), load.waterplane_moment);
    }
    for (const Face& f : faces_) {
      const PointMotion<T> p = m.point(f.centre);
      if (!(value_of(p.position.z()) < value_of(sea_->elevation(p.position.x(), p.position.y(), t)))) continue;
      const FaceLoad<T> load = face_load(f, p, m, t);
      Q += m.generalized_force(p.position, load.force()) + m.generalized_wrench(Vec3<T>::Zero(), load.moment);
    }
    return Q;
  }

  // The load on one strip at time t for the body motion m (zero volume when the strip is dry).
  template <class T>
  StripLoad<T> strip_load(const Strip& s, double t, const BodyMotion<T>& m) const {
    using std::abs;
    StripLoad<T> out;
    out.wetted_volume = T(0.0);
    const Vec3<T> a = m.point_position(s.end_a);
    const Vec3<T> b = m.point_position(s.end_b);
    const Wetting<T> w = wetting(a, b, t);
    if (!w.wet) return out;
    out.wet = true;
    // The wetted part runs from the lower end to where the axis meets the surface (or over the whole strip).
    const T fraction = w.crosses ? (w.a_is_low ? w.crossing : T(1.0) - w.crossing) : T(1.0);
    const Vec3<T> crossing = a + (b - a) * w.crossing;
    const Vec3<T> low = w.a_is_low ? a : b;
    const Vec3<T> high = w.crosses ? crossing : (w.a_is_low ? b : a);
    const bool crosses = w.crosses;
    out.point = (low + high) / 2.0;
    out.wetted_volume = s.volume * fraction;
    const Vec3<T> e = m.direction(s.axis);
    const T rho = T(sea_->rho());
    const T V = out.wetted_volume;

    out.buoyancy = Vec3<T>::Zero();
    out.froude_krylov = Vec3<T>::Zero();
    out.added_mass = Vec3<T>::Zero();
    out.drag = Vec3<T>::Zero();
    out.waterplane_moment = Vec3<T>::Zero();
    if (s.terms != StripTerms::drag) {
      out.buoyancy = Vec3<T>(T(0.0), T(0.0), rho * sea_->g() * V);
      if (crosses) {
        const Vec3<T> e_up = value_of(e.z()) >= 0.0 ? e : Vec3<T>(-e);
        const double second_moment = std::numbers::pi * std::pow(s.diameter, 4) / 64.0;
        out.waterplane_moment = rho * (sea_->g() * second_moment) * e_up.cross(Vec3<T>(T(0.0), T(0.0), T(1.0)));
      }
    }
    if (s.terms == StripTerms::hydrostatics) return out;

    const Vec3<T> rho_vec = out.point - m.position;
    const Vec3<T> velocity = m.velocity + m.omega.cross(rho_vec);
    const Vec3<T> acceleration = m.acceleration + m.alpha.cross(rho_vec) + m.omega.cross(m.omega.cross(rho_vec));
    const FlowAt<T> flow = sea_->flow(out.point, t);
    const auto normal = [&e](const Vec3<T>& w) -> Vec3<T> { return w - e * e.dot(w); };

    out.drag = 0.5 * rho * s.drag * s.diameter * s.length * fraction *
               signed_square(normal(flow.velocity - velocity));
    if (s.terms == StripTerms::drag) return out;
    const Vec3<T> du_n = normal(flow.acceleration);
    out.froude_krylov = rho * V * du_n;
    if (s.axial_froude_krylov) out.froude_krylov += rho * V * e * e.dot(flow.acceleration);
    out.added_mass = rho * s.added_mass * V * (du_n - normal(acceleration));
    return out;
  }

  // Axial added mass and drag on a wetted face (N, world frame), and the added-inertia moment of a tilting
  // face (N m, world frame, about the face centre).
  template <class T>
  struct FaceLoad {
    Vec3<T> added_mass;
    Vec3<T> drag;
    Vec3<T> moment = Vec3<T>::Zero();
    Vec3<T> force() const { return added_mass + drag; }
  };
  template <class T>
  FaceLoad<T> face_load(const Face& f, const PointMotion<T>& p, const BodyMotion<T>& m, double t) const {
    using std::abs;
    const Vec3<T> e = m.direction(f.axis);
    const FlowAt<T> flow = sea_->flow(p.position, t);
    const T rho = T(sea_->rho());
    const T relative_velocity = e.dot(flow.velocity - p.velocity);
    const T relative_acceleration = e.dot(flow.acceleration - p.acceleration);
    FaceLoad<T> out{e * (rho * f.added_mass_volume * relative_acceleration),
                    e * (0.5 * rho * f.drag_area * abs(relative_velocity) * relative_velocity)};
    if (f.added_inertia_volume > 0.0) out.moment = tilting_moment(f, p, e, m.alpha, t);
    return out;
  }

  // M = rho I_v (alpha_f - alpha)_perp: the added inertia resists the face's angular acceleration about its
  // diameters relative to the fluid's. A normal fluid acceleration varying across the face as a_n0 + g . r acts
  // like a face tilting at alpha_f = g x e; g is taken by central differences over half the outer radius
  // (exact for a linear field; waves are long against a heave plate).
  template <class T>
  Vec3<T> tilting_moment(const Face& f, const PointMotion<T>& p, const Vec3<T>& e, const Vec3<T>& alpha,
                         double t) const {
    const Vec3<T> helper =
        std::abs(value_of(e.x())) < 0.9 ? Vec3<T>(T(1.0), T(0.0), T(0.0)) : Vec3<T>(T(0.0), T(1.0), T(0.0));
    const Vec3<T> u1 = e.cross(helper).normalized();
    const Vec3<T> u2 = e.cross(u1);
    const double h = 0.25 * f.outer_diameter;
    const auto normal_acceleration = [&](const Vec3<T>& point) { return e.dot(sea_->flow(point, t).acceleration); };
    const Vec3<T> g = u1 * ((normal_acceleration(p.position + u1 * h) - normal_acceleration(p.position - u1 * h)) / (2 * h)) +
                      u2 * ((normal_acceleration(p.position + u2 * h) - normal_acceleration(p.position - u2 * h)) / (2 * h));
    const Vec3<T> relative = g.cross(e) - alpha;
    return T(sea_->rho() * f.added_inertia_volume) * (relative - e * e.dot(relative));
  }

  // Which part of a strip from a to b (world points) is below the incident surface.
  template <class T>
  struct Wetting {
    bool wet = false;      // some of the strip at or below the surface
    bool crosses = false;  // the surface cuts the strip
    bool a_is_low = true;  // end a is the submerged one (when crossing), or the lower one
    T crossing = T(0.0);   // where the axis meets the surface, as a fraction of the way from a to b
  };

  // h(p) = z - eta(x, y, t): height of a point above the incident surface (m; surface_crossing.hpp).
  template <class T>
  T height_above_surface(const Vec3<T>& p, double t) const {
    return floatdyn::height_above_surface(*sea_, p, t);
  }

  // Wet, dry or cut: each end's height is taken above the surface at that end's own (x, y), so neighbouring
  // strips agree about their shared end, and the cut is the root of h(a + s (b - a)) = 0, so the wetted
  // volume is continuous as the surface passes from one strip to the next. A strip below every trough
  // (z < -sum_j a_j) is wet without asking the surface; one nearer is classified from the elevation at its
  // middle when it is far enough: |eta(end) - eta(middle)| <= max|grad eta| times the horizontal half-length.
  template <class T>
  Wetting<T> wetting(const Vec3<T>& a, const Vec3<T>& b, double t) const {
    Wetting<T> w;
    const double za = value_of(a.z()), zb = value_of(b.z());
    if (std::max(za, zb) < -elevation_bound_ - 1e-12) {
      w.wet = true;
      w.a_is_low = za <= zb;
      return w;
    }
    const double margin = slope_bound_ * 0.5 * std::hypot(value_of(b.x() - a.x()), value_of(b.y() - a.y())) + 1e-12;
    const double eta_mid = value_of(sea_->elevation(0.5 * (a.x() + b.x()), 0.5 * (a.y() + b.y()), t));
    if (std::max(za, zb) - eta_mid < -margin) {
      w.wet = true;
      w.a_is_low = za <= zb;
      return w;
    }
    if (std::min(za, zb) - eta_mid > margin) return w;
    const double ha = value_of(height_above_surface(a, t)), hb = value_of(height_above_surface(b, t));
    if (ha > 0.0 && hb > 0.0) return w;
    w.wet = true;
    w.a_is_low = ha <= hb;
    if ((ha > 0.0) == (hb > 0.0) || std::max(ha, hb) <= 0.0) return w;
    w.crosses = true;
    w.crossing = surface_crossing(a, b, ha, hb, t);
    return w;
  }

  // The root s of h(a + s (b - a)) = 0 between ends of heights ha, hb of opposite sign (surface_crossing.hpp).
  template <class T>
  T surface_crossing(const Vec3<T>& a, const Vec3<T>& b, double ha, double hb, double t) const {
    return floatdyn::surface_crossing(*sea_, a, b, ha, hb, t);
  }

  // The generalised force split by term (the paper's Fig. 9 in kind), at time t for the body motion m.
  struct Components {
    Vector6 buoyancy = Vector6::Zero();       // with the waterplane moments of surface-piercing strips
    Vector6 froude_krylov = Vector6::Zero();  // normal and axial
    Vector6 added_mass = Vector6::Zero();     // strips (transverse) and faces (axial)
    Vector6 drag = Vector6::Zero();           // strips (transverse) and faces (axial)
  };
  Components components(double t, const BodyMotion<double>& m) const;

  // Displaced volume below the surface at time t (m^3).
  double submerged_volume(double t, const BodyMotion<double>& m) const;

 private:
  std::shared_ptr<const SeaState> sea_;
  MemberLoadTerms terms_ = MemberLoadTerms::strip_theory;
  double slope_bound_ = 0.0;      // max |grad eta| <= sum_j k_j a_j
  double elevation_bound_ = 0.0;  // m, max |eta| <= sum_j a_j (the ramp is at most 1)
  std::vector<Member> members_;
  std::vector<Strip> strips_;
  std::vector<Face> faces_;
};

}  // namespace floatdyn
