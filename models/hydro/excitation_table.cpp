#include "models/hydro/excitation_table.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace floatdyn {

namespace {

// Index i and weight s with x = (1 - s) grid[i] + s grid[i + 1]; a grid of one point gives (0, 0).
struct Bracket {
  std::size_t i;
  double s;
};

Bracket bracket(const std::vector<double>& grid, double x, const char* what) {
  const double tolerance = 1e-9 * std::max(1.0, std::abs(grid.back()));
  if (!(x >= grid.front() - tolerance && x <= grid.back() + tolerance))
    throw std::invalid_argument(std::string(what) + " " + std::to_string(x) + " outside the excitation table [" +
                                std::to_string(grid.front()) + ", " + std::to_string(grid.back()) + "]");
  if (grid.size() == 1) return {0, 0.0};
  const auto upper = std::upper_bound(grid.begin(), grid.end(), x);
  const std::size_t i = std::min<std::size_t>(std::max<std::ptrdiff_t>(upper - grid.begin() - 1, 0), grid.size() - 2);
  return {i, std::clamp((x - grid[i]) / (grid[i + 1] - grid[i]), 0.0, 1.0)};
}

}  // namespace

ComplexVector6 excitation_at(const ExcitationTable& table, double omega, double heading) {
  if (table.omega.empty() || table.heading.empty()) throw std::invalid_argument("excitation_at: empty table");
  const Bracket f = bracket(table.omega, omega, "frequency (rad/s)");
  const Bracket h = bracket(table.heading, heading, "heading (rad)");
  const auto at_heading = [&](std::size_t ih) {
    const std::vector<ComplexVector6>& row = table.loads[ih];
    if (table.omega.size() == 1) return row[0];
    return ComplexVector6((1.0 - f.s) * row[f.i] + f.s * row[f.i + 1]);
  };
  if (table.heading.size() == 1) return at_heading(0);
  return (1.0 - h.s) * at_heading(h.i) + h.s * at_heading(h.i + 1);
}

}  // namespace floatdyn
