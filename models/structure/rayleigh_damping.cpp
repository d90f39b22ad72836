#include "models/structure/rayleigh_damping.hpp"

#include <cmath>
#include <stdexcept>

namespace floatdyn {

RayleighCoefficients rayleigh_coefficients(double w1, double z1, double w2, double z2) {
  if (!(w1 > 0.0) || !(w2 > 0.0) || !std::isfinite(w1) || !std::isfinite(w2))
    throw std::invalid_argument("rayleigh_coefficients: the target frequencies must be finite and > 0");
  if (w1 == w2) throw std::invalid_argument("rayleigh_coefficients: the two target frequencies must differ");
  if (!(z1 >= 0.0) || !(z2 >= 0.0) || !std::isfinite(z1) || !std::isfinite(z2))
    throw std::invalid_argument("rayleigh_coefficients: the damping ratios must be finite and >= 0");
  const double d = w2 * w2 - w1 * w1;  // rad^2/s^2
  return {2.0 * w1 * w2 * (z1 * w2 - z2 * w1) / d, 2.0 * (z2 * w2 - z1 * w1) / d};
}

double rayleigh_damping_ratio(const RayleighCoefficients& c, double w) {
  if (!(w > 0.0)) throw std::invalid_argument("rayleigh_damping_ratio: w must be > 0");
  return c.alpha / (2.0 * w) + c.beta * w / 2.0;
}

}  // namespace floatdyn
