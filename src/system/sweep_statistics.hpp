// Statistics of one channel of a case's result file over the analysed window [from, end]: mean, standard
// deviation, min and max; for a tension also Davenport's expected maximum over extreme_duration
// (src/analysis/expected_maximum.hpp) and the damage-equivalent load of its rainflow ranges
// (src/analysis/rainflow.hpp) for S-N slope m and N_eq = equivalent_frequency x the window's duration.
//
// Channels: surge, sway, heave (m), roll, pitch, yaw (rad), wave_elevation (m), and per mooring line
// <line>.fairlead_tension and <line>.anchor_tension (N).
#pragma once

#include <string>
#include <vector>

#include "src/io/sweep_file.hpp"

namespace floatdyn {

struct ChannelStatistics {
  double mean = 0.0, std = 0.0, min = 0.0, max = 0.0;
  // Tensions only (NaN otherwise):
  double expected_maximum = 0.0;  // Davenport, over extreme_duration
  double upcrossing_rate = 0.0;   // 1/s, the nu0 it used
  double del = 0.0;               // damage-equivalent load range
  double equivalent_cycles = 0.0; // N_eq of the DEL
};

bool is_tension_channel(const std::string& channel);
std::string channel_units(const std::string& channel);

// The channel names a model with these mooring lines offers.
std::vector<std::string> available_channels(const std::vector<std::string>& line_names);
// The default channels: surge, heave, pitch and every line's fairlead tension.
std::vector<std::string> default_channels(const std::vector<std::string>& line_names);

// std::runtime_error if the file lacks the channel or the window holds fewer than 2 samples.
ChannelStatistics channel_statistics(const std::string& result_file, const std::string& channel,
                                     const SweepStatisticsSettings& settings);

}  // namespace floatdyn
