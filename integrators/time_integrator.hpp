// What the application sees of any time integrator: advance a SecondOrderProblem to given output
// instants and report the same statistics under the same names (Newmark, HHT, IDA, CVODE).
#pragma once

#include <stdexcept>
#include <string>

#include <Eigen/Core>

#include "integrators/problem.hpp"

namespace floatdyn {

// Work counters, identical in meaning for every integrator (zero where a method has no such event).
struct SolverStatistics {
  long steps = 0;                  // accepted time steps
  long residual_evaluations = 0;   // calls of SecondOrderProblem::residual
  long jacobian_evaluations = 0;   // calls of SecondOrderProblem::jacobian
  long linear_solves = 0;          // sparse back-substitutions with the iteration matrix
  long factorizations = 0;         // numeric LU factorisations of the iteration matrix
  long newton_iterations = 0;      // nonlinear iterations over all steps
  long newton_failures = 0;        // nonlinear solves that did not converge
  long error_test_failures = 0;    // steps rejected by the local error test (adaptive methods)
  double wall_time = 0.0;          // seconds spent inside the integrator
};

// A failure the integrator cannot recover from; the message says what, where and when.
class IntegrationError : public std::runtime_error {
 public:
  IntegrationError(const std::string& what, double time) : std::runtime_error(what), time_(time) {}
  double time() const { return time_; }

 private:
  double time_;
};

class TimeIntegrator {
 public:
  virtual ~TimeIntegrator() = default;
  virtual std::string name() const = 0;
  // Start at t0 from q0, v0; computes consistent initial accelerations.
  virtual void initialise(double t0, const Eigen::VectorXd& q0, const Eigen::VectorXd& v0) = 0;
  // Integrate up to exactly t_out (> time()); throws IntegrationError on failure.
  virtual void advance_to(double t_out) = 0;
  virtual double time() const = 0;
  virtual const Eigen::VectorXd& q() const = 0;
  virtual const Eigen::VectorXd& v() const = 0;
  virtual const Eigen::VectorXd& a() const = 0;
  virtual const SolverStatistics& statistics() const = 0;
};

}  // namespace floatdyn
