// The one interface between physics and numerics.
//
// The whole coupled system is one second-order residual in generalised coordinates q (q' = v, v' = a):
//
//     R(t, q, v, a) = M(q, v) a - f(t, q, v) = 0          (n rows; some rows may be algebraic)
//
// An integrator needs from it only the residual, the iteration matrix
//
//     J = c_q dR/dq + c_v dR/dv + c_a dR/da
//
// on a sparsity pattern fixed for the whole run, which rows are algebraic, and optionally event
// functions. The coefficients each integrator passes are tabulated in docs/architecture.md.
// Nothing here knows what the coordinates mean; names are for messages only.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "integrators/sparse_pattern.hpp"

namespace floatdyn {

// The outcome of a residual or Jacobian evaluation. Never an exception across a C callback.
enum class Status {
  ok,           // evaluated
  recoverable,  // not evaluable here (e.g. a state outside the model's domain): retry with a smaller step
  fatal,        // stop the integration
};

// What an event handler asks the integrator to do after it changed the state or the constraint set.
enum class EventAction {
  continue_integration,  // nothing changed that the integrator must know about
  reinitialise,          // the state or the algebraic rows changed: restart from (t, q, v)
  stop,                  // end the run here
};

// Where an integrator that enforces the equation between two instants evaluates it (HHT-alpha): with the step
// from t0 to t1 = t0 + h and the weight w = 1 + alpha, the arguments it passes are
//   t = t0 + w h,   q = (1 - w) q(t0) + w q(t1),   v = (1 - w) v(t0) + w v(t1),   a = a(t1).
// w = 1 is the end of the step (Newmark).
struct BlendedInstant {
  double start = 0.0;   // s, t0
  double step = 0.0;    // s, h
  double weight = 1.0;  // -, w
  double time() const { return start + weight * step; }  // s
  double end() const { return start + step; }            // s, t1
};

class SecondOrderProblem {
 public:
  virtual ~SecondOrderProblem() = default;

  // Number of generalised coordinates n.
  virtual int size() const = 0;

  // Sparsity of the n x n iteration matrix J; fixed for the run, includes the diagonal and every entry
  // that any coupling or contact state may ever fill.
  virtual const SparsePattern& pattern() const = 0;

  // r = R(t, q, v, a).
  virtual Status residual(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                          const Eigen::VectorXd& a, Eigen::VectorXd& r) = 0;

  // J = c_q dR/dq + c_v dR/dv + c_a dR/da. J arrives with the pattern's structure and its values
  // zeroed; the problem writes values only (SparseMatrix::coeffRef on existing entries, or
  // the helper add_to_pattern).
  virtual Status jacobian(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                          const Eigen::VectorXd& a, double c_q, double c_v, double c_a,
                          SparseMatrix& J) = 0;

  // R and J at a blended instant, with (q, v, a) blended as BlendedInstant says. A problem whose residual takes
  // time-dependent inputs that stand for states (the prescribed motion of a point the unknowns are tied to)
  // must blend those inputs the same way, or the equation mixes a blended state with an exact input; the
  // defaults evaluate at instant.time(), right for loads (waves, forcing) that HHT takes at t0 + w h.
  virtual Status blended_residual(const BlendedInstant& instant, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                  const Eigen::VectorXd& a, Eigen::VectorXd& r) {
    return residual(instant.time(), q, v, a, r);
  }
  virtual Status blended_jacobian(const BlendedInstant& instant, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                  const Eigen::VectorXd& a, double c_q, double c_v, double c_a, SparseMatrix& J) {
    return jacobian(instant.time(), q, v, a, c_q, c_v, c_a, J);
  }
  // Both at once, for a Newton iteration that needs a fresh J at the point of its residual: a problem whose
  // Jacobian evaluation computes the residual anyway overrides this to evaluate once. The default calls the two.
  virtual Status blended_residual_and_jacobian(const BlendedInstant& instant, const Eigen::VectorXd& q,
                                               const Eigen::VectorXd& v, const Eigen::VectorXd& a, double c_q,
                                               double c_v, double c_a, Eigen::VectorXd& r, SparseMatrix& J) {
    if (const Status s = blended_residual(instant, q, v, a, r); s != Status::ok) return s;
    return blended_jacobian(instant, q, v, a, c_q, c_v, c_a, J);
  }

  // Rows that are algebraic constraints (no a-dependence). Empty means none.
  virtual std::vector<bool> algebraic_rows() const { return {}; }

  // Event functions g_k(t, q, v, a); an event is a sign change of one of them.
  virtual int num_events() const { return 0; }
  virtual Status events(double /*t*/, const Eigen::VectorXd& /*q*/, const Eigen::VectorXd& /*v*/,
                        const Eigen::VectorXd& /*a*/, Eigen::VectorXd& /*g*/) {
    return Status::ok;
  }
  // Called at a located event with the indices that fired and the direction of each crossing
  // (+1 rising, -1 falling). The handler may modify q and v.
  virtual EventAction handle_events(double /*t*/, const std::vector<int>& /*which*/,
                                    const std::vector<int>& /*direction*/, Eigen::VectorXd& /*q*/,
                                    Eigen::VectorXd& /*v*/) {
    return EventAction::continue_integration;
  }

  // A state the integrator has accepted and will not go back on (it may still restart from it): Newmark and
  // HHT after initialise and after every step; IDA and CVODE after initialise and at every instant advance_to
  // reaches (their internal steps are not surfaced). A problem whose residual reads a stored history (a
  // convolution over past velocities) records it here; every other evaluation is a trial that leaves no trace.
  virtual void accept_state(double /*t*/, const Eigen::VectorXd& /*q*/, const Eigen::VectorXd& /*v*/,
                            const Eigen::VectorXd& /*a*/) {}

  // A name for coordinate i, used in error messages ("platform.heave", "line1.node3.z").
  virtual std::string coordinate_name(int i) const { return "q[" + std::to_string(i) + "]"; }

  // Why the last evaluation returned recoverable or fatal (empty if unknown).
  virtual std::string last_error() const { return {}; }
};

}  // namespace floatdyn
