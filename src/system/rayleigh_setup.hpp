// Rayleigh damping of a model (MODEL §1, Eq. 5-6): C = alpha (M + M_a) + beta K, with alpha, beta from the two
// target modes of hydro.rayleigh_damping and M + M_a = dR/da, K = dR/dq of the undamped system at its still-water
// equilibrium q_eq.
#pragma once

#include "models/common/vec.hpp"
#include "src/io/model_description.hpp"

namespace floatdyn {

// Zero when the model asks for no Rayleigh damping.
Matrix6 rayleigh_damping_matrix(const ModelDescription& model, const Vector6& equilibrium);

// The model with its Rayleigh damping added to platform.linear damping (what the run integrates).
ModelDescription with_rayleigh_damping(const ModelDescription& model, const Vector6& equilibrium);

}  // namespace floatdyn
