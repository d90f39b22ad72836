#include "src/cli/commands.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "floatdyn_version.hpp"
#include "models/mooring/catenary.hpp"
#include "models/waves/dispersion.hpp"
#include "src/cli/arguments.hpp"
#include "src/cli/command_support.hpp"
#include "src/cli/json.hpp"
#include "src/cli/output_path.hpp"
#include "src/cli/report_json.hpp"
#include "src/analysis/spectral_summary.hpp"
#include "src/io/hdf5_file.hpp"
#include "src/io/input_error.hpp"
#include "src/io/model_reader.hpp"
#include "src/system/model_builder.hpp"
#include "src/system/convergence_study.hpp"
#include "src/system/decay_study.hpp"
#include "src/system/equivalent_drag.hpp"
#include "src/system/interrupt.hpp"
#include "src/system/line_outputs.hpp"
#include "src/system/model_check.hpp"
#include "src/system/model_statics.hpp"
#include "src/system/rao_study.hpp"
#include "src/io/result_file.hpp"
#include "src/system/simulation.hpp"
#include "src/system/static_equilibrium.hpp"

namespace floatdyn::cli {

namespace {

const char* const dof_names[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};

const char* usage_text =
    "usage: floatdyn <command> [options]\n"
    "\n"
    "commands:\n"
    "  run MODEL [-o FILE.h5] [--set key.path=value ...] [--quiet]\n"
    "      time-domain simulation; results appended to FILE.h5 during the run (default: MODEL's name .h5);\n"
    "      SIGINT or SIGTERM ends the run at the next output row: every row is kept, the file's status says\n"
    "      \"interrupted at t = ...\", exit status 130 or 143\n"
    "  statics MODEL [--set key.path=value ...] [--json]\n"
    "      static equilibrium in still water: platform offset and line tensions\n"
    "  check MODEL [--current U] [--set key.path=value ...] [--json]\n"
    "      mass, hydrostatics, mooring stiffness, added mass and natural-period estimates at equilibrium\n"
    "  decay MODEL (--dof surge|sway|heave|roll|pitch|yaw | --all) [--amplitude A | A1,...,A6] [--duration S]\n"
    "        [--json]\n"
    "      free decay from the equilibrium offset by A (m or deg, default 1): natural period, damping ratio\n"
    "      (first 3 cycles after the release, the release cycle on its own, linear + quadratic fit, each cycle\n"
    "      in --json), and the same band-passed about the released mode so that coupled modes do not bias it\n"
    "  rao MODEL --periods 1.6:0.1:3.0 --height H [-o FILE.h5] [--heading DEG] [--transient N] [--fit N] [--json]\n"
    "      regular-wave runs (in parallel): amplitude per unit wave amplitude and phase of motions and tensions\n"
    "      (at most 10000 periods; --transient and --fit are whole numbers of periods, 1 to 1000)\n"
    "  study convergence MODEL --integrators newmark,hht,ida,cvode,esdirk [--dt 0.4,0.2,...] [--rtol 1e-3,...]\n"
    "        [--reference ida:1e-11] [-o study.h5]\n"
    "      each setting against a reference run: errors, wall time, work (a work-precision table)\n"
    "  spectrum RESULT.h5 [--from T0] [--segment S] [--band F1,F2] [-o PSD.h5] [--json]\n"
    "      Welch power spectral densities of the wave, the platform motions and the line tensions of a run;\n"
    "      --band (Hz): each signal's std dev, peak and response per unit wave sqrt(S / S_wave) in that band\n"
    "  catenary --span X --height Z --length L --ea EA --weight W [--cb CB] [--json]\n"
    "      one elastic catenary line (W: weight per unit length in water, N/m; CB: seabed friction)\n"
    "  import moordyn FILE [--model dynamic|quasi-static]\n"
    "      prints the floatdyn mooring section (YAML) equivalent to a MoorDyn input file (v2, or v1's sections);\n"
    "      a model file may also name the file directly: mooring: {moordyn_file: FILE}\n"
    "  sweep SWEEP.yaml -o DIR [--jobs N] [--resume] [--case K] [--slurm]\n"
    "      every case of a sweep file (a base model and a grid or list of --set values) as a run: DIR/case-NNNN.h5\n"
    "      per case and DIR/summary.h5 (settings, status, wall and CPU time, channel statistics, expected 1-hour\n"
    "      maximum and damage-equivalent load of tensions); N case processes at once (default: every core), or\n"
    "      under `mpirun -n N floatdyn sweep ...` the cases shared over the ranks; --resume keeps complete case\n"
    "      files; --case K runs case K only; --slurm writes DIR/sweep.slurm, a job array of --case runs\n"
    "  version\n"
    "\n"
    "\n"
    "every command that reads a MODEL also takes, for one run without editing the file:\n"
    "  --set key.path=value      any value of the model file (repeatable)\n"
    "  --integrator NAME         newmark, hht, ida, cvode or esdirk (simulation.integrator)\n"
    "  --mooring MODEL           quasi-static or dynamic (mooring.model)\n"
    "  --dynpre on|off           the axial Froude-Krylov load of slender members (hydro.axial_froude_krylov)\n"
    "\n"
    "-o FILE (run, rao, study, spectrum): an existing FILE is replaced, as HDF5 tools do, but only once the\n"
    "  command has read its input and started (it is written under a temporary name in FILE's folder until\n"
    "  then); FILE may not be one of the command's inputs (the model, a file it extends or reads, the RESULT)\n"
    "  and may not be a directory. `floatdyn COMMAND --help` prints this text.\n"
    "\n"
    "exit status: 0 success, 1 the computation failed, 2 bad input or usage\n";

std::string joined_command_line(int argc, char** argv) {
  std::string out;
  for (int i = 0; i < argc; ++i) out += (i ? " " : "") + std::string(argv[i]);
  return out;
}

// Linear (Airy) waves past Miche's breaking limit are outside the model: one warning on stderr, and the run
// goes on.
// A natural period for the text tables: "free" for an unrestrained coordinate's infinite period (JSON: null).
std::string period_text(double period) {
  if (std::isinf(period)) return "free";
  std::ostringstream out;
  out << period;
  return out.str();
}

bool past_breaking(const ModelDescription& model, double height, double period) {
  return height > breaking_height(period, model.environment.depth, model.environment.g);
}

void warn_breaking(const ModelDescription& model, const std::string& where, const std::string& key, double height,
                   double period) {
  const double limit = breaking_height(period, model.environment.depth, model.environment.g);
  std::ostringstream out;
  out << "floatdyn: warning: " << where << ": " << key << ": H = " << height << " m at T = " << period
      << " s is past the breaking limit H_b = 0.142 L tanh(k h) = " << std::setprecision(3) << limit
      << " m (Miche); the linear wave model does not hold there\n";
  std::cerr << out.str();
}

class ProgressBar {
 public:
  explicit ProgressBar(bool enabled) : enabled_(enabled) {}
  void update(const RunProgress& p) {
    if (!enabled_) return;
    const auto now = std::chrono::steady_clock::now();
    if (p.time < p.duration && now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    const double fraction = p.duration > 0.0 ? p.time / p.duration : 1.0;
    const int width = 30;
    const int filled = static_cast<int>(fraction * width);
    std::string bar(static_cast<size_t>(filled), '=');
    if (filled < width) bar += '>' + std::string(static_cast<size_t>(width - filled - 1), ' ');
    const double speed = p.wall_seconds > 0.0 ? p.time / p.wall_seconds : 0.0;
    std::fprintf(stderr, "\r[%s] %5.1f%%  t = %.1f / %.1f s  %.1f simulated s per wall s ", bar.c_str(),
                 100.0 * fraction, p.time, p.duration, speed);
    std::fflush(stderr);
    if (p.time >= p.duration) std::fprintf(stderr, "\n");
  }

 private:
  bool enabled_;
  std::chrono::steady_clock::time_point last_{};
};

// Tensions print in kN at full scale and in N at model scale, so a 5 N tank line does not read 0.0 kN.
struct ForceUnit {
  const char* name;
  double scale;  // N per unit
};
ForceUnit force_unit(double largest_force) { return largest_force >= 1e3 ? ForceUnit{"kN", 1e3} : ForceUnit{"N", 1.0}; }

void print_run_summary(const ModelDescription& model, const RunSummary& s, const std::string& output) {
  std::ostringstream out;
  out << std::fixed;
  out << "floatdyn " << version_string << ": " << (model.name.empty() ? model.file : model.name) << "\n";
  out << std::defaultfloat << "integrator " << s.integrator << ", " << step_setting(model.simulation) << ", "
      << s.duration << " s simulated, " << s.output_rows << " output rows";
  if (!output.empty()) out << " -> " << output;
  out << "\n";
  const Vector6& p0 = s.start_position;
  out << std::fixed << std::setprecision(3) << "start: surge " << p0[0] << " m, heave " << p0[2] << " m, pitch "
      << p0[4] * rad_to_deg << " deg" << (model.simulation.start_from_equilibrium ? " (static equilibrium)" : "")
      << "\n";
  out << "motion over " << std::setprecision(1) << s.analysis_start << "-" << s.duration << " s"
      << "        mean   amplitude\n";
  const auto row = [&](const char* name, const char* unit, double scale) {
    const SignalSummary& m = s.motions.at(name);
    out << "  " << std::left << std::setw(7) << name << std::setw(6) << unit << std::right << std::setprecision(4)
        << std::setw(17) << m.mean * scale << std::setw(12) << m.amplitude * scale << "\n";
  };
  row("surge", "[m]", 1.0);
  row("heave", "[m]", 1.0);
  row("pitch", "[deg]", rad_to_deg);
  if (!s.fairlead_tension.empty()) {
    double largest = 0.0;
    for (const auto& [name, t] : s.fairlead_tension) largest = std::max(largest, t.max);
    const ForceUnit unit = force_unit(largest);
    out << "fairlead tension [" << unit.name << "]" << (unit.scale > 1 ? "" : " ") << "            min         max\n";
    for (const auto& [name, t] : s.fairlead_tension)
      out << "  " << std::left << std::setw(13) << name << std::right << std::setprecision(unit.scale > 1 ? 1 : 4)
          << std::setw(17) << t.min / unit.scale << std::setw(12) << t.max / unit.scale << "\n";
  }
  const SolverStatistics& st = s.statistics;
  out << std::setprecision(2) << "wall time " << s.wall_time << " s ("
      << std::setprecision(1) << (s.wall_time > 0 ? s.duration / s.wall_time : 0.0)
      << " simulated s per wall s); steps " << st.steps << "; Newton iterations " << st.newton_iterations << " ("
      << std::setprecision(2) << (st.steps ? double(st.newton_iterations) / double(st.steps) : 0.0)
      << " per step); residual evaluations " << st.residual_evaluations << "; Jacobian evaluations "
      << st.jacobian_evaluations << "\n";
  std::cout << out.str();
}

int command_run(Arguments& args) {
  std::string output = args.option("-o", "");
  const std::vector<std::string> sets = model_overrides(args);
  const bool quiet = args.flag("--quiet");
  const std::string model_path = args.positional("MODEL");
  args.finish();
  auto [model, text] = load_model(model_path, sets);
  const WaveDescription& waves = model.environment.waves;
  if (waves.type == "regular" && past_breaking(model, waves.height, waves.period))
    warn_breaking(model, model.file, "environment.waves.height", waves.height, waves.period);
  if (output.empty()) {
    std::string stem = model_path.substr(model_path.find_last_of('/') + 1);
    stem = stem.substr(0, stem.find_last_of('.'));
    output = stem + ".h5";
  }
  check_output_path(output, model_input_files(model_path, text));
  RunOptions options;
  options.output_path = output;
  options.model_text = text;
  options.command_line = args.command_line();
  options.stop_on_interrupt = true;
  const bool progress = !quiet && isatty(STDERR_FILENO);
  ProgressBar bar(progress);
  options.on_progress = [&bar](const RunProgress& p) { bar.update(p); };
  install_interrupt_handlers();
  const RunSummary summary = run_simulation(model, options);
  if (summary.interrupted_by != 0) {
    std::cerr << (progress ? "\n" : "") << "floatdyn: run interrupted by " << interrupt_name(summary.interrupted_by)
              << " at t = " << summary.end_time << " s; " << summary.output_rows << " output rows in " << output
              << "\n";
    return 128 + summary.interrupted_by;
  }
  if (!quiet) print_run_summary(model, summary, output);
  return exit_ok;
}

std::string unrestrained_list(const std::vector<int>& dofs) {
  std::string out;
  for (int i : dofs) out += (out.empty() ? "" : ", ") + std::string(dof_names[i]);
  return out;
}

int command_statics(Arguments& args) {
  const std::vector<std::string> sets = model_overrides(args);
  const bool json = args.flag("--json");
  const std::string model_path = args.positional("MODEL");
  args.finish();
  const auto [model, text] = load_model(model_path, sets);
  const StaticReport report = static_report(model);
  if (json) {
    std::cout << statics_json(report) << "\n";
    return exit_ok;
  }
  const Vector6& q = report.offset;
  const std::vector<LineOutput>& lines = report.lines;
  std::ostringstream out;
  out << std::fixed << "static equilibrium of " << (model.name.empty() ? model.file : model.name) << " ("
      << model.mooring.model << " mooring, max |R| = " << std::scientific << std::setprecision(2) << report.residual_norm
      << std::fixed << ")\n";
  out << std::setprecision(4) << (report.prescribed ? "platform (prescribed, at t = 0): surge " : "platform offset: surge ") << q[0] << " m, sway " << q[1] << " m, heave " << q[2]
      << " m, roll " << q[3] * rad_to_deg << " deg, pitch " << q[4] * rad_to_deg << " deg, yaw "
      << q[5] * rad_to_deg << " deg\n";
  if (!report.unrestrained.empty())
    out << "unrestrained (no restoring stiffness, held at the start position): "
        << unrestrained_list(report.unrestrained) << "\n";
  double largest = 0.0;
  for (const LineOutput& l : lines) largest = std::max(largest, l.fairlead_tension);
  const ForceUnit unit = force_unit(largest);
  const std::string kn = unit.scale > 1 ? "[kN]" : "[N] ";
  if (!lines.empty()) out << "line           fairlead " << kn << "   anchor " << kn << "   on seabed [m]\n";
  for (const LineOutput& l : lines)
    out << "  " << std::left << std::setw(12) << l.name << std::right << std::setprecision(unit.scale > 1 ? 1 : 4)
        << std::setw(15) << l.fairlead_tension / unit.scale << std::setw(14) << l.anchor_tension / unit.scale
        << std::setprecision(1) << std::setw(16) << l.seabed_length << "\n";
  std::cout << out.str();
  return exit_ok;
}

int command_check(Arguments& args) {
  const std::vector<std::string> sets = model_overrides(args);
  const bool json = args.flag("--json");
  const double current = args.has("--current") ? args.positive("--current", "current speed at the surface, m/s") : 0.0;
  const std::string model_path = args.positional("MODEL");
  args.finish();
  auto [model, text] = load_model(model_path, sets);
  const ModelCheck c = check_model(model);
  const EquivalentDrag drag = current > 0.0 ? equivalent_drag(model, current) : EquivalentDrag{};
  if (json) {
    std::cout << check_json(c, current > 0.0 ? &drag : nullptr) << "\n";
    return exit_ok;
  }
  std::ostringstream out;
  out << std::setprecision(5) << "model " << (model.name.empty() ? model.file : model.name) << "\n";
  out << "mass " << c.mass << " kg, centre of gravity (" << c.centre_of_gravity.transpose() << ") m\n";
  out << c.strips << " strips, " << c.faces << " faces; displaced volume at equilibrium " << c.displaced_volume
      << " m^3\n";
  if (!c.radiation_memory.empty()) out << "potential flow: radiation memory " << c.radiation_memory << "\n";
  out << "equilibrium (m, deg): " << c.equilibrium.head<3>().transpose() << "  "
      << (c.equilibrium.tail<3>() * rad_to_deg).transpose() << "\n";
  const char* const* names = dof_names;
  out << "dof      M + A (kg, kg m^2)   K hydrostatic    K gravity        K mooring        K total      T (s)\n";
  for (int i = 0; i < 6; ++i)
    out << std::left << std::setw(8) << names[i] << std::right << std::setw(14) << c.mass_matrix(i, i) + 0.0
        << std::setw(17) << c.hydrostatic_stiffness(i, i) + 0.0 << std::setw(17) << c.gravity_stiffness(i, i) + 0.0
        << std::setw(17) << c.mooring_stiffness(i, i) + 0.0 << std::setw(17) << c.total_stiffness(i, i) + 0.0
        << std::setw(11) << period_text(c.natural_periods[i]) << "\n";
  out << "(K in N/m for surge, sway, heave and N m/rad for roll, pitch, yaw; T = 2 pi sqrt((M + A)_ii / K_ii), "
         "uncoupled)\n";
  if (!c.unrestrained.empty())
    out << "unrestrained (no restoring stiffness, infinite period): " << unrestrained_list(c.unrestrained) << "\n";
  out << "coupled rigid-body modes of K phi = w^2 (M + A) phi (shape: m and rad per unit of the dominant DOF):\n";
  for (const CoupledMode& m : c.coupled_modes) {
    out << "  " << std::left << std::setw(7) << names[m.dominant_dof] << std::right << std::setw(11)
        << period_text(m.period) << (std::isinf(m.period) ? "    shape" : " s  shape");
    for (int i = 0; i < 6; ++i) out << std::setw(12) << m.shape[i] + 0.0;
    out << "\n";
  }
  if (!c.structure_modes.empty()) {
    out << "structure: " << c.structure_mass << " kg";
    if (c.structure_submerged_elements > 0) {
      out << ", " << c.structure_submerged_elements << " submerged elements";
      if (c.structure_piercing_elements > 0) out << " (" << c.structure_piercing_elements << " surface-piercing)";
      out << " displacing " << c.structure_displaced_volume << " m^3";
    }
    out << "; coupled modes of the platform with the structure (K phi = w^2 M phi, lines condensed statically):\n";
    for (const StructureMode& m : c.structure_modes)
      out << "  " << std::setw(12) << m.frequency << " Hz  platform share " << std::setw(10) << m.platform_share
          << "  largest: " << m.dominant << "\n";
  }
  for (int i = 0; i < 6; ++i)
    if (c.radiation_damping[i] != 0.0)
      out << "radiation damping " << names[i] << ": " << c.radiation_damping[i] << (i < 3 ? " kg/s" : " N m s/rad")
          << " (" << c.radiation_source[static_cast<size_t>(i)] << ")\n";
  if (!c.rayleigh_damping.isZero()) {
    out << "Rayleigh damping diagonal (N s/m, N m s/rad):";
    for (int i = 0; i < 6; ++i) out << " " << c.rayleigh_damping(i, i);
    out << "\n";
  }
  if (current > 0.0)
    out << "equivalent drag (MODEL Eq. 9-11) in a current of " << drag.current << " m/s: S = " << drag.projected_area
        << " m^2, C_d^D = " << drag.platform_cd << ", F_D,lines = " << drag.line_force << " N, C_D^Mooring = "
        << drag.mooring_cd << ", C_d^Q = " << drag.quasi_static_cd << "\n";
  for (const LineCheck& l : c.lines) {
    const ForceUnit unit = force_unit(l.fairlead_tension);
    out << "line " << l.name << ": fairlead " << l.fairlead_tension / unit.scale << " " << unit.name;
    if (l.anchor_end == "free")
      out << ", free end (first element " << l.anchor_tension / unit.scale << " " << unit.name << ")";
    else
      out << ", anchor " << l.anchor_tension / unit.scale << " " << unit.name;
    out << ", " << l.seabed_length << " m on the seabed\n";
    if (l.elements > 0)
      out << "  " << l.elements << " elements of " << l.element_length << " m; axial damping BA " << l.axial_damping
          << " N s = " << l.axial_damping_ratio << " of critical for the element's axial mode ("
          << l.axial_mode_frequency << " Hz)\n";
    if (l.bending_stiffness > 0.0) {
      out << "  beam line, EI " << l.bending_stiffness << " N m^2: anchor " << l.anchor_end;
      if (l.anchor_end == "clamped") out << " (moment at rest " << l.anchor_moment << " N m)";
      out << ", fairlead " << l.fairlead_end;
      if (l.fairlead_end == "clamped") out << " (moment at rest " << l.fairlead_moment << " N m)";
      out << "\n";
    }
  }
  std::cout << out.str();
  return exit_ok;
}

// Each RAO period is a run of its own: more than this many is taken for a typo in --periods.
constexpr size_t max_rao_periods = 10000;

// "1.6:0.1:3.0" (first:step:last) or "11.3,14.1,17" (s).
std::vector<double> parse_periods(const std::string& text) {
  std::vector<double> out;
  const auto number = [&](const std::string& s) {
    char* end = nullptr;
    const double x = std::strtod(s.c_str(), &end);
    if (s.empty() || *end != '\0' || !(x > 0.0) || !std::isfinite(x))
      throw InputError("command line", "--periods", "expected first:step:last or a comma list of positive periods (s), got \"" + text + "\"");
    return x;
  };
  if (text.find(':') != std::string::npos) {
    const size_t a = text.find(':'), b = text.find(':', a + 1);
    if (b == std::string::npos) return parse_periods("");
    const double first = number(text.substr(0, a)), step = number(text.substr(a + 1, b - a - 1)),
                 last = number(text.substr(b + 1));
    const double count = std::floor((last - first) / step + 1e-9) + 1.0;
    if (!(count <= max_rao_periods))
      throw InputError("command line", "--periods",
                       "expected at most " + std::to_string(max_rao_periods) + " periods, got \"" + text + "\"");
    for (int k = 0; k < static_cast<int>(count); ++k) out.push_back(first + k * step);
  } else {
    std::stringstream in(text);
    for (std::string item; std::getline(in, item, ',');) out.push_back(number(item));
    if (out.size() > max_rao_periods)
      throw InputError("command line", "--periods", "expected at most " + std::to_string(max_rao_periods) + " periods");
  }
  if (out.empty()) throw InputError("command line", "--periods", "expected at least one period");
  return out;
}

void write_rao_file(const std::string& path, const RaoTable& table, const std::string& model_text,
                    const std::string& command_line) {
  ResultFile file(path);
  file.set_root_attribute("floatdyn_version", version_string);
  file.set_root_attribute("command_line", command_line);
  file.set_root_attribute("model", model_text);
  std::string responses, units;
  for (size_t i = 0; i < table.responses.size(); ++i) {
    responses += (i ? ", " : "") + table.responses[i];
    units += (i ? ", " : "") + table.units[i];
  }
  file.set_root_attribute("responses", responses);
  const int width = static_cast<int>(table.responses.size());
  const int period = file.declare({"rao/period", 1, "s", "wave period"});
  const int amplitude = file.declare({"rao/amplitude", width, units, "first-harmonic amplitude per unit wave amplitude; columns: " + responses});
  const int phase = file.declare({"rao/phase", width, "rad", "first-harmonic phase relative to the wave elevation at the origin; columns: " + responses});
  const int mean = file.declare({"rao/mean", width, "m, rad or N", "mean over the fitted periods; columns: " + responses});
  const int second = file.declare({"rao/second_harmonic", width, units, "second-harmonic amplitude per unit wave amplitude; columns: " + responses});
  file.start();
  for (const RaoPoint& p : table.points) {
    file.append(period, &p.period);
    file.append(amplitude, p.amplitude.data());
    file.append(phase, p.phase.data());
    file.append(mean, p.mean.data());
    file.append(second, p.second_harmonic.data());
    file.end_row();
  }
  file.finish({}, {});
}

// A whole number of wave periods, 1 to 1000.
int period_count(Arguments& args, const std::string& option, const std::string& what) {
  const double n = args.positive(option, what);
  if (n != std::floor(n) || n > 1000.0)
    throw InputError("command line", option, "expected a whole number of periods from 1 to 1000 (" + what + ")");
  return static_cast<int>(n);
}

int command_rao(Arguments& args) {
  const std::vector<std::string> sets = model_overrides(args);
  RaoSettings settings;
  const std::vector<double> periods = parse_periods(args.option("--periods", ""));
  settings.height = args.positive("--height", "wave height, m");
  settings.heading = args.has("--heading") ? args.number("--heading", "wave heading, deg") / rad_to_deg : 0.0;
  if (args.has("--transient")) settings.transient_periods = period_count(args, "--transient", "periods discarded after the ramp");
  if (args.has("--fit")) settings.fit_periods = period_count(args, "--fit", "periods fitted");
  const std::string output = args.option("-o", "");
  const bool json = args.flag("--json");
  const std::string model_path = args.positional("MODEL");
  args.finish();
  auto [model, text] = load_model(model_path, sets);
  if (!output.empty()) check_output_path(output, model_input_files(model_path, text));
  for (const double period : periods)
    if (past_breaking(model, settings.height, period)) {
      warn_breaking(model, "command line", "--height", settings.height, period);
      break;
    }
  const RaoTable table = run_raos(model, periods, settings);
  if (!output.empty()) write_rao_file(output, table, text, args.command_line());
  if (json) {
    JsonWriter w;
    w.begin_object().key("responses").begin_array();
    for (const std::string& r : table.responses) w.string(r);
    w.end_array().key("points").begin_array();
    for (const RaoPoint& p : table.points) {
      w.begin_object().key("period").number(p.period);
      for (size_t i = 0; i < table.responses.size(); ++i)
        w.key(table.responses[i]).begin_object().key("amplitude").number(p.amplitude[i]).key("phase").number(p.phase[i]).end_object();
      w.end_object();
    }
    w.end_array().end_object();
    std::cout << w.str() << "\n";
    return exit_ok;
  }
  std::ostringstream out;
  out << "RAOs of " << (model.name.empty() ? model.file : model.name) << ", H = " << settings.height
      << " m: amplitude per unit wave amplitude [phase, deg]\n" << std::setw(8) << "T [s]";
  for (const std::string& r : table.responses) out << std::setw(22) << r;
  out << "\n";
  for (const RaoPoint& p : table.points) {
    out << std::fixed << std::setprecision(2) << std::setw(8) << p.period;
    for (size_t i = 0; i < p.amplitude.size(); ++i) {
      std::ostringstream cell;
      cell << std::setprecision(4) << std::defaultfloat << p.amplitude[i] << " [" << std::fixed << std::setprecision(0)
           << p.phase[i] * rad_to_deg << "]";
      out << std::setw(22) << cell.str();
    }
    out << "\n";
  }
  std::cout << out.str();
  return exit_ok;
}


const std::vector<std::string> study_integrators = {"newmark", "hht", "ida", "cvode", "esdirk"};

void write_study_file(const std::string& path, const ConvergenceStudy& study, const std::string& model_text,
                      const std::string& command_line) {
  ResultFile file(path);
  file.set_root_attribute("floatdyn_version", version_string);
  file.set_root_attribute("command_line", command_line);
  file.set_root_attribute("model", model_text);
  std::string signals, codes;
  for (size_t i = 0; i < study.signals.size(); ++i) signals += (i ? ", " : "") + study.signals[i];
  for (size_t i = 0; i < study_integrators.size(); ++i)
    codes += (i ? ", " : "") + std::to_string(i) + ": " + study_integrators[i];
  file.set_root_attribute("signals", signals);
  file.set_root_attribute("integrator_codes", codes);
  file.set_root_attribute("reference", study.reference.integrator + ":" + std::to_string(study.reference.value));
  const int width = static_cast<int>(study.signals.size());
  const auto scalar = [&](const std::string& name, const std::string& units, const std::string& what) {
    return file.declare({"study/" + name, 1, units, what});
  };
  const int code = scalar("integrator", "-", "integrator code: " + codes);
  const int value = scalar("setting", "s or -", "time step (newmark, hht) or relative tolerance (ida, cvode, esdirk)");
  const int wall = scalar("wall_time", "s", "wall time of the whole run");
  const int cpu = scalar("cpu_time", "s", "user + system CPU time of the whole run");
  const int steps = scalar("steps", "-", "accepted steps");
  const int residuals = scalar("residual_evaluations", "-", "residual evaluations");
  const int jacobians = scalar("jacobian_evaluations", "-", "Jacobian evaluations");
  const int solves = scalar("linear_solves", "-", "linear solves");
  const int newton = scalar("newton_iterations", "-", "Newton iterations");
  const int etf = scalar("error_test_failures", "-", "local error test failures");
  const int motion = scalar("motion_error", "-", "largest max-error over the moving coordinates, relative to their amplitude");
  const int tension = scalar("tension_error", "-", "largest max-error over the line tensions, relative to their amplitude");
  const int emax = file.declare({"study/error_max", width, "m, rad, N", "max over the output grid of |x - x_ref|; columns: " + signals});
  const int erms = file.declare({"study/error_rms", width, "m, rad, N", "rms over the output grid of x - x_ref; columns: " + signals});
  const int erel = file.declare({"study/relative_error_max", width, "-", "error_max over the reference amplitude; columns: " + signals});
  file.start();
  for (const StudyRun& r : study.runs) {
    const double c = static_cast<double>(
        std::find(study_integrators.begin(), study_integrators.end(), r.setting.integrator) - study_integrators.begin());
    const SolverStatistics& st = r.statistics;
    const double values[] = {c, r.setting.value, r.wall_time, r.cpu_time, double(st.steps), double(st.residual_evaluations),
                             double(st.jacobian_evaluations), double(st.linear_solves), double(st.newton_iterations),
                             double(st.error_test_failures), r.motion_error, r.tension_error};
    const int ids[] = {code, value, wall, cpu, steps, residuals, jacobians, solves, newton, etf, motion, tension};
    for (size_t k = 0; k < std::size(ids); ++k) file.append(ids[k], &values[k]);
    file.append(emax, r.error_max.data());
    file.append(erms, r.error_rms.data());
    file.append(erel, r.relative_error_max.data());
    file.end_row();
  }
  file.finish({{"reference/wall_time[s]", study.reference_wall_time},
               {"reference/cpu_time[s]", study.reference_cpu_time},
               {"reference/steps", double(study.reference_statistics.steps)},
               {"reference/residual_evaluations", double(study.reference_statistics.residual_evaluations)}},
              {});
}

int command_study(Arguments& args) {
  const std::string kind = args.positional("KIND");
  if (kind != "convergence") throw UsageError("unknown study \"" + kind + "\" (known: convergence)");
  const std::vector<std::string> sets = model_overrides(args);
  const std::string integrators = args.option("--integrators", "newmark");
  const std::string dts = args.option("--dt", "");
  const std::string rtols = args.option("--rtol", "");
  const StudySetting reference = parse_setting(args.option("--reference", "ida:1e-11"));
  const std::string output = args.option("-o", "");
  const std::string model_path = args.positional("MODEL");
  args.finish();
  auto [model, text] = load_model(model_path, sets);
  if (!output.empty()) check_output_path(output, model_input_files(model_path, text));
  std::vector<StudySetting> settings;
  std::stringstream in(integrators);
  for (std::string name; std::getline(in, name, ',');) {
    const bool fixed = name == "newmark" || name == "hht";
    const std::string& list = fixed ? dts : rtols;
    if (list.empty())
      throw InputError("command line", fixed ? "--dt" : "--rtol", "expected values for integrator " + name);
    for (double v : parse_list(list, fixed ? "--dt" : "--rtol")) settings.push_back({name, v});
  }
  const ConvergenceStudy study = run_convergence_study(model, settings, reference);
  if (!output.empty()) write_study_file(output, study, text, args.command_line());
  std::ostringstream out;
  out << "work-precision against " << reference.integrator << ":" << reference.value << " ("
      << study.reference_wall_time << " s wall, " << study.reference_cpu_time << " s CPU)\n";
  out << "integrator   setting    motion error  tension error   wall [s]    CPU [s]     steps  residuals  Jacobians\n";
  for (const StudyRun& r : study.runs)
    out << std::left << std::setw(10) << r.setting.integrator << std::right << std::setw(10) << std::setprecision(3)
        << r.setting.value << std::scientific << std::setprecision(2) << std::setw(15) << r.motion_error
        << std::setw(15) << r.tension_error << std::fixed << std::setprecision(2) << std::setw(11) << r.wall_time
        << std::setw(11) << r.cpu_time << std::setw(10) << r.statistics.steps << std::setw(11) << r.statistics.residual_evaluations << std::setw(11)
        << r.statistics.jacobian_evaluations << std::defaultfloat << "\n";
  std::cout << out.str();
  return exit_ok;
}

// The subcommand named `command`; its exit status (exceptions pass through).
int run_command(const std::string& command, Arguments& args) {
  if (command == "run") return command_run(args);
  if (command == "statics") return command_statics(args);
  if (command == "catenary") return command_catenary(args);
  if (command == "check") return command_check(args);
  if (command == "decay") return command_decay(args);
  if (command == "import") return command_import(args);
  if (command == "sweep") return command_sweep(args);
  if (command == "rao") return command_rao(args);
  if (command == "study") return command_study(args);
  if (command == "spectrum") return command_spectrum(args);
  if (command == "version" || command == "--version") {
    std::cout << "floatdyn " << version_string << "\n";
    return exit_ok;
  }
  if (command == "help" || command == "--help" || command == "-h") {
    std::cout << usage_text;
    return exit_ok;
  }
  std::cerr << "floatdyn: unknown command \"" << command << "\"\n" << usage_text;
  return exit_bad_input;
}

}  // namespace

int run_command_line(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << usage_text;
    return exit_bad_input;
  }
  const std::string command = argv[1];
  for (int i = 2; i < argc; ++i)
    if (std::string(argv[i]) == "--help" || std::string(argv[i]) == "-h") {
      std::cout << usage_text;
      return exit_ok;
    }
  Arguments args(argc, argv, 2, joined_command_line(argc, argv));
  try {
    const int status = run_command(command, args);
    for (const std::string& note : pending_notes()) std::cerr << "floatdyn: note: " << note << "\n";
    return status;
  } catch (const InputError& e) {
    std::cerr << "floatdyn: " << e.what() << "\n";
    return exit_bad_input;
  } catch (const UsageError& e) {
    std::cerr << "floatdyn " << command << ": " << e.what() << "\n";
    return exit_bad_input;
  } catch (const std::bad_alloc&) {
    std::cerr << "floatdyn: out of memory (a count in the model or the command line may be far too large)\n";
    return exit_failure;
  } catch (const std::logic_error& e) {
    // A library's precondition text ("stod", "vector::reserve") is no message for a user.
    std::cerr << "floatdyn: internal error, please report it with the command and the model: " << e.what() << "\n";
    return exit_failure;
  } catch (const std::exception& e) {
    std::cerr << "floatdyn: " << e.what() << "\n";
    return exit_failure;
  }
}

}  // namespace floatdyn::cli
