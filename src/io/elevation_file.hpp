// Reads a surface-elevation record: a plain text file of two columns "t eta" (s, m), one sample a line,
// '#' comments and blank lines allowed (src/io/numeric_table.hpp). The times must increase on a
// uniform grid (models/waves/elevation_record.hpp: within 1e-4 dt of t_0 + k dt); at least two samples.
// Every problem is an InputError with the file and line. The record is then turned into wave
// components by components_from_record.
#pragma once

#include <string>
#include <vector>

namespace floatdyn {

struct ElevationRecord {
  std::vector<double> time;       // s
  std::vector<double> elevation;  // m
};

ElevationRecord read_elevation_file(const std::string& path);

}  // namespace floatdyn
