// Mass properties of a rigid body and the combination of rigid masses (platform, ballast, tower, RNA).
#pragma once

#include <string>
#include <vector>

#include "models/common/vec.hpp"

namespace floatdyn {

struct MassProperties {
  double mass = 0.0;                              // kg
  Vector3 centre_of_gravity = Vector3::Zero();    // m, body frame
  Matrix3 inertia_about_cog = Matrix3::Zero();    // kg m^2, body frame, about the centre of gravity

  // Inertia about the body origin (parallel-axis theorem): I_O = I_G + m (|c|^2 I - c c^T).
  Matrix3 inertia_about_origin() const;
  // The 6 x 6 rigid-body mass matrix about the origin for (translation, small rotation) coordinates,
  // [[m I, -m [c]x], [m [c]x, I_O]] with [c]x the cross-product matrix of the centre of gravity (kinetic
  // energy (1/2) m |x' + theta' x c|^2 + ...; e.g. M_15 = m z_g).
  Matrix6 mass_matrix() const;
};

// A named rigid mass, as given in a model file.
struct RigidMass {
  std::string name;
  MassProperties properties;
};

// The single rigid body equivalent to several rigid masses: total mass, combined centre of gravity and
// inertia about it.
MassProperties combine(const std::vector<RigidMass>& masses);

}  // namespace floatdyn
