// Readers for frequency-dependent radiation coefficients (MODEL §2.6 uses B_ii(f) for Eq. 12-13).
//
// Plain table: two columns "f B" per line, f in Hz (>= 0, strictly ascending), B >= 0 in kg/s for a
// translation or N m s/rad for a rotation; '#' comments and blank lines allowed.
//
// WAMIT .1 file (added mass and damping; rows "PER I J Abar Bbar", PER the wave period in s, I, J the
// modes 1-6: surge, sway, heave, roll, pitch, yaw). PER = 0 is the zero-period (infinite-frequency)
// limit, PER < 0 the infinite-period (zero-frequency) limit; those rows may omit Bbar (WAMIT User Manual,
// §3.9 "Zero and infinite wave periods"). WAMIT writes the coefficients nondimensionalised (WAMIT User
// Manual, §3.2 "Added-mass and damping coefficients"):
//     Abar_ij = A_ij / (rho L^k),   Bbar_ij = B_ij / (rho w L^k),   w = 2 pi / PER,
// with k = 3 for i, j both in 1-3, k = 5 for both in 4-6 and k = 4 otherwise, L the length scale ULEN
// of the WAMIT run and rho the water density; the reader returns A (kg, kg m, kg m^2) and B (kg/s,
// kg m/s, kg m^2/s) for the rho and L the caller gives. Generalised modes (I or J > 6) are rejected.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace floatdyn {

struct DampingTable {
  std::vector<double> frequency;  // Hz, ascending
  std::vector<double> damping;    // kg/s or N m s/rad
};

DampingTable read_damping_table(const std::string& path);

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
// pair given twice at one period, or an empty file.
std::map<std::pair<int, int>, RadiationSeries> read_wamit_1(const std::string& path, double rho, double length);

}  // namespace floatdyn
