#include "src/system/rayleigh_setup.hpp"

#include <numbers>

#include "models/structure/rayleigh_damping.hpp"
#include "src/system/model_builder.hpp"

namespace floatdyn {

namespace {

Matrix6 system_matrix(SecondOrderProblem& p, const Vector6& q, double c_q, double c_a) {
  SparseMatrix J = p.pattern().make_matrix();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(6);
  p.jacobian(0.0, q, zero, zero, c_q, 0.0, c_a, J);
  return Matrix6(Eigen::MatrixXd(J));
}

}  // namespace

Matrix6 rayleigh_damping_matrix(const ModelDescription& model, const Vector6& equilibrium) {
  const RayleighDescription& r = model.hydro.rayleigh;
  if (!r.enabled) return Matrix6::Zero();
  BuiltModel still = build_model(model, SeaCondition::still_water);
  const Matrix6 M = system_matrix(*still.system, equilibrium, 0.0, 1.0);
  const Matrix6 K = system_matrix(*still.system, equilibrium, 1.0, 0.0);
  const double two_pi = 2.0 * std::numbers::pi;
  const RayleighCoefficients c = rayleigh_coefficients(two_pi / r.period1, r.ratio1, two_pi / r.period2, r.ratio2);
  return rayleigh_damping<6>(c, M, K);
}

ModelDescription with_rayleigh_damping(const ModelDescription& model, const Vector6& equilibrium) {
  ModelDescription out = model;
  out.linear_damping += rayleigh_damping_matrix(model, equilibrium);
  out.hydro.rayleigh.enabled = false;
  return out;
}

}  // namespace floatdyn
