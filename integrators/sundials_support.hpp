// What the SUNDIALS integrators (IDA, CVODE) share:
// - owners of SUNDIALS objects (context, vectors, matrices, linear solvers, integrator memory) that free
//   them in their destructors;
// - return-code checks that throw an IntegrationError naming the failed call, the SUNDIALS flag and the
//   simulated time, with SUNDIALS' own error message and what went wrong inside our C callbacks;
// - the absolute-tolerance vector of y = [q; v] from per-coordinate tolerances with units;
// - the solve of R(t, q, v, a) = 0 for the accelerations a (consistent initial values for IDA, and the
//   right-hand side y' = [v; a(t, q, v)] of CVODE).
#pragma once

#include <chrono>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include <Eigen/Core>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>
#include <sundials/sundials_nvector.h>

#include "integrators/newton_solver.hpp"
#include "integrators/problem.hpp"
#include "integrators/sparse_pattern.hpp"
#include "integrators/time_integrator.hpp"

namespace floatdyn::sundials {

static_assert(std::is_same_v<sunindextype, Index>, "SUNDIALS must be built with 64-bit sunindextype");
static_assert(std::is_same_v<realtype, double>, "SUNDIALS must be built in double precision");

// ---------------------------------------------------------------------------------------------------
// Owners.

struct ContextDeleter {
  void operator()(SUNContext context) const noexcept;
};
struct VectorDeleter {
  void operator()(N_Vector vector) const noexcept;
};
struct MatrixDeleter {
  void operator()(SUNMatrix matrix) const noexcept;
};
struct LinearSolverDeleter {
  void operator()(SUNLinearSolver solver) const noexcept;
};
struct IdaMemoryDeleter {
  void operator()(void* memory) const noexcept;  // IDAFree
};
struct CvodeMemoryDeleter {
  void operator()(void* memory) const noexcept;  // CVodeFree
};

using Context = std::unique_ptr<std::remove_pointer_t<SUNContext>, ContextDeleter>;
using Vector = std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorDeleter>;
using Matrix = std::unique_ptr<std::remove_pointer_t<SUNMatrix>, MatrixDeleter>;
using LinearSolver = std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, LinearSolverDeleter>;
using IdaMemory = std::unique_ptr<void, IdaMemoryDeleter>;
using CvodeMemory = std::unique_ptr<void, CvodeMemoryDeleter>;

// Each throws std::runtime_error naming the call if SUNDIALS could not create the object.
Context make_context();
Vector make_vector(Index length, SUNContext context);  // serial, values zero, floatdyn's own operations
Matrix make_sparse_matrix(Index rows, Index columns, Index nonzeros, SUNContext context);  // CSC
LinearSolver make_klu_solver(N_Vector y, SUNMatrix A, SUNContext context);  // SUNLinSol_KLU

// The values of a serial vector.
Eigen::Map<Eigen::VectorXd> values(N_Vector vector);

// A SUNLinearSolver that forwards every operation to another (owned) one and counts its setups and solves,
// for statistics SUNDIALS does not keep (IDA counts setups, but no solves of a direct solver).
class CountingLinearSolver {
 public:
  // Throws std::runtime_error if SUNDIALS cannot create the solver.
  CountingLinearSolver(SUNContext context, LinearSolver inner);
  ~CountingLinearSolver();
  CountingLinearSolver(const CountingLinearSolver&) = delete;
  CountingLinearSolver& operator=(const CountingLinearSolver&) = delete;

  SUNLinearSolver solver() const { return outer_.get(); }
  long setups() const { return setups_; }
  long solves() const { return solves_; }

 private:
  struct Callbacks;
  LinearSolver inner_;
  LinearSolver outer_;
  long setups_ = 0;
  long solves_ = 0;
};

// ---------------------------------------------------------------------------------------------------
// Return codes and messages.

// One of SUNDIALS' *GetReturnFlagName functions (IDAGetReturnFlagName, CVodeGetLinReturnFlagName, ...).
using FlagNamer = char* (*)(long int);

// The name SUNDIALS gives a flag, e.g. "IDA_TOO_MUCH_WORK".
std::string flag_name(FlagNamer namer, int flag);
// "1.5 s"
std::string seconds(double t);

// Throws IntegrationError("<call> failed at t = <t> s with flag <flag>") if flag < 0.
void check(int flag, const char* call, double t);

// The callback return code SUNDIALS expects for a problem status: 0, > 0 (retry with a smaller step) or < 0.
int callback_code(Status status);

// Collects what explains a failure: SUNDIALS' own error messages (through its error handler) and why one
// of our C callbacks returned a failure code; turns a failed call into an IntegrationError
//   "IDA: IDASolve failed at t = 0.25 s with IDA_REP_RES_ERR: <SUNDIALS' message>; last callback failure:
//    <ours>; the problem says: <problem.last_error()>".
class Diagnostics {
 public:
  // integrator names the messages ("IDA"); flags and linear_solver_flags name the return codes of the
  // integrator's calls and of its linear-solver interface calls.
  Diagnostics(std::string integrator, FlagNamer flags, FlagNamer linear_solver_flags);

