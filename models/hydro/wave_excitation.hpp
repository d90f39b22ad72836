// First-order wave excitation of a body from a potential-flow table (excitation_table.hpp), for the same
// wave components the Morison model sees (WaveField: one regular wave, or the seeded components of an
// irregular sea, wave_synthesis.hpp).
//
// A component eta_j = a_j cos(k_j (x cos b_j + y sin b_j) - w_j t + phase_j) has, at the BEM reference
// point's still-water position (x0, y0), the complex elevation Re{A_j e^{i w_j t}} with
//     A_j = a_j e^{-i (k_j (x0 cos b_j + y0 sin b_j) + phase_j)},
// and in WAMIT's convention loads the body with Re{A_j X(w_j, b_j) e^{i w_j t}}. So
//     F(t) = r(t) sum_j Re{A_j X(w_j, b_j) e^{i w_j t}}                                   N, N m
// with r(t) the sea's start-up ramp, about the reference point, in the global frame: the linear
// (first-order) load on the body at rest, independent of its motion. X is interpolated from the table
// once per component at construction.
#pragma once

#include <complex>
#include <vector>

#include "models/common/vec.hpp"
#include "models/hydro/excitation_table.hpp"
#include "models/waves/wave_field.hpp"

namespace floatdyn {

class WaveExcitation {
 public:
  WaveExcitation() = default;  // no waves: zero load
  // Every component's frequency and heading within the table, else std::invalid_argument (excitation_at).
  WaveExcitation(const ExcitationTable& table, const WaveField& waves, double x0 = 0.0, double y0 = 0.0);

  Vector6 force(double t) const;
  std::size_t component_count() const { return loads_.size(); }

 private:
  std::vector<ComplexVector6> loads_;  // A_j X(w_j, b_j)
  std::vector<double> omega_;          // rad/s
  WaveSettings settings_;
  WaveField ramp_source_;              // for r(t) only (no components)
};

}  // namespace floatdyn
