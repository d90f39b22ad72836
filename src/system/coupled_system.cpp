#include "src/system/coupled_system.hpp"

#include <array>
#include <cmath>

namespace floatdyn {

namespace {

constexpr std::array<const char*, body_dofs> labels = {"surge", "sway", "heave", "roll", "pitch", "yaw"};

bool all_finite(const Eigen::VectorXd& x) { return x.allFinite(); }

}  // namespace

CoupledSystem::CoupledSystem(std::shared_ptr<const RigidBody> body)
    : body_(std::move(body)), pattern_(SparsePattern::dense(body_dofs)) {}

std::vector<bool> CoupledSystem::angle_coordinates() const {
  std::vector<bool> angle(static_cast<size_t>(size()), false);
  for (int i = 3; i < body_dofs; ++i) angle[static_cast<size_t>(i)] = true;
  return angle;
}

const char* CoupledSystem::coordinate_label(int i) { return labels.at(static_cast<size_t>(i)); }

std::string CoupledSystem::coordinate_name(int i) const {
  if (i >= 0 && i < body_dofs) return std::string("platform.") + labels[static_cast<size_t>(i)];
  return SecondOrderProblem::coordinate_name(i);
}

Status CoupledSystem::fail(const std::exception& e) {
  last_error_ = e.what();
  return Status::recoverable;
}

Status CoupledSystem::residual(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                               const Eigen::VectorXd& a, Eigen::VectorXd& r) {
  try {
    const Vector6 rb = body_->residual<double>(t, q.head<6>(), v.head<6>(), a.head<6>());
    r.head<6>() = rb;
  } catch (const std::exception& e) {
    return fail(e);
  }
  if (!all_finite(r)) {
    last_error_ = "the residual is not finite";
    return Status::recoverable;
  }
  return Status::ok;
}

Status CoupledSystem::jacobian(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                               const Eigen::VectorXd& a, double c_q, double c_v, double c_a,
                               SparseMatrix& J) {
  Vec6<BodyDual> qd, vd, ad;
  for (int j = 0; j < body_dofs; ++j) {
    qd[j] = BodyDual(q[j]);
    vd[j] = BodyDual(v[j]);
    ad[j] = BodyDual(a[j]);
    qd[j].d[j] = c_q;
    vd[j].d[j] = c_v;
    ad[j].d[j] = c_a;
  }
  Vec6<BodyDual> rd;
  try {
    rd = body_->residual<BodyDual>(t, qd, vd, ad);
  } catch (const std::exception& e) {
    return fail(e);
  }
  for (int i = 0; i < body_dofs; ++i)
    for (int j = 0; j < body_dofs; ++j) {
      const double value = rd[i].d[j];
      if (!std::isfinite(value)) {
        last_error_ = "the Jacobian entry (" + coordinate_name(i) + ", " + coordinate_name(j) + ") is not finite";
        return Status::recoverable;
      }
      add_to_pattern(J, i, j, value);
    }
  return Status::ok;
}

}  // namespace floatdyn
