// Problems that fail on purpose, for the integrators' failure tests (IDA, CVODE, ESDIRK): the undamped oscillator of
// analytic_problems.hpp whose residual turns NaN, refuses once as recoverable, or is fatal, past a given time.
#pragma once

#include <limits>
#include <string>

#include "analytic_problems.hpp"

namespace floatdyn {
namespace failing {

using analytic::UndampedOscillator;

// The residual is NaN from t_bad on (coordinate "platform.heave").
class NanResidual : public UndampedOscillator {
 public:
  explicit NanResidual(double t_bad) : UndampedOscillator(1.0, "platform.heave"), t_bad_(t_bad) {}
  Status residual(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& a,
                  Eigen::VectorXd& r) override {
    UndampedOscillator::residual(t, q, v, a, r);
    if (t >= t_bad_) r[0] = std::numeric_limits<double>::quiet_NaN();
    return Status::ok;
  }

 private:
  double t_bad_;
};

// The first residual asked for in (t_from, t_to] is refused as recoverable; every other is the oscillator's.
class RecoverableOnce : public UndampedOscillator {
 public:
  RecoverableOnce(double t_from, double t_to) : UndampedOscillator(1.0), t_from_(t_from), t_to_(t_to) {}
  Status residual(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& a,
                  Eigen::VectorXd& r) override {
    if (t > t_from_ && t <= t_to_ && refused_ == 0) {
      ++refused_;
      return Status::recoverable;
    }
    return UndampedOscillator::residual(t, q, v, a, r);
  }
  std::string last_error() const override { return "fairlead outside the line's reach"; }
  int refused() const { return refused_; }

 private:
  double t_from_, t_to_;
  int refused_ = 0;
};

// Fatal after t = 0.2 s, with the explanation "mooring line 3 broke".
class FatalAfter : public UndampedOscillator {
 public:
  FatalAfter() : UndampedOscillator(1.0) {}
  Status residual(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& a,
                  Eigen::VectorXd& r) override {
    if (t > 0.2) return Status::fatal;
    return UndampedOscillator::residual(t, q, v, a, r);
  }
  std::string last_error() const override { return "mooring line 3 broke"; }
};

}  // namespace failing
}  // namespace floatdyn
