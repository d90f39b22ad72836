// The radiation memory of a platform with potential-flow hydrodynamics (issue 14), as CoupledSystem carries
// it: -sum_j int_0^t K_ij(t - s) v_j(s) ds on the platform's coordinates (radiation_memory.hpp), either
//
//   states        the state-space realization, each state z an ordinary state of the one residual. The
//                 problem interface has second-order coordinates only, so each z is the velocity of an
//                 auxiliary coordinate p (p' = z, p itself enters nothing) and its first-order equation
//                 z' = A z + B v is the row R_p = p'' - A p' - B v: a row with dR/da = I, so Newmark's and
//                 CVODE's acceleration solves, IDA's consistent initial values and every Jacobian
//                 coefficient (c_q, c_v, c_a) work unchanged. The body rows gain +C p'. At rest the rows
//                 vanish identically, so statics holds p where it starts (StaticSettings::held_trailing);
//   convolution   the convolution over the accepted velocity history, committed in
//                 SecondOrderProblem::accept_state: trial evaluations (Newton iterates, rejected steps,
//                 IDA's and CVODE's internal steps) read the history and the trial velocity and change nothing.
//
// or none (no memory: A_inf and the excitation only).
#pragma once

#include <optional>

#include "models/hydro/radiation_memory.hpp"

namespace floatdyn {

struct PlatformRadiation {
  std::optional<RadiationStateSpace> states;
  std::optional<RadiationConvolution> convolution;
  int state_count() const { return states ? states->state_count() : 0; }
};

}  // namespace floatdyn
