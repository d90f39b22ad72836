#include "src/analysis/rainflow.hpp"

#include <cmath>

namespace floatdyn {

std::vector<double> reversals(const std::vector<double>& x) {
  std::vector<double> out;
  for (double v : x) {
    if (!out.empty() && v == out.back()) continue;  // a plateau is one point
    // The last kept point is no turning point when the signal goes on in the same direction through it.
    if (out.size() >= 2 && (out.back() - out[out.size() - 2]) * (v - out.back()) > 0.0) out.back() = v;
    else out.push_back(v);
  }
  return out;
}

std::vector<RainflowCycle> rainflow_cycles(const std::vector<double>& x) {
  std::vector<RainflowCycle> cycles;
  std::vector<double> stack;  // the reversals not yet closed; stack[0] is the record's start while it stays
  const auto cycle = [](double a, double b, double count) { return RainflowCycle{std::abs(a - b), 0.5 * (a + b), count}; };
  for (double point : reversals(x)) {
    stack.push_back(point);
    // ASTM E1049 5.4.4: X the range of the last two points, Y the range of the two before; while X >= Y,
    // Y is a half cycle if it holds the start point, else a full cycle, and its two points go.
    while (stack.size() >= 3) {
      const size_t n = stack.size();
      const double X = std::abs(stack[n - 1] - stack[n - 2]);
      const double Y = std::abs(stack[n - 2] - stack[n - 3]);
      if (X < Y) break;
      if (n == 3) {
        cycles.push_back(cycle(stack[0], stack[1], 0.5));
        stack.erase(stack.begin());
      } else {
        cycles.push_back(cycle(stack[n - 3], stack[n - 2], 1.0));
        stack.erase(stack.end() - 3, stack.end() - 1);
      }
    }
  }
  // The residue: each remaining range a half cycle.
  for (size_t i = 0; i + 1 < stack.size(); ++i) cycles.push_back(cycle(stack[i], stack[i + 1], 0.5));
  return cycles;
}

double damage_equivalent_load(const std::vector<RainflowCycle>& cycles, double slope, double equivalent_cycles) {
  double damage = 0.0;  // sum n_i S_i^m
  for (const RainflowCycle& c : cycles) damage += c.count * std::pow(c.range, slope);
  return std::pow(damage / equivalent_cycles, 1.0 / slope);
}

}  // namespace floatdyn
