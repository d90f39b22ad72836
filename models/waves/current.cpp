#include "models/waves/current.hpp"

#include <stdexcept>

namespace floatdyn {

Current Current::uniform(double speed, double heading) {
  Current c;
  c.profile_ = Profile::uniform;
  c.speed_ = speed;
  c.cos_b_ = std::cos(heading);
  c.sin_b_ = std::sin(heading);
  return c;
}

Current Current::power_law(double surface_speed, double heading, double depth, double exponent) {
  if (!(depth > 0.0) || std::isinf(depth))
    throw std::invalid_argument("Current::power_law: depth must be finite and > 0");
  if (!(exponent > 0.0)) throw std::invalid_argument("Current::power_law: exponent must be > 0");
  Current c = uniform(surface_speed, heading);
  c.profile_ = Profile::power_law;
  c.depth_ = depth;
  c.exponent_ = exponent;
  return c;
}

}  // namespace floatdyn
