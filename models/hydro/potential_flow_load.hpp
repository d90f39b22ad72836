// The potential-flow loads on a rigid body that need no memory of its motion (issue 14; HydroDyn's PotMod = 1
// without the radiation memory, which CoupledSystem carries as states or as a convolution, radiation_memory.hpp):
//
//     Q = -A_inf q'' + X(t)                                                              N, N m
//
// A_inf the infinite-frequency added mass (kg, kg m, kg m^2; with it the body's mass matrix is M + A_inf) and
// X(t) the first-order wave excitation of the sea's components (wave_excitation.hpp), both about the BEM
// reference point, which is the body's reference point. Linear potential-flow theory: the coefficients act
// on the coordinates themselves (translations of the reference point and Tait-Bryan angles, which agree with
// the small rotations of the BEM solution to first order), and the excitation is taken at the mean position.
#pragma once

#include <string>

#include "models/hydro/wave_excitation.hpp"
#include "models/structure/body_load.hpp"

namespace floatdyn {

class PotentialFlowLoad : public BodyLoadFor<PotentialFlowLoad> {
 public:
  PotentialFlowLoad(const Matrix6& infinite_frequency_added_mass, WaveExcitation excitation)
      : added_mass_(infinite_frequency_added_mass), excitation_(std::move(excitation)) {}
  std::string name() const override { return "potential_flow"; }

  const Matrix6& infinite_frequency_added_mass() const { return added_mass_; }
  Vector6 excitation(double t) const { return excitation_.force(t); }

  template <class T>
  Vec6<T> evaluate(double t, const BodyMotion<T>& m) const {
    return excitation_.force(t).cast<T>() - added_mass_.cast<T>() * m.accelerations;
  }

 private:
  Matrix6 added_mass_;
  WaveExcitation excitation_;
};

}  // namespace floatdyn
