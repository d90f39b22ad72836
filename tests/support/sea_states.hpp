// Seas the tests share, at the OC4 site's depth (200 m): still water, and a regular wave with a sheared current.
#pragma once

#include "models/waves/sea_state.hpp"

namespace floatdyn::testing {

inline SeaState still_water() {
  WaveSettings s;
  s.depth = 200.0;
  SeaState sea;
  sea.waves = WaveField(s, {});
  return sea;
}

// A regular wave (H 6 m, T 12 s, heading 0.3 rad) and a 1/7 power-law current (0.6 m/s at the surface, heading 1 rad).
inline SeaState waves_and_current() {
  WaveSettings s;
  s.depth = 200.0;
  SeaState sea;
  sea.waves = WaveField::regular(s, 6.0, 12.0, 0.3);
  sea.current = Current::power_law(0.6, 1.0, 200.0);
  return sea;
}

}  // namespace floatdyn::testing
