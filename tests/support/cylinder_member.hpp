// A uniform cylindrical platform member (models/hydro/member.hpp) for the hydrodynamics tests: diameter d (m), transverse
// Ca and Cd, no end coefficients, strips at most dl (m) long.
#pragma once

#include <string>

#include "models/hydro/member.hpp"

namespace floatdyn::testing {

inline Member cylinder(const std::string& name, Vector3 a, Vector3 b, double d, double ca, double cd, double dl) {
  Member m;
  m.name = name;
  m.end_a = a;
  m.end_b = b;
  m.stations = {0.0, 1.0};
  m.diameters = {d, d};
  m.added_mass = {ca, ca};
  m.drag = {cd, cd};
  m.end_added_mass = {0.0, 0.0};
  m.end_drag = {0.0, 0.0};
  m.max_strip_length = dl;
  return m;
}

}  // namespace floatdyn::testing
