#include "src/io/sweep_file.hpp"

#include <algorithm>
#include <filesystem>
#include <optional>

#include "src/io/input_error.hpp"
#include "src/io/yaml_reader.hpp"

namespace floatdyn {

namespace {

// The settings of a map of model keys to scalar values (`set` or one item of `cases`).
std::vector<SweepSetting> settings_of(const InputNode& map) {
  std::vector<SweepSetting> out;
  for (const std::string& key : map.keys()) {
    const std::string where = map.path() + "." + key;
    if (map.is_map(key) || map.is_sequence(key)) map.fail(key, "expected one value (a number or text) for the model key");
    out.push_back({key, map.text(key), where});
  }
  return out;
}

void add_key(std::vector<std::string>& keys, const std::string& key) {
  if (std::find(keys.begin(), keys.end(), key) == keys.end()) keys.push_back(key);
}

// The cartesian product of the grid's lists, the first key varying slowest.
std::vector<std::vector<SweepSetting>> grid_cases(const InputNode& grid, std::vector<std::string>& keys) {
  std::vector<std::vector<SweepSetting>> lists;
  for (const std::string& key : grid.keys()) {
    if (!grid.is_sequence(key)) grid.fail(key, "expected a list of values for the model key");
    std::vector<SweepSetting> values;
    for (const InputNode& item : grid.sequence(key)) {
      values.push_back({key, item.as_text(), item.path()});
    }
    if (values.empty()) grid.fail(key, "expected a non-empty list of values (an empty list gives no cases)");
    lists.push_back(std::move(values));
    add_key(keys, key);
  }
  if (lists.empty()) grid.fail("", "expected at least one model key with a list of values");
  std::vector<std::vector<SweepSetting>> cases(1);
  for (const std::vector<SweepSetting>& values : lists) {
    std::vector<std::vector<SweepSetting>> next;
    for (const std::vector<SweepSetting>& c : cases)
      for (const SweepSetting& v : values) {
        next.push_back(c);
        next.back().push_back(v);
      }
    cases = std::move(next);
  }
  return cases;
}

std::vector<std::vector<SweepSetting>> listed_cases(const InputNode& root, std::vector<std::string>& keys) {
  std::vector<std::vector<SweepSetting>> cases;
  for (const InputNode& item : root.sequence("cases")) {
    cases.push_back(settings_of(item));
    for (const SweepSetting& s : cases.back()) add_key(keys, s.key);
  }
  if (cases.empty()) root.fail("cases", "expected a non-empty list of cases");
  return cases;
}

SweepStatisticsSettings statistics_of(const InputNode& root) {
  SweepStatisticsSettings s;
  const std::optional<InputNode> node = root.optional_child("statistics");
  if (!node) return s;
  if (node->has("channels"))
    for (const InputNode& c : node->sequence("channels")) s.channels.push_back(c.as_text());
  s.from = node->non_negative("from", s.from, "start of the analysed window, s");
  s.sn_slope = node->positive("sn_slope", s.sn_slope, "S-N slope m");
  s.equivalent_frequency = node->positive("equivalent_frequency", s.equivalent_frequency, "frequency of the DEL's cycles, Hz");
  s.extreme_duration = node->positive("extreme_duration", s.extreme_duration, "duration of the expected maximum, s");
  return s;
}

}  // namespace

SweepDescription read_sweep_file(const std::string& path) {
  YamlReader reader = YamlReader::from_file(path);
  const InputNode root = reader.root();
  SweepDescription sweep;
  sweep.file = path;
  sweep.text = reader.text();
  const std::filesystem::path model(root.text("model"));
  sweep.model = model.is_absolute() ? model.string() : (std::filesystem::path(path).parent_path() / model).string();
  if (const std::optional<InputNode> set = root.optional_child("set")) sweep.common = settings_of(*set);
  if (!std::filesystem::is_regular_file(sweep.model)) root.fail("model", "expected a model file, got \"" + sweep.model + "\" (no such file)");
  const bool grid = root.has("grid"), listed = root.has("cases");
  if (!grid && !listed) {
    statistics_of(root);
    reader.reject_unknown_keys();  // a misspelt "grid" is named as such
  }
  if (grid == listed) root.fail(grid ? "cases" : "grid", grid ? "expected either grid or cases, not both" : "expected a grid or a list of cases");
  sweep.cases = grid ? grid_cases(root.child("grid"), sweep.keys) : listed_cases(root, sweep.keys);
  sweep.statistics = statistics_of(root);
  reader.reject_unknown_keys();
  return sweep;
}

}  // namespace floatdyn
