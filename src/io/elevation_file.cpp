#include "src/io/elevation_file.hpp"

#include <cmath>
#include <string>

#include "models/waves/elevation_record.hpp"
#include "src/io/input_error.hpp"
#include "src/io/numeric_table.hpp"

namespace floatdyn {

ElevationRecord read_elevation_file(const std::string& path) {
  const std::string expected = "two numbers 't eta' (time, s; elevation, m)";
  const std::vector<NumericRow> rows = read_numeric_rows(path, expected);
  ElevationRecord record;
  for (const NumericRow& row : rows) {
    if (row.values.size() != 2)
      throw InputError(path, row.line, 1, "expected " + expected + ", got " + std::to_string(row.values.size()) +
                                              " numbers");
    for (int c = 0; c < 2; ++c)
      if (!std::isfinite(row.values[c]))
        throw InputError(path, row.line, row.columns[c], "expected a finite number");
    if (!record.time.empty() && !(row.values[0] > record.time.back()))
      throw InputError(path, row.line, row.columns[0],
                       "expected times that increase from row to row, got " + format_number(row.values[0]) +
                           " s after " + format_number(record.time.back()) + " s");
    record.time.push_back(row.values[0]);
    record.elevation.push_back(row.values[1]);
  }
  if (record.time.size() < 2) throw InputError(path, "", "expected at least two samples 't eta', got " +
                                                             std::to_string(record.time.size()));
  const std::size_t bad = first_nonuniform_sample(record.time);
  if (bad < record.time.size()) {
    const double dt = (record.time.back() - record.time.front()) / static_cast<double>(record.time.size() - 1);
    throw InputError(path, rows[bad].line, rows[bad].columns[0],
                     "expected uniformly sampled times (dt = " + format_number(dt) + " s from the first and last), got " +
                         format_number(record.time[bad]) + " s, off the grid by more than 1e-4 dt");
  }
  return record;
}

}  // namespace floatdyn
