// Central finite differences for Jacobian tests: df/dx_j ~ (f(x + h e_j) - f(x - h e_j)) / (2 h).
#pragma once

#include <functional>

#include <Eigen/Core>

namespace floatdyn::testing {

// Jacobian of f: R^n -> R^m at x, step h_j = step * (1 + |x_j|).
inline Eigen::MatrixXd central_difference(const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& f,
                                          const Eigen::VectorXd& x, double step = 1e-6) {
  const Eigen::VectorXd f0 = f(x);
  Eigen::MatrixXd J(f0.size(), x.size());
  for (Eigen::Index j = 0; j < x.size(); ++j) {
    const double h = step * (1.0 + std::abs(x[j]));
    Eigen::VectorXd xp = x, xm = x;
    xp[j] += h;
    xm[j] -= h;
    J.col(j) = (f(xp) - f(xm)) / (2.0 * h);
  }
  return J;
}

// max |A - B| / max(max |B|, floor): one relative error for a whole matrix.
inline double relative_difference(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double floor = 1e-12) {
  return (A - B).cwiseAbs().maxCoeff() / std::max(B.cwiseAbs().maxCoeff(), floor);
}

}  // namespace floatdyn::testing
