#include "src/system/linearisation.hpp"

#include <stdexcept>
#include <vector>

#include <Eigen/Dense>

namespace floatdyn {

namespace {

Eigen::MatrixXd system_matrix(SecondOrderProblem& p, const Eigen::VectorXd& q, double c_q, double c_a) {
  SparseMatrix J = p.pattern().make_matrix();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(q.size());
  if (p.jacobian(0.0, q, zero, zero, c_q, 0.0, c_a, J) != Status::ok)
    throw std::runtime_error("linearisation: the Jacobian cannot be evaluated (" + p.last_error() + ")");
  return Eigen::MatrixXd(J);
}

}  // namespace

Matrix6 platform_mass(SecondOrderProblem& problem, const Eigen::VectorXd& state) {
  return system_matrix(problem, state, 0.0, 1.0).topLeftCorner<6, 6>();
}

Matrix6 platform_stiffness(SecondOrderProblem& problem, const Eigen::VectorXd& state) {
  const Eigen::MatrixXd full = system_matrix(problem, state, 1.0, 0.0);
  // Coordinates that K does not couple (zero row and column: a potential-flow platform's radiation states,
  // which enter through their rates only) carry no stiffness and are left out of the condensation.
  std::vector<Eigen::Index> kept;
  for (Eigen::Index i = 0; i < full.rows(); ++i)
    if (i < 6 || full.row(i).cwiseAbs().maxCoeff() > 0.0 || full.col(i).cwiseAbs().maxCoeff() > 0.0) kept.push_back(i);
  Eigen::MatrixXd K(kept.size(), kept.size());
  for (std::size_t r = 0; r < kept.size(); ++r)
    for (std::size_t c = 0; c < kept.size(); ++c) K(r, c) = full(kept[r], kept[c]);
  const Eigen::Index n = K.rows() - 6;
  if (n == 0) return K;
  const Eigen::MatrixXd K_ll = K.bottomRightCorner(n, n);
  const Eigen::MatrixXd condensed = K_ll.partialPivLu().solve(K.bottomLeftCorner(n, 6));
  return K.topLeftCorner(6, 6) - K.topRightCorner(6, n) * condensed;
}

}  // namespace floatdyn
