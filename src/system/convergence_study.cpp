#include "src/system/convergence_study.hpp"

#include <cmath>
#include <cstdlib>

#include "src/io/input_error.hpp"
#include "src/system/coupled_system.hpp"
#include "src/system/simulation.hpp"

namespace floatdyn {

namespace {

bool is_fixed_step(const std::string& integrator) { return integrator == "newmark" || integrator == "hht"; }

// The signals compared: six platform coordinates, then each line's fairlead tension.
std::vector<std::vector<double>> signals_of(const RunSeries& s) {
  std::vector<std::vector<double>> out(body_dofs);
  for (const Vector6& q : s.position)
    for (int i = 0; i < body_dofs; ++i) out[static_cast<size_t>(i)].push_back(q[i]);
  for (const std::vector<double>& tension : s.fairlead_tension) out.push_back(tension);
  return out;
}

double amplitude_of(const std::vector<double>& x) {
  if (x.empty()) return 0.0;
  const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
  return (*hi - *lo) / 2.0;
}

struct TimedRun {
  RunSeries series;
  SolverStatistics statistics;
  double wall_time;
  double cpu_time;
};

TimedRun run(const ModelDescription& model, const StudySetting& setting) {
  RunOptions options;
  options.keep_series = true;
  const RunSummary summary = run_simulation(with_setting(model, setting), options);
  return {summary.series, summary.statistics, summary.wall_time, summary.cpu_time};
}

}  // namespace

StudySetting parse_setting(const std::string& text) {
  const size_t colon = text.find(':');
  char* end = nullptr;
  const std::string value = colon == std::string::npos ? "" : text.substr(colon + 1);
  const double x = std::strtod(value.c_str(), &end);
  if (colon == std::string::npos || value.empty() || *end != '\0' || !(x > 0.0))
    throw InputError("command line", "--reference",
                     "expected integrator:value such as ida:1e-11 or newmark:0.005, got \"" + text + "\"");
  return {text.substr(0, colon), x};
}

ModelDescription with_setting(const ModelDescription& model, const StudySetting& setting) {
  ModelDescription m = model;
  SimulationDescription& s = m.simulation;
  s.integrator = setting.integrator;
  if (is_fixed_step(setting.integrator)) {
    const double n = std::round(s.output_dt / setting.value);
    if (n < 1.0 || std::abs(s.output_dt - n * setting.value) > 1e-9 * s.output_dt)
      throw InputError(model.source_of("simulation.output_dt"), "simulation.output_dt",
                       "expected a multiple of every step of the study (" + setting.integrator + " dt " +
                           std::to_string(setting.value) + " s does not divide " + std::to_string(s.output_dt) + " s)");
    s.dt = setting.value;
  } else if (setting.integrator == "ida") {
    s.ida.rtol = setting.value;
  } else if (setting.integrator == "cvode") {
    s.cvode.rtol = setting.value;
  } else if (setting.integrator == "esdirk") {
    s.esdirk.rtol = setting.value;
  } else {
    throw InputError("command line", "--integrators",
                     "expected newmark, hht, ida, cvode or esdirk, got \"" + setting.integrator + "\"");
  }
  return m;
}

ConvergenceStudy run_convergence_study(const ModelDescription& model, const std::vector<StudySetting>& settings,
                                       const StudySetting& reference) {
  for (const StudySetting& s : settings) (void)with_setting(model, s);  // every setting checked before any run
  ConvergenceStudy study;
  study.reference = reference;
  const TimedRun ref = run(model, reference);
  study.reference_statistics = ref.statistics;
  study.reference_wall_time = ref.wall_time;
  study.reference_cpu_time = ref.cpu_time;
  const std::vector<std::vector<double>> x_ref = signals_of(ref.series);
  for (int i = 0; i < body_dofs; ++i) study.signals.push_back(CoupledSystem::coordinate_label(i));
  for (const std::string& line : ref.series.line_names) study.signals.push_back(line + "_tension");
  for (const std::vector<double>& x : x_ref) study.reference_amplitude.push_back(amplitude_of(x));

  for (const StudySetting& setting : settings) {
    const TimedRun r = run(model, setting);
    const std::vector<std::vector<double>> x = signals_of(r.series);
    StudyRun out;
    out.setting = setting;
    out.statistics = r.statistics;
    out.wall_time = r.wall_time;
    out.cpu_time = r.cpu_time;
    for (size_t k = 0; k < x_ref.size(); ++k) {
      double e_max = 0.0, e_sq = 0.0;
      for (size_t i = 0; i < x_ref[k].size(); ++i) {
        const double e = std::abs(x[k][i] - x_ref[k][i]);
        e_max = std::max(e_max, e);
        e_sq += e * e;
      }
      const double a = study.reference_amplitude[k];
      out.error_max.push_back(e_max);
      out.error_rms.push_back(std::sqrt(e_sq / static_cast<double>(std::max<size_t>(1, x_ref[k].size()))));
      out.relative_error_max.push_back(a > 0.0 ? e_max / a : 0.0);
      const bool moving = a > 1e-9;
      if (k < static_cast<size_t>(body_dofs) && moving) out.motion_error = std::max(out.motion_error, e_max / a);
      if (k >= static_cast<size_t>(body_dofs) && moving) out.tension_error = std::max(out.tension_error, e_max / a);
    }
    study.runs.push_back(std::move(out));
  }
  return study;
}

}  // namespace floatdyn
