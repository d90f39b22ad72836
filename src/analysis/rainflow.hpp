// Rainflow cycle counting (ASTM E1049-85 (2017), section 5.4.4, the three-point method on the reversals of a
// whole record, residue counted as half cycles) and the damage-equivalent load of the counted ranges for an
// S-N curve N(S) = K S^-m (Palmgren-Miner):
//   DEL = ( sum_i n_i S_i^m / N_eq )^(1/m)
// n_i the count (1 or 0.5) of range S_i, N_eq the equivalent cycle count. The DEL is the constant range that,
// repeated N_eq times, does the same damage as the record: for a sine of amplitude A with N whole cycles and
// N_eq = N it is 2A.
#pragma once

#include <vector>

namespace floatdyn {

struct RainflowCycle {
  double range = 0.0;  // |peak - valley|, the signal's unit
  double mean = 0.0;   // (peak + valley) / 2
  double count = 0.0;  // 1 (a full cycle) or 0.5 (a half cycle)
};

// The turning points of x: the first and last samples and every strict local extremum (plateaus count once).
std::vector<double> reversals(const std::vector<double>& x);

// The cycles of the record x, in the order they close (ASTM E1049 5.4.4).
std::vector<RainflowCycle> rainflow_cycles(const std::vector<double>& x);

// DEL for S-N slope m > 0 and N_eq > 0 equivalent cycles (0 for a constant record).
double damage_equivalent_load(const std::vector<RainflowCycle>& cycles, double slope, double equivalent_cycles);

}  // namespace floatdyn
