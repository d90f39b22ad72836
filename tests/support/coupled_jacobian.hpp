// The Jacobian J = c_q dR/dq + c_v dR/dv + c_a dR/da of a CoupledSystem against central differences of its
// residual, for (c_q, c_v, c_a) = (1, 0, 0), (0, 1, 0) and (0, 0, 1) in turn, block by block (body x body,
// body x the rest, the rest x body, the rest x the rest), each relative to its own size so that a small coupling
// block is checked too.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include <Eigen/Core>

#include "src/system/coupled_system.hpp"
#include "tests/support/finite_difference.hpp"

namespace floatdyn::testing {

struct JacobianCheck {
  double step_q = 1e-7, step_v = 1e-5, step_a = 1e-5;  // relative central-difference steps
  double tolerance = 1e-6;                              // of each block's largest entry
  // The least scale of the body x rest block, as a fraction of J's largest entry (for a block that is exactly
  // zero, held to the differences' rounding).
  double body_rest_floor = 0.0;
  std::string what;                // for the failure message
};

inline void expect_coupled_jacobian_matches(CoupledSystem& p, double t, const Eigen::VectorXd& q,
                                            const Eigen::VectorXd& v, const Eigen::VectorXd& a,
                                            const JacobianCheck& check = {}) {
  const Eigen::Index n = q.size();
  const double c[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const double steps[3] = {check.step_q, check.step_v, check.step_a};
  for (int which = 0; which < 3; ++which) {
    SparseMatrix J = p.pattern().make_matrix();
    ASSERT_EQ(p.jacobian(t, q, v, a, c[which][0], c[which][1], c[which][2], J), Status::ok) << p.last_error();
    const auto f = [&](const Eigen::VectorXd& x) -> Eigen::VectorXd {
      Eigen::VectorXd qq = q, vv = v, aa = a, r(n);
      (which == 0 ? qq : which == 1 ? vv : aa) = x;
      EXPECT_EQ(p.residual(t, qq, vv, aa, r), Status::ok);
      return r;
    };
    const Eigen::MatrixXd fd = central_difference(f, which == 0 ? q : which == 1 ? v : a, steps[which]);
    const Eigen::MatrixXd exact(J);
    const Eigen::Index l = n - 6;
    const std::string where = check.what + " (c " + std::to_string(which) + ")";
    EXPECT_LT(relative_difference(exact.topLeftCorner(6, 6), fd.topLeftCorner(6, 6)), check.tolerance) << where;
    if (l == 0) continue;
    EXPECT_LT(relative_difference(exact.topRightCorner(6, l), fd.topRightCorner(6, l),
                                  std::max(1e-12, check.body_rest_floor * fd.cwiseAbs().maxCoeff())),
              check.tolerance) << where;
    EXPECT_LT(relative_difference(exact.bottomLeftCorner(l, 6), fd.bottomLeftCorner(l, 6)), check.tolerance) << where;
    EXPECT_LT(relative_difference(exact.bottomRightCorner(l, l), fd.bottomRightCorner(l, l)), check.tolerance)
        << where;
  }
}

}  // namespace floatdyn::testing
