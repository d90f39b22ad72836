#include "src/system/sweep_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "src/analysis/expected_maximum.hpp"
#include "src/analysis/rainflow.hpp"
#include "src/io/hdf5_file.hpp"

namespace floatdyn {

namespace {

const std::vector<std::string> coordinates = {"surge", "sway", "heave", "roll", "pitch", "yaw"};

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// The channel's samples from the result file.
std::vector<double> channel_values(const std::string& file, const std::string& channel) {
  const auto coordinate = std::find(coordinates.begin(), coordinates.end(), channel);
  if (coordinate != coordinates.end()) {
    std::vector<hsize_t> dims;
    const std::vector<double> q = read_dataset(file, "platform/position", &dims);
    const size_t column = size_t(coordinate - coordinates.begin());
    std::vector<double> out;
    for (size_t r = 0; r < dims.at(0); ++r) out.push_back(q[r * 6 + column]);
    return out;
  }
  if (channel == "wave_elevation") return read_dataset(file, "waves/elevation");
  const size_t dot = channel.rfind('.');
  if (dot == std::string::npos || !is_tension_channel(channel))
    throw std::runtime_error("unknown channel \"" + channel + "\"");
  return read_dataset(file, "mooring/" + channel.substr(0, dot) + "/" + channel.substr(dot + 1));
}

}  // namespace

bool is_tension_channel(const std::string& channel) {
  return ends_with(channel, ".fairlead_tension") || ends_with(channel, ".anchor_tension");
}

std::string channel_units(const std::string& channel) {
  if (is_tension_channel(channel)) return "N";
  if (channel == "roll" || channel == "pitch" || channel == "yaw") return "rad";
  return "m";
}

std::vector<std::string> available_channels(const std::vector<std::string>& line_names) {
  std::vector<std::string> out = coordinates;
  out.push_back("wave_elevation");
  for (const std::string& l : line_names) {
    out.push_back(l + ".fairlead_tension");
    out.push_back(l + ".anchor_tension");
  }
  return out;
}

std::vector<std::string> default_channels(const std::vector<std::string>& line_names) {
  std::vector<std::string> out = {"surge", "heave", "pitch"};
  for (const std::string& l : line_names) out.push_back(l + ".fairlead_tension");
  return out;
}

ChannelStatistics channel_statistics(const std::string& file, const std::string& channel,
                                     const SweepStatisticsSettings& settings) {
  const std::vector<double> time = read_dataset(file, "time");
  const std::vector<double> all = channel_values(file, channel);
  const size_t first = size_t(std::lower_bound(time.begin(), time.end(), settings.from) - time.begin());
  if (time.size() != all.size() || time.size() < first + 2)
    throw std::runtime_error("fewer than 2 output rows from t = " + std::to_string(settings.from) + " s");
  const std::vector<double> x(all.begin() + std::ptrdiff_t(first), all.end());
  const double dt = time[1] - time[0];
  const double window = time.back() - time[first];  // s
  ChannelStatistics s;
  const ExpectedMaximum e = expected_maximum(x, dt, settings.extreme_duration);
  s.mean = e.mean;
  s.std = e.std;
  s.min = *std::min_element(x.begin(), x.end());
  s.max = *std::max_element(x.begin(), x.end());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  s.expected_maximum = s.upcrossing_rate = s.del = s.equivalent_cycles = nan;
  if (is_tension_channel(channel)) {
    s.expected_maximum = e.expected_maximum;
    s.upcrossing_rate = e.upcrossing_rate;
    s.equivalent_cycles = settings.equivalent_frequency * window;
    s.del = damage_equivalent_load(rainflow_cycles(x), settings.sn_slope, s.equivalent_cycles);
  }
  return s;
}

}  // namespace floatdyn
