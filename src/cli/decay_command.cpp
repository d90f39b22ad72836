// floatdyn decay: free decay from the equilibrium offset in one coordinate (paper cases 2.1-2.6), with the
// natural period and the damping as the log decrement, the linear-plus-quadratic fit, the release cycle on its
// own, and the same analysis band-passed about the released mode (src/analysis/decay_analysis.hpp).
#include <iomanip>
#include <iostream>
#include <sstream>

#include "src/cli/command_support.hpp"
#include "src/cli/json.hpp"
#include "src/io/input_error.hpp"
#include "src/system/coupled_system.hpp"
#include "src/system/decay_study.hpp"

namespace floatdyn::cli {

namespace {

// "cycles": [{"amplitude": A_i, "damping_ratio": zeta_i}, ...] (A_i in m or rad).
void write_cycles(JsonWriter& w, const DecayAnalysis& a) {
  w.key("cycles").begin_array();
  for (size_t i = 0; i < a.cycle_amplitudes.size(); ++i)
    w.begin_object().key("amplitude").number(a.cycle_amplitudes[i]).key("damping_ratio").number(a.cycle_damping_ratios[i]).end_object();
  w.end_array();
}

// "work": J of each damping source over the record (negative: energy taken out), RunSummary's WorkBudget.
void write_work(JsonWriter& w, const WorkBudget& b) {
  w.key("work").begin_object();
  w.key("platform_drag").number(b.platform_drag).key("radiation").number(b.radiation);
  w.key("linear_damping").number(b.linear_damping).key("line_fairlead").number(b.line_fairlead);
  w.key("line_hydrodynamic").number(b.line_hydrodynamic).key("line_axial_damping").number(b.line_axial_damping);
  w.key("line_seabed").number(b.line_seabed);
  w.end_object();
}

// "half_cycles": {"extrema": [...], "centres": [...], "damping_ratios": [...]} (m or rad; -).
void write_half_cycles(JsonWriter& w, const HalfCycles& h) {
  w.key("half_cycles").begin_object();
  w.key("extrema").array(h.extrema).key("centres").array(h.centres).key("damping_ratios").array(h.damping_ratios);
  w.end_object();
}

// The first `count` values of v, scaled, fixed with `digits` decimals, separated by spaces.
std::string first_values(const std::vector<double>& v, size_t count, double scale, int digits) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(digits);
  for (size_t i = 0; i < v.size() && i < count; ++i) out << (i ? " " : "") << v[i] * scale + 0.0;
  return out.str();
}

// What the lines themselves take out (J): their Morison loads, axial damping and seabed.
double line_work(const WorkBudget& b) { return b.line_hydrodynamic + b.line_axial_damping + b.line_seabed; }

}  // namespace

