#include "models/hydro/member_loads.hpp"

#include <stdexcept>

namespace floatdyn {

MemberLoads::MemberLoads(std::shared_ptr<const SeaState> sea, std::vector<Member> members)
    : sea_(std::move(sea)), members_(std::move(members)) {
  for (const WaveComponent& c : sea_->waves.components()) slope_bound_ += c.wave_number * c.amplitude;
  for (size_t i = 0; i < members_.size(); ++i) {
    if (const std::string problem = validate(members_[i]); !problem.empty())
      throw std::invalid_argument("member " + members_[i].name + ": " + problem);
    MemberDiscretisation d = discretise(members_[i], static_cast<int>(i));
    strips_.insert(strips_.end(), d.strips.begin(), d.strips.end());
    faces_.insert(faces_.end(), d.faces.begin(), d.faces.end());
  }
}

double MemberLoads::submerged_volume(double t, const BodyMotion<double>& m) const {
  double volume = 0.0;
  for (const Strip& s : strips_) volume += strip_load(s, t, m).wetted_volume;
  return volume;
}

}  // namespace floatdyn
