#include "src/system/simulation.hpp"

#include <chrono>
#include <functional>
#include <cmath>
#include <ctime>
#include <optional>
#include <sstream>
#include <tuple>

#include "src/io/input_error.hpp"
#include "src/system/integrator_factory.hpp"
#include "src/system/interrupt.hpp"
#include "src/system/line_outputs.hpp"
#include "src/system/line_problem.hpp"
#include "src/system/power_outputs.hpp"
#include "src/system/prescribed_motion.hpp"
#include "src/system/run_recorder.hpp"
#include "src/system/model_builder.hpp"
#include "src/system/rayleigh_setup.hpp"
#include "src/system/static_equilibrium.hpp"

namespace floatdyn {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// CPU time (user + system) of the calling thread, s: a run's own, also when runs share the process (rao).
double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// The wall and CPU time of a run from its construction to stop().
struct RunTimer {
  Clock::time_point wall = Clock::now();
  double cpu = thread_cpu_seconds();
  void stop(RunSummary& summary) const {
    summary.wall_time = seconds_since(wall);
    summary.cpu_time = thread_cpu_seconds() - cpu;
  }
};


// Running extremes and mean of a signal over the analysis window.
class SignalStatistics {
 public:
  void add(double x) {
    sum_ += x;
    ++count_;
    min_ = std::min(min_, x);
    max_ = std::max(max_, x);
  }
  SignalSummary summary() const {
    if (count_ == 0) return {};
    return {sum_ / static_cast<double>(count_), (max_ - min_) / 2.0, min_, max_};
  }

 private:
  double sum_ = 0.0;
  long count_ = 0;
  double min_ = INFINITY, max_ = -INFINITY;
};

// One output instant of a run.
struct Frame {
  Vector6 q, v, a;  // platform
  double elevation = 0.0;
  std::vector<LineOutput> lines;
  std::vector<Vector6> forces;  // RunRecorder::force_names(), when recorded
  bool has_power = false;               // the two below were computed (output.power or RunOptions::work_budget)
  PlatformPower platform_power;
  std::vector<LinePower> line_power;    // per dynamic line
  std::optional<StructureOutput> structure;  // with a structure clamped to the platform
};

// The work of each source, W = integral of P dt by the trapezoid rule over the output instants (J).
class WorkIntegral {
 public:
  void add(double t, const PlatformPower& platform, const std::vector<LinePower>& per_line) {
    LinePower lines;  // summed over the dynamic lines
    for (const LinePower& p : per_line) {
      lines.fairlead += p.fairlead;
      lines.hydrodynamic += p.hydrodynamic;
      lines.axial_damping += p.axial_damping;
      lines.seabed += p.seabed;
    }
    if (started_) {
      const double h = 0.5 * (t - t_);
      w_.platform_drag += h * (platform_.drag + platform.drag);
      w_.radiation += h * (platform_.radiation + platform.radiation);
      w_.linear_damping += h * (platform_.linear_damping + platform.linear_damping);
      w_.line_fairlead += h * (lines_.fairlead + lines.fairlead);
      w_.line_hydrodynamic += h * (lines_.hydrodynamic + lines.hydrodynamic);
      w_.line_axial_damping += h * (lines_.axial_damping + lines.axial_damping);
      w_.line_seabed += h * (lines_.seabed + lines.seabed);
    }
    started_ = true;
    t_ = t;
    platform_ = platform;
    lines_ = lines;
  }
  const WorkBudget& budget() const { return w_; }

