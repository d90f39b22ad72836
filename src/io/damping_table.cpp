#include "src/io/damping_table.hpp"

#include <cmath>

#include "src/io/input_error.hpp"
#include "src/io/numeric_table.hpp"

namespace floatdyn {

DampingTable read_damping_table(const std::string& path) {
  const std::string expected = "two numbers 'f B' (frequency, Hz; damping, kg/s or N m s/rad)";
  DampingTable table;
  for (const NumericRow& row : read_numeric_rows(path, expected)) {
    if (row.values.size() != 2)
      throw InputError(path, row.line, 1,
                       "expected " + expected + ", got " + std::to_string(row.values.size()) + " numbers");
    const double f = row.values[0], b = row.values[1];
    if (!(f >= 0.0) || !std::isfinite(f))
      throw InputError(path, row.line, row.columns[0], "expected a finite frequency >= 0 Hz, got " + format_number(f));
    if (!table.frequency.empty() && !(f > table.frequency.back()))
      throw InputError(path, row.line, row.columns[0],
                       "expected frequencies in ascending order, got " + format_number(f) + " Hz after " +
                           format_number(table.frequency.back()) + " Hz");
    if (!(b >= 0.0) || !std::isfinite(b))
      throw InputError(path, row.line, row.columns[1], "expected a finite damping >= 0, got " + format_number(b));
    table.frequency.push_back(f);
    table.damping.push_back(b);
  }
  if (table.frequency.size() < 2)
    throw InputError(path, "", "expected at least two rows 'f B', got " + std::to_string(table.frequency.size()));
  return table;
}

}  // namespace floatdyn
