// Frequency-dependent radiation coefficients of one rigid body from a potential-flow (BEM) solution, as a
// WAMIT .1 file gives them once made dimensional: at each circular frequency w_k the 6 x 6 added mass
// A(w_k) (kg, kg m, kg m^2) and radiation damping B(w_k) (kg/s, kg m/s, kg m^2/s), DOFs surge, sway, heave,
// roll, pitch, yaw about the BEM reference point; and the limits A(0) and A(inf) where the solution has them.
// The radiation force of a motion x(t) is F = -A(w) x'' - B(w) x' in the frequency domain, or in the time
// domain (Cummins) F = -A_inf x'' - int_0^t K(t - s) x'(s) ds with K from B (retardation_kernel.hpp).
#pragma once

#include <optional>
#include <vector>

#include "models/common/vec.hpp"

namespace floatdyn {

struct RadiationCoefficients {
  std::vector<double> omega;         // rad/s, strictly ascending, > 0
  std::vector<Matrix6> added_mass;   // A(w_k)
  std::vector<Matrix6> damping;      // B(w_k)
  std::optional<Matrix6> added_mass_zero_frequency;      // A(0)
  std::optional<Matrix6> added_mass_infinite_frequency;  // A(inf)
};

}  // namespace floatdyn
