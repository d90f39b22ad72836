// A deck of validation/cases read as the CLI reads it, with --set style overrides ("simulation.dt=0.1").
#pragma once

#include <string>
#include <vector>

#include "src/io/model_reader.hpp"
#include "src/io/yaml_reader.hpp"

namespace floatdyn {

inline ModelDescription validation_deck(const std::string& file, const std::vector<std::string>& sets = {}) {
  YamlReader reader = YamlReader::from_file(std::string(FLOATDYN_SOURCE_DIR) + "/validation/cases/" + file);
  for (const std::string& s : sets) reader.set(s);
  return read_model(reader);
}

}  // namespace floatdyn
