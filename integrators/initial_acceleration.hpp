// R(t0, q0, v0, a) = 0 for a, as Newton sees it: the consistent start of an integrator that carries a as part
// of its state (Newmark, HHT, ESDIRK). Jacobian dR/da (c_q = c_v = 0, c_a = 1): one linear solve if R is linear
// in a.
#pragma once

#include <string>

#include <Eigen/Core>

#include "integrators/newton_solver.hpp"
#include "integrators/problem.hpp"

namespace floatdyn {

class InitialAccelerationSystem final : public NonlinearSystem {
 public:
  // Keeps references: problem, q, v and a must outlive the system; a is the iterate (its value the first guess).
  InitialAccelerationSystem(SecondOrderProblem& problem, double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                            Eigen::VectorXd& a)
      : problem_(problem), t_(t), q_(q), v_(v), a_(a) {}

  Status residual(Eigen::VectorXd& r) override { return problem_.residual(t_, q_, v_, a_, r); }
  Status jacobian(SparseMatrix& J) override { return problem_.jacobian(t_, q_, v_, a_, 0.0, 0.0, 1.0, J); }
  void correct(const Eigen::VectorXd& da) override { a_ += da; }
  const Eigen::VectorXd& unknowns() const override { return a_; }
  std::string coordinate_name(Index i) const override { return problem_.coordinate_name(static_cast<int>(i)); }
  std::string last_error() const override { return problem_.last_error(); }

 private:
  SecondOrderProblem& problem_;
  double t_;
  const Eigen::VectorXd &q_, &v_;
  Eigen::VectorXd& a_;
};

}  // namespace floatdyn
