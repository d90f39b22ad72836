#include "src/io/wamit_hydrostatics_file.hpp"

#include <array>
#include <cmath>
#include <stdexcept>

#include "src/io/input_error.hpp"
#include "src/io/numeric_table.hpp"

namespace floatdyn {

Matrix6 read_wamit_hst(const std::string& path, double rho, double g, double length) {
  if (!(rho > 0.0) || !std::isfinite(rho)) throw std::invalid_argument("read_wamit_hst: rho must be > 0");
  if (!(g > 0.0) || !std::isfinite(g)) throw std::invalid_argument("read_wamit_hst: g must be > 0");
  if (!(length > 0.0) || !std::isfinite(length)) throw std::invalid_argument("read_wamit_hst: the length scale must be > 0");
  const std::string expected = "'I J Cbar' (modes 1-6; nondimensional hydrostatic restoring coefficient)";
  Matrix6 c = Matrix6::Zero();
  std::array<std::array<int, 6>, 6> seen{};
  const auto rows = read_numeric_rows(path, expected);
  if (rows.empty()) throw InputError(path, "", "expected rows " + expected + ", found none");
  for (const NumericRow& row : rows) {
    if (row.values.size() != 3)
      throw InputError(path, row.line, 1, "expected " + expected + ", got " + std::to_string(row.values.size()) + " numbers");
    for (int k = 0; k < 2; ++k) {
      const double m = row.values[static_cast<std::size_t>(k)];
      if (!(m >= 1.0 && m <= 6.0 && m == std::floor(m)))
        throw InputError(path, row.line, row.columns[static_cast<std::size_t>(k)],
                         "expected a mode number 1-6 (generalised modes are not supported), got " + format_number(m));
    }
    if (!std::isfinite(row.values[2])) throw InputError(path, row.line, row.columns[2], "expected a finite number");
    const int i = static_cast<int>(row.values[0]) - 1, j = static_cast<int>(row.values[1]) - 1;
    int& line = seen[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
    if (line)
      throw InputError(path, row.line, 1,
                       "expected each (I, J) once, got (" + std::to_string(i + 1) + ", " + std::to_string(j + 1) +
                           ") twice (lines " + std::to_string(line) + " and " + std::to_string(row.line) + ")");
    line = row.line;
    const int m = 2 + (i > 2 ? 1 : 0) + (j > 2 ? 1 : 0);
    c(i, j) = row.values[2] * rho * g * std::pow(length, m);  // rho g L^m
  }
  return c;
}

}  // namespace floatdyn