 private:
  bool started_ = false;
  double t_ = 0.0;
  PlatformPower platform_;
  LinePower lines_;
  WorkBudget w_;
};

// The output loop shared by coupled and prescribed-motion runs: integrate to each output instant, record the
// frame, keep the statistics and, on request, the series.
void integrate_and_record(const SimulationDescription& sim, const RunOptions& options,
                          const std::function<void(double)>& advance_to, RunRecorder& recorder,
                          const std::function<Frame(double)>& frame, RunSummary& summary) {
  std::vector<SignalStatistics> motion(body_dofs);
  std::vector<SignalStatistics> tension(recorder.lines().size());
  for (const RecordedLine& l : recorder.lines()) summary.series.line_names.push_back(l.name);
  WorkIntegral work;
  const auto observe = [&](double t) {
    const Frame f = frame(t);
    if (f.has_power) {
      work.add(t, f.platform_power, f.line_power);
      summary.has_work = true;
      summary.work = work.budget();
    }
    if (f.structure) recorder.record_structure(*f.structure);
    recorder.record(t, f.q, f.v, f.a, f.elevation, f.lines, f.forces, f.platform_power, f.line_power);
    ++summary.output_rows;
    for (size_t i = 0; i < f.lines.size(); ++i) tension[i].add(f.lines[i].fairlead_tension);
    if (t >= summary.analysis_start - 1e-9)
      for (int i = 0; i < body_dofs; ++i) motion[static_cast<size_t>(i)].add(f.q[i]);
    if (!options.keep_series) return;
    RunSeries& s = summary.series;
    s.time.push_back(t);
    s.position.push_back(f.q);
    s.velocity.push_back(f.v);
    s.elevation.push_back(f.elevation);
    s.fairlead_tension.resize(f.lines.size());
    for (size_t i = 0; i < f.lines.size(); ++i) s.fairlead_tension[i].push_back(f.lines[i].fairlead_tension);
  };
  observe(0.0);
  const long outputs = std::lround(sim.duration / sim.output_dt);
  const Clock::time_point integration_start = Clock::now();
  const auto interrupted = [&] {
    summary.interrupted_by = options.stop_on_interrupt ? pending_interrupt() : 0;
    if (summary.interrupted_by == 0 && options.poll_interrupt) summary.interrupted_by = options.poll_interrupt();
    return summary.interrupted_by != 0;
  };
  try {
    for (long k = 1; k <= outputs && !interrupted(); ++k) {
      const double t = static_cast<double>(k) * sim.output_dt;
      advance_to(t);
      observe(t);
      summary.end_time = t;
      if (options.on_progress) options.on_progress({t, sim.duration, seconds_since(integration_start)});
    }
  } catch (const IntegrationError& e) {
    recorder.fail(e.what());
    throw;
  }
  for (int i = 0; i < body_dofs; ++i)
    summary.motions[CoupledSystem::coordinate_label(i)] = motion[static_cast<size_t>(i)].summary();
  for (size_t i = 0; i < tension.size(); ++i) summary.fairlead_tension[recorder.lines()[i].name] = tension[i].summary();
}

// The platform's hydrodynamic force by term and the mooring force, in RunRecorder::force_names() order; the
// dynamic lines' last evaluation (from line_outputs) gives theirs.
std::vector<Vector6> platform_forces(BuiltModel& built, double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                     const Eigen::VectorXd& a) {
  const BodyMotion<double> m = BodyMotion<double>::from_coordinates(q.head<6>(), v.head<6>(), a.head<6>());
  const MemberLoads::Components c = built.hydrodynamics->components(t, m);
  Vector6 mooring = built.mooring ? built.mooring->generalized_force(t, m) : Vector6::Zero();
  const LineAssembly& lines = built.system->lines();
  for (int k = 0; k < lines.count(); ++k) {
    const Vector3 r = built.system->fairlead_motion(k, q, v, a).position;
    mooring += m.generalized_force(r, lines.evaluation(k).fairlead_force);
  }
  return {c.buoyancy, c.froude_krylov, c.added_mass, c.drag, mooring};
}

RunSummary start_summary(const SimulationDescription& sim) {
  RunSummary summary;
  summary.integrator = sim.integrator;
  summary.duration = sim.duration;
  summary.analysis_start = sim.duration / 2.0;
  return summary;
}

// The platform's prescribed offset as a point motion of its reference point.
PrescribedMotion platform_motion(const PrescribedMotionDescription& p, const Vector3& at) {
  if (p.type == "harmonic") return PrescribedMotion::harmonic(at, p.amplitude, p.period, p.phase, p.ramp_time);
  std::vector<Vector3> positions;
  for (const Vector3& offset : p.offsets) positions.push_back(at + offset);
  return PrescribedMotion::table(p.times, positions);
}

// The model's dynamic lines, each fairlead following the platform's prescribed translation.
std::vector<DrivenLine> driven_lines(const ModelDescription& model) {
  std::vector<DrivenLine> driven;
  for (AttachedLine& l : build_dynamic_lines(model))
    driven.push_back({l.line.name, std::move(l.line.line), platform_motion(model.simulation.prescribed, l.fairlead),
                      std::move(l.line.beam)});
  return driven;
}

// Dynamic lines whose fairleads follow the platform's prescribed translation (the prescribed-motion mode).
// The platform part of a prescribed-motion frame: its translation and the wave elevation at the origin.
Frame prescribed_frame(const PrescribedMotion& platform, const SeaState& sea, double t) {
  Frame f;
  const PointMotion<double> p = platform.at(t);
  f.q << p.position, Vector3::Zero();
  f.v << p.velocity, Vector3::Zero();
  f.a << p.acceleration, Vector3::Zero();
  f.elevation = sea.elevation(0.0, 0.0, t);
  return f;
}

// Quasi-static lines under a prescribed platform translation: each output instant is the lines' catenary
// equilibrium with the fairleads where the motion puts them (no state, nothing to integrate).
RunSummary run_prescribed_quasi_static(const ModelDescription& model, const RunOptions& options) {
  const RunTimer timer;
  const SimulationDescription& sim = model.simulation;
  RunSummary summary = start_summary(sim);
  BuiltModel built = build_model(model, SeaCondition::as_described);
  std::vector<RecordedLine> recorded;
  for (const MooredLine& l : built.mooring->lines()) recorded.push_back({l.line.name(), nullptr});
  RunRecorder recorder(options.output_path, options, model, recorded);
  const PrescribedMotion platform = platform_motion(sim.prescribed, Vector3::Zero());
  const auto frame = [&](double t) {
    Frame f = prescribed_frame(platform, *built.sea, t);
    const Eigen::VectorXd q = f.q, zero = Eigen::VectorXd::Zero(6);
    f.lines = line_outputs(built, t, q, zero, zero, false);
    return f;
  };
  integrate_and_record(sim, options, [](double) {}, recorder, frame, summary);
  timer.stop(summary);
  recorder.finish(summary);
  return summary;
}

RunSummary run_prescribed(const ModelDescription& model, const RunOptions& options) {
  if (model.mooring.model != "dynamic") return run_prescribed_quasi_static(model, options);
  const RunTimer timer;
  const SimulationDescription& sim = model.simulation;
  RunSummary summary = start_summary(sim);
  // As a coupled run: the lines start from their static equilibrium in still water, then the sea is described.
  // No platform is modelled: only the seas are built (a beam line has no CoupledSystem yet).
  const std::shared_ptr<const SeaState> still_sea = build_sea(model, SeaCondition::still_water);
  LineProblem still_problem(driven_lines(model), *still_sea);
  const Eigen::VectorXd q0 = still_problem.solve_static().q;
  const std::shared_ptr<const SeaState> sea = build_sea(model, SeaCondition::as_described);
  LineProblem problem(driven_lines(model), *sea);
  problem.copy_contacts_from(still_problem);
  std::unique_ptr<TimeIntegrator> integrator =
      make_integrator(sim, problem, std::vector<bool>(static_cast<size_t>(problem.size()), false));
  integrator->initialise(0.0, q0, Eigen::VectorXd::Zero(q0.size()));

  std::vector<RecordedLine> recorded;
  for (int k = 0; k < problem.lines(); ++k)
    recorded.push_back({problem.line_name(k), &problem.line(k), problem.assembly().beam(k) != nullptr,
                        clamped_anchor(problem.assembly(), k), clamped_fairlead(problem.assembly(), k)});
  RunRecorder recorder(options.output_path, options, model, recorded);
  const PrescribedMotion platform = platform_motion(sim.prescribed, Vector3::Zero());
  const auto frame = [&](double t) {
    Frame f = prescribed_frame(platform, *sea, t);
    problem.evaluate_outputs(t, integrator->q(), integrator->v(), integrator->a());
    std::vector<Vector3> fairleads;
    for (int k = 0; k < problem.lines(); ++k) fairleads.push_back(problem.fairlead(k).at(t).position);
    f.lines = dynamic_line_outputs(problem.assembly(), integrator->q(), fairleads, recorder.wants_line_details());
    return f;
  };
  integrate_and_record(sim, options, [&](double t) { integrator->advance_to(t); }, recorder, frame, summary);
  summary.statistics = integrator->statistics();
  timer.stop(summary);
  recorder.finish(summary);
  return summary;
}

// The reader bounds the run's steps and rows; decay and RAO runs set their own durations, so the bounds are
// checked again here (before any count is converted to an integer).
void check_run_length(const ModelDescription& model) {
  const SimulationDescription& s = model.simulation;
  const bool fixed_step = s.integrator == "newmark" || s.integrator == "hht";
  if ((fixed_step && !(s.duration / s.dt <= max_time_steps)) || !(s.duration / s.output_dt <= max_output_rows)) {
    std::ostringstream out;
    out << "expected a run of at most 1e9 time steps and 1e8 output rows, got duration " << s.duration << " s with dt "
        << s.dt << " s and output_dt " << s.output_dt << " s";
    throw InputError(model.source_of("simulation.duration"), "simulation.duration", out.str());
  }
}

}  // namespace

