#include "src/system/rao_study.hpp"

#include <cmath>
#include <numbers>

#include "src/analysis/harmonic_fit.hpp"
#include "src/system/coupled_system.hpp"
#include "src/system/parallel.hpp"
#include "src/system/simulation.hpp"

namespace floatdyn {

namespace {

double wrapped(double phase) { return std::remainder(phase, 2.0 * std::numbers::pi); }

// The model in a regular wave of period T, with duration and output grid fitting whole periods.
ModelDescription regular_wave_case(const ModelDescription& model, double period, const RaoSettings& s) {
  ModelDescription m = model;
  WaveDescription& w = m.environment.waves;
  w.type = "regular";
  w.height = s.height;
  w.period = period;
  w.heading = s.heading;
  w.phase = 0.0;
  w.ramp_time = s.ramp_periods * period;
  SimulationDescription& sim = m.simulation;
  sim.start_from_equilibrium = true;
  sim.initial_offset = Vector6::Zero();
  sim.initial_velocity = Vector6::Zero();
  sim.output_dt = sim.dt * std::max(1.0, std::round(period / s.samples_per_period / sim.dt));
  const double total = (s.ramp_periods + s.transient_periods + s.fit_periods) * period;
  sim.duration = sim.output_dt * std::ceil(total / sim.output_dt);
  return m;
}

}  // namespace

RaoTable run_raos(const ModelDescription& model, const std::vector<double>& periods, const RaoSettings& s) {
  RaoTable table;
  for (int i = 0; i < body_dofs; ++i) {
    table.responses.push_back(CoupledSystem::coordinate_label(i));
    table.units.push_back(i < 3 ? "m/m" : "rad/m");
  }
  for (const MooringLineDescription& l : model.mooring.lines) {
    table.responses.push_back(l.name + "_tension");
    table.units.push_back("N/m");
  }
  table.points.resize(periods.size());
  parallel_for(static_cast<int>(periods.size()), s.threads, [&](int k) {
    const double period = periods[static_cast<size_t>(k)];
    const ModelDescription m = regular_wave_case(model, period, s);
    RunOptions options;
    options.keep_series = true;
    const RunSummary run = run_simulation(m, options);
    const double omega = 2.0 * std::numbers::pi / period;
    const double t_start = m.simulation.duration - s.fit_periods * period - 1e-9;
    const double wave_amplitude = s.height / 2.0;
    const HarmonicFit wave = fit_harmonics(run.series.time, run.series.elevation, omega, t_start, 1);
    RaoPoint& p = table.points[static_cast<size_t>(k)];
    p.period = period;
    const auto add = [&](const std::vector<double>& x) {
      const HarmonicFit f = fit_harmonics(run.series.time, x, omega, t_start, 2);
      p.amplitude.push_back(f.amplitudes[0] / wave_amplitude);
      p.phase.push_back(wrapped(f.phases[0] - wave.phases[0]));
      p.mean.push_back(f.mean);
      p.second_harmonic.push_back(f.amplitudes[1] / wave_amplitude);
    };
    for (int i = 0; i < body_dofs; ++i) {
      std::vector<double> x;
      for (const Vector6& q : run.series.position) x.push_back(q[i]);
      add(x);
    }
    for (const std::vector<double>& tension : run.series.fairlead_tension) add(tension);
  });
  return table;
}

}  // namespace floatdyn
