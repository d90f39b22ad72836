// A prescribed motion of one point (a fairlead driven without a body): position, velocity and
// acceleration as functions of time, for LineProblem.
//
//   fixed:     r(t) = r0
//   harmonic:  r(t) = r0 + rho(t) A sin(2 pi t / T + phi), with the optional start-up ramp
//              rho(t) = (1 - cos(pi t / T_r)) / 2 for 0 <= t < T_r, 1 after, 0 before (so a run
//              starting at rest at r0 has no jump in velocity); r', r'' by the product rule
//   table:     a natural cubic spline through (t_k, r_k), k = 0..n-1 (C2: the acceleration is
//              continuous and zero at both ends), per coordinate
#pragma once

#include <vector>

#include "models/common/vec.hpp"
#include "models/structure/body_motion.hpp"

namespace floatdyn {

class PrescribedMotion {
 public:
  PrescribedMotion() = default;  // fixed at the origin
  static PrescribedMotion fixed(const Vector3& position);
  // amplitude A (m, a vector), period T > 0 (s), phase phi (rad), ramp_time T_r >= 0 (s).
  static PrescribedMotion harmonic(const Vector3& mean, const Vector3& amplitude, double period, double phase = 0.0,
                                   double ramp_time = 0.0);
  // times strictly increasing, at least two; positions (m) one per time. Throws std::invalid_argument.
  static PrescribedMotion table(std::vector<double> times, std::vector<Vector3> positions);

  // Throws std::out_of_range for a time outside a table (by more than 1e-9 of its span).
  PointMotion<double> at(double t) const;

 private:
  enum class Kind { fixed, harmonic, table };
  Kind kind_ = Kind::fixed;
  Vector3 mean_ = Vector3::Zero();
  Vector3 amplitude_ = Vector3::Zero();
  double omega_ = 0.0;  // rad/s
  double phase_ = 0.0;
  double ramp_time_ = 0.0;
  std::vector<double> times_;
  std::vector<Vector3> positions_;
  std::vector<Vector3> second_derivatives_;  // spline moments r''(t_k), m/s^2
};

}  // namespace floatdyn
