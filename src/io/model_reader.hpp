// Reads a floatdyn model file (YAML, format in docs/model-file.md) into a ModelDescription. Every problem
// is an InputError naming the file, the key path and what was expected; unknown keys are errors.
#pragma once

#include <string>
#include <vector>

#include "src/io/model_description.hpp"
#include "src/io/yaml_reader.hpp"

namespace floatdyn {

// Reads and checks the model. `overrides` are --set assignments ("simulation.dt=0.02") applied first.
ModelDescription read_model(YamlReader& reader);
ModelDescription read_model_file(const std::string& path, const std::vector<std::string>& overrides = {});

// The `inertia` of a mass item ([Ixx, Iyy, Izz] or six values, kg m^2; zero when absent), checked as for rigid masses.
Matrix3 inertia_tensor_of(const InputNode& node);

// A number as a user wrote it, for messages: shortest round form ("-6.5", not "-6.500000").
std::string number_text(double x);

// A 6 x 6 matrix at `key` (six rows of six numbers, SI units, entries up to 1e15; zero when absent), as for
// platform.linear.
Matrix6 matrix6_of(const InputNode& node, const std::string& key);

}  // namespace floatdyn
