// What the subcommands share: exit statuses, the model overrides of the command line, reading a model with
// them, and the parsers of common options. One file per command (decay_command.cpp, ...) includes it.
#pragma once

#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "models/mooring/catenary.hpp"
#include "src/cli/arguments.hpp"
#include "src/io/model_description.hpp"
#include "src/io/yaml_reader.hpp"

namespace floatdyn::cli {

constexpr int exit_ok = 0;
constexpr int exit_failure = 1;
constexpr int exit_bad_input = 2;
constexpr double rad_to_deg = 180.0 / std::numbers::pi;

// Every --set, and the shortcuts --integrator, --mooring, --dynpre as --set values after them.
std::vector<std::string> model_overrides(Arguments& args);

// Reads the model with the --set overrides; returns the description and the effective text.
std::pair<ModelDescription, std::string> load_model(const std::string& path, const std::vector<std::string>& sets);
// The same for a model already parsed (YamlReader::from_string: the Python module's dict).
std::pair<ModelDescription, std::string> load_model(YamlReader reader, const std::vector<std::string>& sets);

// The models' notes (ModelDescription::notes) that load_model collected: run_command_line prints them on stderr
// once the command has ended without an input error (a refused input stays one line).
std::vector<std::string>& pending_notes();

// "surge" ... "yaw" -> 0 ... 5 (InputError naming --dof otherwise).
int dof_index(const std::string& name);

// A comma list of positive numbers for `option` (InputError naming it otherwise).
std::vector<double> parse_list(const std::string& text, const std::string& option);

// How the run's steps are set, for the summaries: "dt 0.05 s" for Newmark and HHT, "rtol 0.001" for IDA, CVODE
// and ESDIRK (their simulation.dt is only the first step).
std::string step_setting(const SimulationDescription& simulation);

// floatdyn decay (decay_command.cpp).
int command_decay(Arguments& args);

// floatdyn sweep SWEEP.yaml -o DIR (sweep_command.cpp).
int command_sweep(Arguments& args);

// floatdyn spectrum RESULT.h5 (spectrum_command.cpp).
int command_spectrum(Arguments& args);

// floatdyn import moordyn FILE (import_command.cpp).
int command_import(Arguments& args);

// floatdyn catenary (catenary_command.cpp): the line of --span, --height, --length, --ea, --weight and --cb,
// its solution (InputError naming the option for a bad value), and the command.
struct CatenaryRequest {
  CatenaryLine line{};
  double span = 0.0;    // m, horizontal anchor-to-fairlead distance
  double height = 0.0;  // m, fairlead above the anchor
};
CatenaryRequest catenary_request(Arguments& args);
CatenarySolution solve_catenary_request(const CatenaryRequest& request);
int command_catenary(Arguments& args);

}  // namespace floatdyn::cli
