// Reader of a WAMIT .1 file: added mass and radiation damping (WAMIT User Manual, §4.2 "Added-mass and
// damping coefficients", file format in §4.1).
//
// Rows "PER I J Abar Bbar": PER the wave period in s, I, J the modes 1-6 (surge, sway, heave, roll, pitch,
// yaw). PER = 0 is the zero-period (infinite-frequency) limit, PER < 0 (WAMIT writes -1) the
// infinite-period (zero-frequency) limit; those rows may omit Bbar (Manual §3.9 "Zero and infinite wave
// periods"). The finite periods come in blocks, one block per period, each period shorter than the one
// before (frequencies increasing down the file, as WAMIT writes the OC4 file and any input ordered that
// way); the limit rows may stand anywhere. WAMIT writes the coefficients nondimensionalised:
//     Abar_ij = A_ij / (rho L^k),   Bbar_ij = B_ij / (rho w L^k),   w = 2 pi / PER,
// with k = 3 for i, j both in 1-3, k = 5 for both in 4-6 and k = 4 otherwise, L the length scale ULEN
// of the WAMIT run and rho the water density; the reader returns A (kg, kg m, kg m^2) and B (kg/s,
// kg m/s, kg m^2/s) for the rho and L the caller gives. Pairs WAMIT left out (below its threshold) are 0.
// Generalised modes (I or J > 6) are rejected.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "models/hydro/radiation_coefficients.hpp"

namespace floatdyn {

// One (i, j) pair of a WAMIT .1 file, dimensional, ascending in frequency.
struct RadiationSeries {
  std::vector<double> frequency;   // Hz
  std::vector<double> added_mass;  // kg, kg m or kg m^2
  std::vector<double> damping;     // kg/s, kg m/s or kg m^2/s
  std::optional<double> added_mass_zero_frequency;      // PER < 0 row
  std::optional<double> added_mass_infinite_frequency;  // PER = 0 row
};

// Keyed by the 1-based mode pair (i, j). rho (kg/m^3) > 0 and length (m) > 0, else std::invalid_argument;
// InputError with file and line for rows that are not "PER I J Abar Bbar", modes outside 1-6, a
// pair given twice at one period, a period block not shorter than the one before (frequencies not
// increasing), a pair missing at a period that other pairs have (a table of the wrong shape), or an empty file.
std::map<std::pair<int, int>, RadiationSeries> read_wamit_1(const std::string& path, double rho, double length);

// The same file as 6 x 6 matrices per frequency (pairs the file leaves out are 0); the limits are there
// when the file has a PER = 0 (PER < 0) row for every pair it has at the finite periods.
RadiationCoefficients read_radiation_coefficients(const std::string& path, double rho, double length);

}  // namespace floatdyn
