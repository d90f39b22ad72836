// OC4 DeepCwind line 1 (MODEL §6, Robertson et al. 2014): the ends the line tests share (m, world frame:
// span 796.732 m, height 186 m, depth 200 m).
#pragma once

#include "models/common/vec.hpp"

namespace floatdyn::testing {

inline const Vector3 oc4_anchor(418.8, 725.383, -200.0);
inline const Vector3 oc4_fairlead(20.434, 35.393, -14.0);

}  // namespace floatdyn::testing
