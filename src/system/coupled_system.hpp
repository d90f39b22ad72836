// The coupled system as the integrators see it: one SecondOrderProblem whose coordinates are the
// platform's six (surge, sway, heave, roll, pitch, yaw), with quasi-static mooring and hydrodynamics as
// loads on the body. The Jacobian J = c_q dR/dq + c_v dR/dv + c_a dR/da is exact: column j is the
// derivative of R along (c_q e_j, c_v e_j, c_a e_j), one dual-number pass for all six columns.
#pragma once

#include <exception>
#include <memory>
#include <string>
#include <vector>

#include "integrators/problem.hpp"
#include "models/structure/rigid_body.hpp"

namespace floatdyn {

class CoupledSystem : public SecondOrderProblem {
 public:
  explicit CoupledSystem(std::shared_ptr<const RigidBody> body);

  int size() const override { return body_dofs; }
  const SparsePattern& pattern() const override { return pattern_; }
  Status residual(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& a,
                  Eigen::VectorXd& r) override;
  Status jacobian(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& a,
                  double c_q, double c_v, double c_a, SparseMatrix& J) override;
  std::string coordinate_name(int i) const override;
  std::string last_error() const override { return last_error_; }

  const RigidBody& body() const { return *body_; }
  // Which coordinates are angles (rad); the others are lengths (m). For tolerances with units.
  std::vector<bool> angle_coordinates() const;
  static const char* coordinate_label(int i);  // "surge", ..., "yaw"

 private:
  Status fail(const std::exception& e);

  std::shared_ptr<const RigidBody> body_;
  SparsePattern pattern_;
  std::string last_error_;
};

}  // namespace floatdyn
