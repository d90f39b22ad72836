// Linear radiation damping from potential-flow coefficients (MODEL §2.6, Eq. 12-13): the paper adds to
// each DOF the average of B_ii(f) over the wave band,
//     C_rdtn,ii = integral_{f1}^{f2} B_ii(f) df / (f2 - f1),    F_H += -[C_rdtn] X',
// here with B linearly interpolated between the table's points, so the integral is exact for that
// interpolant (trapezoids on the pieces, a band edge inside an interval cut there). Units of B: kg/s
// for translations, N m s/rad for rotations (the average has the same).
#pragma once

#include <vector>

namespace floatdyn {

// f in Hz (strictly ascending, at least two points), B of the same length, f.front() <= f1 < f2 <=
// f.back(); std::invalid_argument otherwise (a band outside the table is not extrapolated).
double band_average(const std::vector<double>& f, const std::vector<double>& B, double f1, double f2);

}  // namespace floatdyn
