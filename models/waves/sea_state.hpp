// Waves plus current: the undisturbed flow the hydrodynamic models ask for.
#pragma once

#include "models/common/vec.hpp"
#include "models/waves/current.hpp"
#include "models/waves/wave_field.hpp"

namespace floatdyn {

struct SeaState {
  WaveField waves;  // default: still deep water with the default WaveSettings
  Current current;  // default: none

  double rho() const { return waves.settings().rho; }      // kg/m^3
  double g() const { return waves.settings().g; }          // m/s^2
  double depth() const { return waves.settings().depth; }  // m

  template <class T>
  T elevation(const T& x, const T& y, double t) const {
    return waves.elevation(x, y, t);
  }

  // Wave flow plus the current velocity at the profile height (the stretched z' with Wheeler
  // stretching, min(z, 0) without); zero above the surface.
  template <class T>
  FlowAt<T> flow(const Vec3<T>& p, double t) const {
    FlowSample<T> s = waves.sample(p, t);
    if (s.wet && !current.none()) s.flow.velocity += current.velocity(s.profile_z);
    return s.flow;
  }
};

}  // namespace floatdyn
