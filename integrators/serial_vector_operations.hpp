// floatdyn's own element-wise operations for SUNDIALS' serial N_Vector.
//
// IDA and CVODE do all their O(n) work (prediction, error weights, error norms, the history's rescaling) through
// the vector's operation table. Debian 12's SUNDIALS 6.4.1 is compiled without optimisation (its serial
// operations spill every variable to the stack: about 20 instructions an element for z = a x + b y), and its
// fused operations (a linear combination of k vectors in one pass) are off by default, so on a small system the
// integrator's bookkeeping cost more than the model: one OC4 line at N = 50 under IDA, BDF order 5, spent 68 %
// of its instructions in these loops (callgrind, 2026-12-18).
//
// install_serial_operations replaces the table's entries with the same operations written here (Eigen, compiled
// with the project's flags) and turns on the fused ones. The vector keeps its serial content and identity, so
// N_VGetArrayPointer, the KLU linear solver and every clone (a clone copies the table) work as before. Each
// operation has the meaning SUNDIALS documents for it; reductions may sum in a different order (round-off).
#pragma once

#include <sundials/sundials_nvector.h>

namespace floatdyn::sundials {

// v must be a serial vector (N_VNew_Serial). The operations not replaced (clone, destroy, the constraint and
// buffer operations) stay SUNDIALS' own.
void install_serial_operations(N_Vector v);

}  // namespace floatdyn::sundials
