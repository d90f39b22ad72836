// One quasi-static mooring line (MODEL §4): an elastic catenary between an anchor fixed on the seabed
// and a fairlead that moves with a body. The line has no state of its own; its force on the fairlead
// follows from the fairlead position alone.
#pragma once

#include <cmath>
#include <optional>
#include <string>

#include "models/common/vec.hpp"
#include "models/mooring/catenary.hpp"

namespace floatdyn {

// Not thread-safe: every solve warm-starts Newton from the previous solution, kept in a mutable
// cache, so one object must not be used from two threads at once (copy it per thread instead).
class QuasiStaticLine {
 public:
  // anchor: world coordinates, m; the seabed is the horizontal plane through it.
  QuasiStaticLine(std::string name, CatenaryLine line, Vector3 anchor);

  const std::string& name() const { return name_; }
  const CatenaryLine& line() const { return line_; }
  const Vector3& anchor() const { return anchor_; }

  // Force exerted BY the line ON the fairlead (N, world frame) for a fairlead at r (world, m):
  //   F = (-H (r_x - a_x) / x, -H (r_y - a_y) / x, -V),  x = |(r - a)_horizontal|, z = r_z - a_z.
  // For T = Dual<N> the derivatives come from d(H, V)/d(x, z) (catenary_sensitivity) and the chain
  // rule through x and z; the Newton solve itself runs in double.
  template <class T>
  Vec3<T> fairlead_force(const Vec3<T>& fairlead) const;

  // The catenary state at that fairlead position (world, m).
  CatenarySolution solve(const Vector3& fairlead) const;

 private:
  // Below this fraction of the line length the span counts as zero for the force direction: the line
  // is vertical, and H / x is replaced by its limit dH/dx.
  static constexpr double vertical_span_fraction = 1e-6;

  std::string name_;
  CatenaryLine line_;
  Vector3 anchor_;
  mutable std::optional<CatenarySolution> last_solution_;
};

template <class T>
Vec3<T> QuasiStaticLine::fairlead_force(const Vec3<T>& fairlead) const {
  using std::sqrt;
  const CatenarySolution s = solve(values_of(fairlead));
  const Eigen::Matrix2d sensitivity = catenary_sensitivity(line_, s);
  const T dx = fairlead[0] - anchor_[0];
  const T dy = fairlead[1] - anchor_[1];
  const T height = fairlead[2] - anchor_[2];
  const double x0 = std::sqrt(value_of(dx) * value_of(dx) + value_of(dy) * value_of(dy));
  const double z0 = value_of(height);
  if (x0 < vertical_span_fraction * line_.length) {
    // Vertical line: H = (dH/dx) x to first order, and dV/dx = 0 by symmetry.
    const T v = s.fairlead_v + sensitivity(1, 1) * (height - z0);
    return Vec3<T>(-sensitivity(0, 0) * dx, -sensitivity(0, 0) * dy, -v);
  }
  // (H, V) to first order about the solved point: exact value, exact first derivatives.
  const T span = sqrt(dx * dx + dy * dy);
  const T h = s.fairlead_h + sensitivity(0, 0) * (span - x0) + sensitivity(0, 1) * (height - z0);
  const T v = s.fairlead_v + sensitivity(1, 0) * (span - x0) + sensitivity(1, 1) * (height - z0);
  return Vec3<T>(-h * dx / span, -h * dy / span, -v);
}

}  // namespace floatdyn
