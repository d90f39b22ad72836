#include "models/hydro/member_loads.hpp"

#include <stdexcept>

namespace floatdyn {

MemberLoads::MemberLoads(std::shared_ptr<const SeaState> sea, std::vector<Member> members, MemberLoadTerms terms)
    : sea_(std::move(sea)), terms_(terms), members_(std::move(members)) {
  for (const WaveComponent& c : sea_->waves.components()) {
    slope_bound_ += c.wave_number * c.amplitude;
    elevation_bound_ += c.amplitude;
  }
  for (size_t i = 0; i < members_.size(); ++i) {
    if (const std::string problem = validate(members_[i]); !problem.empty())
      throw std::invalid_argument("member " + members_[i].name + ": " + problem);
    MemberDiscretisation d = discretise(members_[i], static_cast<int>(i));
    if (members_[i].potential_flow) {
      const bool hydrostatics = terms_ == MemberLoadTerms::potential_flow_hydrostatics;
      for (Strip& s : d.strips) s.terms = hydrostatics ? StripTerms::hydrostatics : StripTerms::drag;
      for (Face& f : d.faces) {  // the potential flow has the faces' inertia; CdEnd stays (heave-plate drag)
        f.added_mass_volume = 0.0;
        f.added_inertia_volume = 0.0;
      }
      if (hydrostatics) d.faces.clear();
    } else if (terms_ == MemberLoadTerms::potential_flow_hydrostatics) {
      continue;
    }
    strips_.insert(strips_.end(), d.strips.begin(), d.strips.end());
    faces_.insert(faces_.end(), d.faces.begin(), d.faces.end());
  }
}

MemberLoads::Components MemberLoads::components(double t, const BodyMotion<double>& m) const {
  Components c;
  for (const Strip& s : strips_) {
    const StripLoad<double> load = strip_load(s, t, m);
    if (!load.wet) continue;
    c.buoyancy += m.generalized_force(load.point, load.buoyancy) +
                  m.generalized_wrench(Vector3::Zero(), load.waterplane_moment);
    c.froude_krylov += m.generalized_force(load.point, load.froude_krylov);
    c.added_mass += m.generalized_force(load.point, load.added_mass);
    c.drag += m.generalized_force(load.point, load.drag);
  }
  for (const Face& f : faces_) {
    const PointMotion<double> p = m.point(f.centre);
    if (!(p.position.z() < sea_->elevation(p.position.x(), p.position.y(), t))) continue;
    const FaceLoad<double> load = face_load(f, p, m, t);
    c.added_mass += m.generalized_force(p.position, load.added_mass) + m.generalized_wrench(Vector3::Zero(), load.moment);
    c.drag += m.generalized_force(p.position, load.drag);
  }
  return c;
}

double MemberLoads::submerged_volume(double t, const BodyMotion<double>& m) const {
  double volume = 0.0;
  for (const Strip& s : strips_) volume += strip_load(s, t, m).wetted_volume;
  return volume;
}

}  // namespace floatdyn