  // For IDASetErrHandlerFn / CVodeSetErrHandlerFn with a Diagnostics as the user data: keeps the last
  // error message (warnings are dropped rather than printed).
  static void handle_error(int error_code, const char* module, const char* function, char* message,
                           void* diagnostics);

  // Throw the IntegrationError above if flag < 0 (for calls returning integrator / linear-solver flags).
  void check(int flag, const char* call, double t) const;
  void check_linear_solver(int flag, const char* call, double t) const;
  [[noreturn]] void fail(int flag, const char* call, double t) const;
  // The IntegrationError for a failure that is not a SUNDIALS flag.
  IntegrationError error(const std::string& what, double t) const;

  // Why a callback returned a failure code (the last one is kept).
  void note_callback_failure(const std::string& what) noexcept;
  // The code for a problem status; a status other than ok is noted with the problem's last_error().
  int note_status(Status status, const char* evaluation, double t, const SecondOrderProblem& problem) noexcept;

  // Runs the body of a C callback and returns its code; an exception becomes -1 and is noted, so that
  // nothing is thrown through SUNDIALS.
  template <class Body>
  int guard(const char* callback, double t, Body&& body) noexcept {
    try {
      return body();
    } catch (const std::exception& e) {
      note_exception(callback, t, e.what());
    } catch (...) {
      note_exception(callback, t, "unknown exception");
    }
    return -1;
  }

  // Forget the messages (at the start of each solver call).
  void clear() noexcept;
  const std::string& last_sundials_error() const { return sundials_error_; }
  const std::string& last_callback_failure() const { return callback_failure_; }
  // Set by the integrator so that messages can quote problem.last_error().
  void set_problem(const SecondOrderProblem* problem) { problem_ = problem; }

 private:
  void note_exception(const char* callback, double t, const char* what) noexcept;
  [[noreturn]] void fail_with(FlagNamer namer, int flag, const char* call, double t) const;
  std::string details() const;

  std::string integrator_;
  FlagNamer flags_;
  FlagNamer linear_solver_flags_;
  const SecondOrderProblem* problem_ = nullptr;
  std::string sundials_error_;
  std::string callback_failure_;
};

// ---------------------------------------------------------------------------------------------------
// Tolerances.

// The absolute tolerances of y = [q; v] (2n values): atol_q and atol_v hold one value for every
// coordinate or one per coordinate, each positive and finite (units of q and of v). Throws
// std::invalid_argument naming who ("IdaSettings") and the setting otherwise.
Eigen::VectorXd absolute_tolerances(const std::vector<double>& atol_q, const std::vector<double>& atol_v,
                                    Index n, const std::string& who);

// ---------------------------------------------------------------------------------------------------
// Accelerations.

// a(t, q, v) from R(t, q, v, a) = 0: Newton on a with the matrix M = dR/da (the problem's J with
// (c_q, c_v, c_a) = (0, 0, 1)) factorised by DirectSolver, until |da_i| <= tolerance (1 + |a_i|). M is kept from
// one solve to the next (modified Newton: for R affine in a with a constant M a solve costs two
// residuals and two back-substitutions) until refresh(); a solve that fails with a kept M is repeated
// once with a fresh one.
class AccelerationSolver {
 public:
  // Keeps a reference to problem. Throws std::invalid_argument for a bad tolerance or iteration limit.
  // carry_rate: the kept M's contraction rate, measured in earlier solves, ends a solve after one correction
  // (NewtonSolver's reuse.carry_rate, with the floor acceleration_rate_floor), and a rate above 0.2 re-forms M.
  AccelerationSolver(SecondOrderProblem& problem, double tolerance, int max_iterations, bool carry_rate = false,
                     DirectSolverChoice direct_solver = DirectSolverChoice::automatic);
  ~AccelerationSolver();
  AccelerationSolver(const AccelerationSolver&) = delete;
  AccelerationSolver& operator=(const AccelerationSolver&) = delete;

  // On entry a is the starting guess, on success the solution. Adds the residual and Jacobian
  // evaluations, factorisations and back-substitutions to work (not Newton iterations or failures:
  // those of the integrator are counted there).
  NewtonReport solve(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v, Eigen::VectorXd& a,
                     SolverStatistics& work);
  // The next solve evaluates M afresh.
  void refresh();
  // A sentence on a failed solve at t (describe_failure with the problem's coordinate names).
  std::string describe(const NewtonReport& report, double t) const;

 private:
  class System;
  std::unique_ptr<System> system_;
  NewtonSolver newton_;
};

// ---------------------------------------------------------------------------------------------------
// Timing.

// Adds the wall time of a scope to a counter, also when the scope is left by an exception.
class WallClock {
 public:
  explicit WallClock(double& total) : total_(total), start_(std::chrono::steady_clock::now()) {}
  ~WallClock() { total_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }
  WallClock(const WallClock&) = delete;
  WallClock& operator=(const WallClock&) = delete;

 private:
  double& total_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace floatdyn::sundials
