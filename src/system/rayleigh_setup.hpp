// Rayleigh damping of a model (MODEL §1, Eq. 5-6): C = alpha (M + M_a) + beta K, with alpha, beta from the two
// target modes of hydro.rayleigh_damping and M + M_a = dR/da, K = dR/dq of the undamped system at its still-water
// equilibrium q_eq.
#pragma once

#include "models/common/vec.hpp"
#include "src/io/model_description.hpp"

namespace floatdyn {

// Zero when the model asks for no Rayleigh damping. `equilibrium`: the whole state (with dynamic lines'
// coordinates) or the platform's six coordinates (the lines then on their catenaries); with dynamic lines
// M + M_a and K are the platform block, the lines' coordinates held fixed.
Matrix6 rayleigh_damping_matrix(const ModelDescription& model, const Eigen::VectorXd& equilibrium);

// The model with its Rayleigh damping added to platform.linear damping (what the run integrates).
ModelDescription with_rayleigh_damping(const ModelDescription& model, const Eigen::VectorXd& equilibrium);

}  // namespace floatdyn
