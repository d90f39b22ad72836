#include "src/io/damping_table.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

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

namespace {

// k of L^k in the WAMIT nondimensionalisation of mode pair (i, j), 1-based.
int length_power(int i, int j) { return 3 + (i > 3 ? 1 : 0) + (j > 3 ? 1 : 0); }

bool is_mode(double x) { return x >= 1.0 && x <= 6.0 && x == std::floor(x); }

struct Sample {
  double frequency;  // Hz
  double added_mass;
  double damping;
  int line;
};

}  // namespace

std::map<std::pair<int, int>, RadiationSeries> read_wamit_1(const std::string& path, double rho, double length) {
  if (!(rho > 0.0) || !std::isfinite(rho)) throw std::invalid_argument("read_wamit_1: rho must be > 0");
  if (!(length > 0.0) || !std::isfinite(length)) throw std::invalid_argument("read_wamit_1: the length scale must be > 0");
  const std::string expected = "'PER I J Abar Bbar' (period, s; modes 1-6; nondimensional added mass and damping)";
  std::map<std::pair<int, int>, std::vector<Sample>> samples;
  std::map<std::pair<int, int>, RadiationSeries> out;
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
    const int i = static_cast<int>(row.values[1]), j = static_cast<int>(row.values[2]);
    const double scale = rho * std::pow(length, length_power(i, j));  // rho L^k
    const double added_mass = row.values[3] * scale;
    RadiationSeries& series = out[{i, j}];
    if (limit) {
      std::optional<double>& slot = per == 0.0 ? series.added_mass_infinite_frequency : series.added_mass_zero_frequency;
      if (slot)
        throw InputError(path, row.line, 1, "expected each (I, J) once per period, got a second " +
                                                std::string(per == 0.0 ? "PER = 0" : "PER < 0") + " row for (" +
                                                std::to_string(i) + ", " + std::to_string(j) + ")");
      slot = added_mass;
      continue;
    }
    const double omega = 2.0 * std::numbers::pi / per;  // rad/s
    samples[{i, j}].push_back({1.0 / per, added_mass, row.values[4] * scale * omega, row.line});
  }
  if (out.empty()) throw InputError(path, "", "expected rows " + expected + ", found none");
  for (auto& [pair, list] : samples) {
    std::stable_sort(list.begin(), list.end(), [](const Sample& a, const Sample& b) { return a.frequency < b.frequency; });
    RadiationSeries& series = out[pair];
    for (std::size_t k = 0; k < list.size(); ++k) {
      if (k > 0 && list[k].frequency == list[k - 1].frequency)
        throw InputError(path, std::max(list[k].line, list[k - 1].line), 1,
                         "expected each (I, J) once per period, got (" + std::to_string(pair.first) + ", " +
                             std::to_string(pair.second) + ") twice at PER = " + format_number(1.0 / list[k].frequency) +
                             " s (lines " + std::to_string(std::min(list[k].line, list[k - 1].line)) + " and " +
                             std::to_string(std::max(list[k].line, list[k - 1].line)) + ")");
      series.frequency.push_back(list[k].frequency);
      series.added_mass.push_back(list[k].added_mass);
      series.damping.push_back(list[k].damping);
    }
  }
  return out;
}

}  // namespace floatdyn
