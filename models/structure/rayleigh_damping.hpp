// Rayleigh (structural) damping, MODEL §1 Eq. 5-6: C = alpha M + beta K, with alpha and beta such that
// two target modes of circular frequencies w1, w2 (rad/s) get the damping ratios z1, z2:
//     alpha = 2 w1 w2 (z1 w2 - z2 w1) / (w2^2 - w1^2)   (1/s)
//     beta  = 2 (z2 w2 - z1 w1) / (w2^2 - w1^2)          (s)
// A mode of frequency w then has z(w) = alpha / (2 w) + beta w / 2. M is the mass including the added
// mass ([M] + [Ma] in the paper), K the stiffness, in the units of the generalised coordinates. For
// z1 w2 < z2 w1, alpha < 0 and modes well below w1 get negative damping (z < 0 for
// w < sqrt(-alpha / beta)): a slow surge mode under heave and pitch targets is the case to watch.
#pragma once

#include <Eigen/Core>

namespace floatdyn {

struct RayleighCoefficients {
  double alpha;  // 1/s, mass-proportional
  double beta;   // s, stiffness-proportional
};

// std::invalid_argument unless w1, w2 > 0 and finite, w1 != w2, z1, z2 >= 0.
RayleighCoefficients rayleigh_coefficients(double w1, double z1, double w2, double z2);

// z(w) = alpha / (2 w) + beta w / 2 for w > 0.
double rayleigh_damping_ratio(const RayleighCoefficients& c, double w);

// C = alpha M + beta K (any square size, Matrix6 for a rigid body).
template <int N>
Eigen::Matrix<double, N, N> rayleigh_damping(const RayleighCoefficients& c, const Eigen::Matrix<double, N, N>& mass,
                                             const Eigen::Matrix<double, N, N>& stiffness) {
  return c.alpha * mass + c.beta * stiffness;
}

}  // namespace floatdyn