RunSummary run_simulation(const ModelDescription& model, const RunOptions& options) {
  const SimulationDescription& sim = model.simulation;
  check_run_length(model);
  if (sim.prescribed.type != "none") return run_prescribed(model, options);
  const RunTimer timer;
  RunSummary summary = start_summary(sim);

  BuiltModel still = build_model(model, SeaCondition::still_water);
  Eigen::VectorXd q0 = still.system->initial_state(Vector6::Zero());
  if (sim.start_from_equilibrium) q0 = still.system->solve_equilibrium(Vector6::Zero());
  const Eigen::VectorXd equilibrium = q0;
  q0.head<6>() += sim.initial_offset;
  // A platform released from an offset (free decay) starts with its dynamic lines settled to the offset
  // fairleads, as a tank model held at its offset; otherwise the first elements would carry the whole offset.
  // A structure clamped to the platform is settled (or, without statics, moved rigidly) to the offset the same way.
  // With stick-slip seabed friction the lines settle from the still-water equilibrium with the lying chain held
  // by friction (its bristles loaded by the offset, carried in v0), so the release starts from rest.
  const bool settled_parts = still.system->lines().count() > 0 || still.system->structure().present();
  Eigen::VectorXd v0 = Eigen::VectorXd::Zero(q0.size());
  if (sim.start_from_equilibrium && !sim.initial_offset.isZero() && settled_parts) {
    if (still.system->lines().has_bristles())
      std::tie(q0, v0) = still.system->solve_lines_equilibrium_held_by_friction(equilibrium, q0.head<6>());
    else
      q0 = still.system->solve_lines_equilibrium(q0.head<6>());
  }
  if (!sim.start_from_equilibrium) still.system->structure().place_rigidly(q0.head<6>(), q0);
  v0.head<6>() = sim.initial_velocity;
  summary.start_position = q0.head<6>();

  const ModelDescription damped = with_rayleigh_damping(model, equilibrium);
  BuiltModel built = build_model(damped, SeaCondition::as_described);
  built.system->lines().copy_contacts_from(still.system->lines());
  std::unique_ptr<TimeIntegrator> integrator = make_integrator(sim, *built.system, built.system->angle_coordinates());
  integrator->initialise(0.0, q0, v0);

  std::vector<RecordedLine> recorded;
  if (built.mooring)
    for (const MooredLine& l : built.mooring->lines()) recorded.push_back({l.line.name(), nullptr});
  const LineAssembly& dynamic = built.system->lines();
  for (int k = 0; k < dynamic.count(); ++k)
    recorded.push_back({dynamic.name(k), &dynamic.line(k), dynamic.beam(k) != nullptr, clamped_anchor(dynamic, k),
                        clamped_fairlead(dynamic, k)});
  std::vector<std::string> structure_nodes, structure_elements;  // elements named "<node a>-<node b>"
  if (const StructureAssembly& s = built.system->structure(); s.present()) {
    for (int i = 0; i < s.structure().nodes(); ++i) structure_nodes.push_back(s.node_name(i));
    for (int e = 0; e < s.structure().elements(); ++e)
      structure_elements.push_back(s.node_name(s.structure().element_spec(e).node_a) + "-" +
                                   s.node_name(s.structure().element_spec(e).node_b));
  }
  RunRecorder recorder(options.output_path, options, model, recorded, structure_nodes, structure_elements);
  const auto frame = [&](double t) {
    Frame f;
    const Eigen::VectorXd &q = integrator->q(), &v = integrator->v(), &a = integrator->a();
    if (built.system->structure().present()) f.structure = structure_output(*built.system, t, q, v, a);
    f.q = q.head<6>();
    f.v = v.head<6>();
    f.a = a.head<6>();
    f.elevation = built.sea->elevation(0.0, 0.0, t);
    const bool power = recorder.wants_power() || options.work_budget;
    f.lines = line_outputs(built, t, q, v, a, recorder.wants_line_details(),
                           power ? LineRefresh::whole : LineRefresh::end_forces);
    if (recorder.wants_forces()) f.forces = platform_forces(built, t, q, v, a);
    if (power) {  // after line_outputs, which refreshed the lines whole at t
      f.has_power = true;
      f.platform_power = platform_power(built, damped, t, q, v, a);
      f.line_power = dynamic_line_powers(built, q, v, a);
    }
    return f;
  };
  integrate_and_record(sim, options, [&](double t) { integrator->advance_to(t); }, recorder, frame, summary);
  summary.statistics = integrator->statistics();
  timer.stop(summary);
  recorder.finish(summary);
  return summary;
}

}  // namespace floatdyn
