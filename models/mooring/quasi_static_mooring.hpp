// Quasi-static mooring on a rigid body: each line's fairlead is a body point, its force comes from the
// elastic catenary (quasi_static_line.hpp) at the fairlead's current world position, with the exact
// derivative through the catenary's sensitivity.
#pragma once

#include <vector>

#include "models/mooring/quasi_static_line.hpp"
#include "models/structure/body_load.hpp"

namespace floatdyn {

struct MooredLine {
  QuasiStaticLine line;
  Vector3 fairlead;  // m, body frame
};

class QuasiStaticMooring : public BodyLoadFor<QuasiStaticMooring> {
 public:
  explicit QuasiStaticMooring(std::vector<MooredLine> lines) : lines_(std::move(lines)) {}
  std::string name() const override { return "mooring"; }
  const std::vector<MooredLine>& lines() const { return lines_; }

  template <class T>
  Vec6<T> evaluate(double /*t*/, const BodyMotion<T>& m) const {
    Vec6<T> Q = Vec6<T>::Zero();
    for (const MooredLine& l : lines_) {
      const Vec3<T> r = m.point_position(l.fairlead);
      Q += m.generalized_force(r, l.line.fairlead_force(r));
    }
    return Q;
  }

  // The catenary state of each line for the body at rest in pose q.
  std::vector<CatenarySolution> line_states(const BodyMotion<double>& m) const {
    std::vector<CatenarySolution> out;
    out.reserve(lines_.size());
    for (const MooredLine& l : lines_) out.push_back(l.line.solve(m.point_position(l.fairlead)));
    return out;
  }

 private:
  std::vector<MooredLine> lines_;
};

}  // namespace floatdyn
