// Reader of a WAMIT .hst file: the hydrostatic restoring matrix (WAMIT User Manual, §4.4 "Hydrostatic
// data", file format in §4.1).
//
// Rows "I J Cbar": modes I, J 1-6 and the nondimensional restoring coefficient. Dimensional:
//     C_ij = rho g L^m Cbar_ij,   m = 2 for i, j both in 1-3, m = 4 for both in 4-6, m = 3 otherwise,
// (N/m, N/rad, N m/rad), L the length scale ULEN. WAMIT's C holds the buoyancy and waterplane terms only,
// about its reference point: C_33 = rho g A_wp, C_44 = rho g (I_wp,xx + V z_b), ...; the body's weight
// (- m g z_g in roll and pitch) is not in it. Pairs the file leaves out are 0.
#pragma once

#include <string>

#include "models/common/vec.hpp"

namespace floatdyn {

// rho (kg/m^3), g (m/s^2), length (m) > 0, else std::invalid_argument; InputError with file and line for
// rows that are not "I J Cbar", modes outside 1-6, a pair given twice, or a file with no rows.
Matrix6 read_wamit_hst(const std::string& path, double rho, double g, double length);

}  // namespace floatdyn
