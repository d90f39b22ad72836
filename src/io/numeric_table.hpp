// Plain numeric text tables: whitespace-separated numbers, one row a line; '#' starts a comment that runs
// to the end of the line; blank lines are skipped. A token that is not a whole number (from_chars, so
// "1.5e3" and "-2" but not "1,5", "0x10" or "3m") is an InputError "<file>:<line>:<column>: ...".
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace floatdyn {

struct NumericRow {
  int line;                    // 1-based line number in the file
  std::vector<double> values;  // in column order
  std::vector<int> columns;    // 1-based character column where each value starts
};

// Every data row of the file; InputError if it cannot be opened. `expected` describes a row for the
// messages, e.g. "two numbers 't eta' (s, m)".
std::vector<NumericRow> read_numeric_rows(const std::string& path, const std::string& expected);

// A number for a message, shortest of %.10g ("0.05", "1e-07").
std::string format_number(double x);

}  // namespace floatdyn
