#include "src/io/wamit_radiation_file.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "src/io/input_error.hpp"
#include "src/io/numeric_table.hpp"

namespace floatdyn {

namespace {

// k of L^k in the WAMIT nondimensionalisation of mode pair (i, j), 1-based.
int length_power(int i, int j) { return 3 + (i > 3 ? 1 : 0) + (j > 3 ? 1 : 0); }

bool is_mode(double x) { return x >= 1.0 && x <= 6.0 && x == std::floor(x); }

std::string pair_text(std::pair<int, int> p) {
  return "(" + std::to_string(p.first) + ", " + std::to_string(p.second) + ")";
}

// One period block of the file: its period, first line and the line of each pair in it.
struct PeriodBlock {
  double period;
  int line;
  std::map<std::pair<int, int>, int> lines;
};

}  // namespace

std::map<std::pair<int, int>, RadiationSeries> read_wamit_1(const std::string& path, double rho, double length) {
  if (!(rho > 0.0) || !std::isfinite(rho)) throw std::invalid_argument("read_wamit_1: rho must be > 0");
  if (!(length > 0.0) || !std::isfinite(length)) throw std::invalid_argument("read_wamit_1: the length scale must be > 0");
  const std::string expected = "'PER I J Abar Bbar' (period, s; modes 1-6; nondimensional added mass and damping)";
  std::map<std::pair<int, int>, RadiationSeries> out;
  std::vector<PeriodBlock> blocks;
  for (const NumericRow& row : read_numeric_rows(path, expected)) {
    const std::size_t n = row.values.size();
    const double per = n > 0 ? row.values[0] : 0.0;
    const bool limit = per <= 0.0;
    if (!(n == 5 || (limit && n == 4)))
      throw InputError(path, row.line, 1,
                       "expected " + expected + (limit ? " (Bbar may be left out when PER <= 0)" : "") + ", got " +
                           std::to_string(n) + " numbers");
    for (int c = 1; c <= 2; ++c)
      if (!is_mode(row.values[c]))
        throw InputError(path, row.line, row.columns[c],
                         "expected a mode number 1-6 (generalised modes are not supported), got " +
                             format_number(row.values[c]));
    for (std::size_t c = 0; c < n; ++c)
      if (!std::isfinite(row.values[c])) throw InputError(path, row.line, row.columns[c], "expected a finite number");
    const std::pair<int, int> pair{static_cast<int>(row.values[1]), static_cast<int>(row.values[2])};
    const double scale = rho * std::pow(length, length_power(pair.first, pair.second));  // rho L^k
    const double added_mass = row.values[3] * scale;
    RadiationSeries& series = out[pair];
    if (limit) {
      std::optional<double>& slot = per == 0.0 ? series.added_mass_infinite_frequency : series.added_mass_zero_frequency;
      if (slot)
        throw InputError(path, row.line, 1, "expected each (I, J) once per period, got a second " +
                                                std::string(per == 0.0 ? "PER = 0" : "PER < 0") + " row for " +
                                                pair_text(pair));
      slot = added_mass;
      continue;
    }
    if (blocks.empty() || per != blocks.back().period) {
      if (!blocks.empty() && !(per < blocks.back().period))
        throw InputError(path, row.line, row.columns[0],
                         "expected periods decreasing down the file (frequencies increasing), got PER = " +
                             format_number(per) + " s after the block of PER = " + format_number(blocks.back().period) +
                             " s (line " + std::to_string(blocks.back().line) + ")");
      blocks.push_back({per, row.line, {}});
    }
    PeriodBlock& block = blocks.back();
    if (const auto seen = block.lines.find(pair); seen != block.lines.end())
      throw InputError(path, row.line, 1,
                       "expected each (I, J) once per period, got " + pair_text(pair) + " twice at PER = " +
                           format_number(per) + " s (lines " + std::to_string(seen->second) + " and " +
                           std::to_string(row.line) + ")");
    block.lines[pair] = row.line;
    const double omega = 2.0 * std::numbers::pi / per;  // rad/s
    series.frequency.push_back(1.0 / per);
    series.added_mass.push_back(added_mass);
    series.damping.push_back(row.values[4] * scale * omega);
  }
  if (out.empty()) throw InputError(path, "", "expected rows " + expected + ", found none");
  // Shape: every pair that has finite periods has all of them.
  for (const auto& [pair, series] : out) {
    if (series.frequency.empty() || series.frequency.size() == blocks.size()) continue;
    for (const PeriodBlock& block : blocks)
      if (!block.lines.count(pair))
        throw InputError(path, block.line, 1,
                         "expected every (I, J) of the file at every period, got no " + pair_text(pair) +
                             " in the block of PER = " + format_number(block.period) + " s (" +
                             std::to_string(series.frequency.size()) + " of " + std::to_string(blocks.size()) +
                             " periods have it)");
  }
  return out;
}

RadiationCoefficients read_radiation_coefficients(const std::string& path, double rho, double length) {
  const auto series = read_wamit_1(path, rho, length);
  RadiationCoefficients c;
  bool zero = true, infinite = true;
  const RadiationSeries* grid = nullptr;
  for (const auto& [pair, s] : series) {
    if (!s.frequency.empty()) grid = &s;
    zero = zero && s.added_mass_zero_frequency.has_value();
    infinite = infinite && s.added_mass_infinite_frequency.has_value();
  }
  if (!grid) throw InputError(path, "", "expected rows at finite periods (PER > 0), found only the PER <= 0 limits");
  for (double f : grid->frequency) c.omega.push_back(2.0 * std::numbers::pi * f);
  c.added_mass.assign(c.omega.size(), Matrix6::Zero());
  c.damping.assign(c.omega.size(), Matrix6::Zero());
  if (zero) c.added_mass_zero_frequency = Matrix6::Zero();
  if (infinite) c.added_mass_infinite_frequency = Matrix6::Zero();
  for (const auto& [pair, s] : series) {
    const int i = pair.first - 1, j = pair.second - 1;
    for (std::size_t k = 0; k < s.frequency.size(); ++k) {
      c.added_mass[k](i, j) = s.added_mass[k];
      c.damping[k](i, j) = s.damping[k];
    }
    if (zero) (*c.added_mass_zero_frequency)(i, j) = *s.added_mass_zero_frequency;
    if (infinite) (*c.added_mass_infinite_frequency)(i, j) = *s.added_mass_infinite_frequency;
  }
  return c;
}

}  // namespace floatdyn