int command_decay(Arguments& args) {
  const std::vector<std::string> sets = model_overrides(args);
  const bool all = args.flag("--all");
  const std::string dof = args.option("--dof", "");
  // One amplitude for every DOF, or six (surge, sway, heave in m; roll, pitch, yaw in deg).
  const std::vector<double> amplitudes = parse_list(args.option("--amplitude", "1"), "--amplitude");
  if (amplitudes.size() != 1 && amplitudes.size() != 6)
    throw InputError("command line", "--amplitude", "expected one amplitude or six (m, m, m, deg, deg, deg)");
  const double duration = args.has("--duration") ? args.positive("--duration", "simulated time, s") : 0.0;
  const bool json = args.flag("--json");
  const std::string model_path = args.positional("MODEL");
  args.finish();
  if (all == !dof.empty()) throw UsageError("give either --dof NAME or --all");
  auto [model, text] = load_model(model_path, sets);
  std::vector<DecayRequest> requests;
  for (int i = 0; i < body_dofs; ++i) {
    if (!all && i != dof_index(dof)) continue;
    const double amplitude = amplitudes[amplitudes.size() == 6 ? static_cast<size_t>(i) : 0];
    requests.push_back({i, i < 3 ? amplitude : amplitude / rad_to_deg, duration});
  }
  const std::vector<DecayResult> results = run_decays(model, requests);
  if (json) {
    JsonWriter w;
    w.begin_object();
    for (const DecayResult& r : results) {
      w.key(CoupledSystem::coordinate_label(r.request.dof)).begin_object();
      w.key("period").number(r.analysis.period).key("damping_ratio").number(r.analysis.damping_ratio);
      w.key("linear_damping_ratio").number(r.analysis.linear_damping_ratio);
      w.key("quadratic_coefficient").number(r.analysis.quadratic_coefficient);
      w.key("equilibrium").number(r.equilibrium).key("amplitude").number(r.request.amplitude);
      w.key("release_damping_ratio").number(r.analysis.release_damping_ratio);
      write_work(w, r.work);
      write_half_cycles(w, r.half_cycles);
      write_cycles(w, r.analysis);
      if (r.band_passed) {
        const DecayAnalysis& b = r.band_passed->analysis;
        w.key("band_passed").begin_object();
        w.key("band").array({r.band_passed->low, r.band_passed->high});
        w.key("period").number(b.period).key("damping_ratio").number(b.damping_ratio);
        w.key("linear_damping_ratio").number(b.linear_damping_ratio);
        w.key("quadratic_coefficient").number(b.quadratic_coefficient);
        write_cycles(w, b);
        w.end_object();
      } else {
        w.key("band_passed_note").string(r.band_passed_note);
      }
      w.end_object();
    }
    w.end_object();
    std::cout << w.str() << "\n";
    return exit_ok;
  }
  std::ostringstream out;
  out << std::fixed << "free decay of " << (model.name.empty() ? model.file : model.name) << " ("
      << model.simulation.integrator << ", " << step_setting(model.simulation) << ")\n";
  out << "dof      offset     period [s]   damping ratio (log decrement, first " << (results.empty() ? 0 : results[0].analysis.cycles_used)
      << " cycles)   linear + quadratic fit: zeta_1, c_2\n";
  for (const DecayResult& r : results) {
    const bool angle = r.request.dof >= 3;
    out << std::left << std::setw(8) << CoupledSystem::coordinate_label(r.request.dof) << std::right << std::fixed
        << std::setprecision(2) << std::setw(6) << r.request.amplitude * (angle ? rad_to_deg : 1.0) << (angle ? " deg" : " m  ")
        << std::setw(12) << r.analysis.period << std::setprecision(4) << std::setw(14) << r.analysis.damping_ratio
        << std::setw(41) << r.analysis.linear_damping_ratio << ", " << std::scientific << std::setprecision(3)
        << r.analysis.quadratic_coefficient << " per " << (angle ? "rad" : "m") << "\n";
  }
  out << "release cycle (offset to first peak) and band-passed about the released mode (first cycles' frequency):\n"
      << "dof      release ratio   band [Hz]          period [s]   damping ratio   zeta_1, c_2\n";
  for (const DecayResult& r : results) {
    out << std::left << std::setw(8) << CoupledSystem::coordinate_label(r.request.dof) << std::right << std::fixed
        << std::setprecision(4) << std::setw(14) << r.analysis.release_damping_ratio;
    if (!r.band_passed) {
      out << "   none: " << r.band_passed_note << "\n";
      continue;
    }
    const DecayAnalysis& b = r.band_passed->analysis;
    out << "   " << std::setprecision(3) << std::setw(6) << r.band_passed->low << "-" << std::left << std::setw(11)
        << r.band_passed->high << std::right << std::setw(11) << b.period << std::setprecision(4) << std::setw(16)
        << b.damping_ratio << "   " << b.linear_damping_ratio << ", " << std::scientific << std::setprecision(3)
        << b.quadratic_coefficient << "\n";
  }
  out << "work over the record [J] of each damping source (negative: taken out), its share of the total, and the "
         "total:\n"
      << "dof      platform drag         radiation    linear/Rayleigh  lines (share: Morison + axial + seabed)"
         "     total\n";
  for (const DecayResult& r : results) {
    const WorkBudget& b = r.work;
    const double lines = line_work(b);
    const double total = b.platform_drag + b.radiation + b.linear_damping + lines;
    const auto share = [&](double x) { return (total != 0.0 ? 100.0 * x / total : 0.0) + 0.0; };  // + 0: no "-0"
    const auto cell = [&](double x) {
      std::ostringstream c;
      c << std::scientific << std::setprecision(3) << x << " (" << std::fixed << std::setprecision(0) << share(x)
        << " %)";
      return c.str();
    };
    std::ostringstream split;  // the lines' share, by source
    split << std::scientific << std::setprecision(3) << lines << " (" << std::fixed << std::setprecision(0)
          << share(lines) << " %: " << share(b.line_hydrodynamic) << " + " << share(b.line_axial_damping) << " + "
          << share(b.line_seabed) << ")";
    out << std::left << std::setw(8) << CoupledSystem::coordinate_label(r.request.dof) << std::right << std::setw(18)
        << cell(b.platform_drag) << std::setw(18) << cell(b.radiation) << std::setw(18) << cell(b.linear_damping)
        << "  " << std::left << std::setw(32) << split.str() << std::right << std::scientific << std::setprecision(3)
        << std::setw(12) << total + 0.0 << "\n";
  }
  out << "half cycles about the equilibrium: the centre of each three extrema after the release [m or deg], and the "
         "damping ratio of each half cycle [%]:\n";
  for (const DecayResult& r : results) {
    const double unit = r.request.dof >= 3 ? rad_to_deg : 1.0;
    out << std::left << std::setw(8) << CoupledSystem::coordinate_label(r.request.dof) << std::right << "centres "
        << first_values(r.half_cycles.centres, 8, unit, 4) << "\n"
        << std::setw(8) << "" << "ratios  " << first_values(r.half_cycles.damping_ratios, 8, 100.0, 2) << "\n";
  }
  std::cout << out.str();
  return exit_ok;
}

}  // namespace floatdyn::cli
