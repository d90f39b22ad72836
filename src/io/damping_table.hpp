// Reader of a plain table of radiation damping B_ii(f) (MODEL §2.6 uses it for Eq. 12-13).
//
// Plain table: two columns "f B" per line, f in Hz (>= 0, strictly ascending), B >= 0 in kg/s for a
// translation or N m s/rad for a rotation; '#' comments and blank lines allowed.
// The WAMIT .1 format has its own reader, src/io/wamit_radiation_file.hpp.
#pragma once

#include <string>
#include <vector>

namespace floatdyn {

struct DampingTable {
  std::vector<double> frequency;  // Hz, ascending
  std::vector<double> damping;    // kg/s or N m s/rad
};

DampingTable read_damping_table(const std::string& path);

}  // namespace floatdyn
