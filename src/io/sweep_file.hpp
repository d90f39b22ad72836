// Reads a sweep file (YAML, docs/model-file.md "Sweep files"): a base model and the cases to run it with, each
// case a list of --set assignments. Either a grid (the cartesian product of one list of values per key, the
// first key varying slowest) or an explicit list of cases; `set` holds assignments common to every case;
// `statistics` chooses the channels and the settings of the summary's statistics.
//
// Sample:
//   model: oc4-semi-jonswap.yaml          # relative to the sweep file
//   set: {simulation.duration: 600}
//   grid:
//     environment.waves.hs: [2, 4, 6]
//     environment.waves.tp: [8, 10, 12]
//     environment.waves.seed: [1, 2]
//   statistics: {channels: [surge, pitch, line1.fairlead_tension], from: 100, sn_slope: 3}
//
// Values are YAML scalars, passed on as the text of a --set; whether a key exists in the model is checked
// when the cases are read as models (the sweep command does that for every case before it starts).
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace floatdyn {

struct SweepSetting {
  std::string key;    // a model key path, "environment.waves.hs"
  std::string value;  // YAML text of the value, "2.5"
  std::string where;  // the sweep file's key path it came from, "grid.environment.waves.hs" or "cases[3]..."
  std::string assignment() const { return key + "=" + value; }
};

struct SweepStatisticsSettings {
  std::vector<std::string> channels;  // empty: surge, heave, pitch and every line's fairlead tension
  double from = 0.0;                  // s, start of the analysed window
  double sn_slope = 3.0;              // m of the S-N curve N = K S^-m (DNV-OS-E301's chain and wire curves: 3)
  double equivalent_frequency = 1.0;  // Hz: the DEL's N_eq = this x the analysed duration (a 1-Hz DEL)
  double extreme_duration = 3600.0;   // s, the duration of the expected maximum
};

struct SweepDescription {
  std::string file;                              // the sweep file, as given
  std::string text;                              // as read
  std::string model;                             // the base model, resolved against the sweep file's folder
  std::vector<SweepSetting> common;              // `set`, for every case
  std::vector<std::string> keys;                 // the model keys the cases vary, in file order
  std::vector<std::vector<SweepSetting>> cases;  // per case, its own settings
  SweepStatisticsSettings statistics;
};

// InputError naming the file and key for an unknown key, an empty grid or list, a value that is not a scalar.
SweepDescription read_sweep_file(const std::string& path);

}  // namespace floatdyn
