// OC4 DeepCwind line 1 (MODEL §6, Robertson et al. 2014): the ends the line tests share (m, world frame:
// span 796.732 m, height 186 m, depth 200 m), and its chain.
#pragma once

#include "models/common/vec.hpp"
#include "models/mooring/line_type.hpp"

namespace floatdyn::testing {

inline const Vector3 oc4_anchor(418.8, 725.383, -200.0);
inline const Vector3 oc4_fairlead(20.434, 35.393, -14.0);

// The OC4 chain: diameter 0.0766 m, 113.35 kg/m in air, EA 7.536e8 N (the type's other coefficients its defaults).
inline LineType oc4_type() {
  LineType t;
  t.diameter = 0.0766;
  t.mass_per_length = 113.35;
  t.axial_stiffness = 7.536e8;
  return t;
}

}  // namespace floatdyn::testing
