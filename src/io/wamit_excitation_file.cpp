#include "src/io/wamit_excitation_file.hpp"

#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>

#include "src/io/input_error.hpp"
#include "src/io/numeric_table.hpp"

namespace floatdyn {

namespace {

bool is_mode(double x) { return x >= 1.0 && x <= 6.0 && x == std::floor(x); }

constexpr double degree = std::numbers::pi / 180.0;

// The headings (deg) of one period block, with the line where each heading starts.
struct PeriodBlock {
  double period;
  int line;
  std::vector<double> headings;
  std::vector<int> heading_lines;
  std::vector<ComplexVector6> loads;       // per heading
  std::vector<std::array<int, 6>> seen;    // per heading, the line of each mode (0: not given)
};

}  // namespace

ExcitationTable read_wamit_3(const std::string& path, double rho, double g, double length) {
  if (!(rho > 0.0) || !std::isfinite(rho)) throw std::invalid_argument("read_wamit_3: rho must be > 0");
  if (!(g > 0.0) || !std::isfinite(g)) throw std::invalid_argument("read_wamit_3: g must be > 0");
  if (!(length > 0.0) || !std::isfinite(length)) throw std::invalid_argument("read_wamit_3: the length scale must be > 0");
  const std::string expected =
      "'PER BETA I Mod Pha Re Im' (period, s; heading, deg; mode 1-6; nondimensional excitation, phase in deg)";
  std::vector<PeriodBlock> blocks;
  for (const NumericRow& row : read_numeric_rows(path, expected)) {
    if (row.values.size() != 7)
      throw InputError(path, row.line, 1, "expected " + expected + ", got " + std::to_string(row.values.size()) + " numbers");
    for (std::size_t c = 0; c < 7; ++c)
      if (!std::isfinite(row.values[c])) throw InputError(path, row.line, row.columns[c], "expected a finite number");
    const double per = row.values[0], beta = row.values[1];
    if (per <= 0.0) continue;  // the limits
    if (!is_mode(row.values[2]))
      throw InputError(path, row.line, row.columns[2],
                       "expected a mode number 1-6 (generalised modes are not supported), got " + format_number(row.values[2]));
    const int mode = static_cast<int>(row.values[2]) - 1;
    if (blocks.empty() || per != blocks.back().period) {
      if (!blocks.empty() && !(per < blocks.back().period))
        throw InputError(path, row.line, row.columns[0],
                         "expected periods decreasing down the file (frequencies increasing), got PER = " +
                             format_number(per) + " s after the block of PER = " + format_number(blocks.back().period) +
                             " s (line " + std::to_string(blocks.back().line) + ")");
      blocks.push_back({per, row.line, {}, {}, {}, {}});
    }
    PeriodBlock& block = blocks.back();
    if (block.headings.empty() || beta != block.headings.back()) {
      if (!block.headings.empty() && !(beta > block.headings.back()))
        throw InputError(path, row.line, row.columns[1],
                         "expected headings ascending inside a period, got BETA = " + format_number(beta) +
                             " deg after " + format_number(block.headings.back()) + " deg at PER = " + format_number(per) + " s");
      block.headings.push_back(beta);
      block.heading_lines.push_back(row.line);
      block.loads.push_back(ComplexVector6::Zero());
      block.seen.push_back({0, 0, 0, 0, 0, 0});
    }
    int& seen = block.seen.back()[static_cast<std::size_t>(mode)];
    if (seen)
      throw InputError(path, row.line, row.columns[2],
                       "expected each mode once per period and heading, got mode " + std::to_string(mode + 1) +
                           " twice (lines " + std::to_string(seen) + " and " + std::to_string(row.line) + ")");
    seen = row.line;
    const double modulus = row.values[3], phase = row.values[4] * degree;
    const std::complex<double> value(row.values[5], row.values[6]);
    if (std::abs(std::polar(modulus, phase) - value) > 1e-4 * std::abs(modulus) + 1e-300)
      throw InputError(path, row.line, row.columns[3],
                       "expected Mod e^{i Pha} to agree with Re + i Im (within 1e-4 of Mod), got " + format_number(modulus) +
                           " at " + format_number(row.values[4]) + " deg against (" + format_number(value.real()) + ", " +
                           format_number(value.imag()) + ")");
    const double scale = rho * g * std::pow(length, mode < 3 ? 2 : 3);  // rho g L^m
    block.loads.back()[mode] = value * scale;
  }
  if (blocks.empty()) throw InputError(path, "", "expected rows " + expected + " at periods > 0, found none");
  ExcitationTable table;
  const PeriodBlock& first = blocks.front();
  for (double beta : first.headings) table.heading.push_back(beta * degree);
  table.loads.assign(first.headings.size(), {});
  for (auto b = blocks.begin(); b != blocks.end(); ++b) {  // ascending frequency, as in the file
    if (b->headings != first.headings)
      throw InputError(path, b->line, 2,
                       "expected the same headings at every period as at PER = " + format_number(first.period) + " s (" +
                           std::to_string(first.headings.size()) + " headings from line " + std::to_string(first.line) +
                           "), got " + std::to_string(b->headings.size()) + " at PER = " + format_number(b->period) + " s");
    table.omega.push_back(2.0 * std::numbers::pi / b->period);
    for (std::size_t h = 0; h < b->loads.size(); ++h) table.loads[h].push_back(b->loads[h]);
  }
  return table;
}

void require_heading_in_table(const ExcitationTable& table, double heading, const std::string& path) {
  const double lo = table.heading.front(), hi = table.heading.back();
  const double tolerance = 1e-9;
  if (heading >= lo - tolerance && heading <= hi + tolerance) return;
  throw InputError(path, "",
                   "expected a wave heading within the table's headings [" + format_number(lo / degree) + ", " +
                       format_number(hi / degree) + "] deg, got " + format_number(heading / degree) + " deg");
}

}  // namespace floatdyn
