#include "src/system/simulation.hpp"

#include <chrono>
#include <cmath>
#include <ctime>

#include "floatdyn_version.hpp"
#include "src/io/result_file.hpp"
#include "src/system/integrator_factory.hpp"
#include "src/system/model_builder.hpp"
#include "src/system/rayleigh_setup.hpp"
#include "src/system/static_equilibrium.hpp"

namespace floatdyn {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  return buffer;
}

// The result file's layout and one row of it.
class RunRecorder {
 public:
  RunRecorder(const BuiltModel& model, const std::string& path, const RunOptions& options,
              const ModelDescription& description)
      : model_(model) {
    if (path.empty()) return;
    file_ = std::make_unique<ResultFile>(path);
    file_->set_root_attribute("floatdyn_version", version_string);
    file_->set_root_attribute("command_line", options.command_line);
    file_->set_root_attribute("model", options.model_text);
    file_->set_root_attribute("model_file", description.file);
    file_->set_root_attribute("model_name", description.name);
    file_->set_root_attribute("created", utc_now());
    file_->set_root_attribute("integrator", description.simulation.integrator);
    file_->set_root_attribute("coordinates", "surge, sway, heave (m), roll, pitch, yaw (rad): Tait-Bryan angles, "
                                             "R = Rz(yaw) Ry(pitch) Rx(roll), of the platform reference point");
    time_ = file_->declare({"time", 1, "s", "simulated time"});
    position_ = file_->declare({"platform/position", 6, "m, m, m, rad, rad, rad",
                                "surge, sway, heave, roll, pitch, yaw"});
    velocity_ = file_->declare({"platform/velocity", 6, "m/s, m/s, m/s, rad/s, rad/s, rad/s",
                                "time derivatives of platform/position"});
    acceleration_ = file_->declare({"platform/acceleration", 6, "m/s^2, m/s^2, m/s^2, rad/s^2, rad/s^2, rad/s^2",
                                    "second time derivatives of platform/position"});
    elevation_ = file_->declare({"waves/elevation", 1, "m", "incident wave elevation at the origin (x = y = 0)"});
    if (model.mooring) {
      for (const MooredLine& l : model.mooring->lines()) {
        const std::string base = "mooring/" + l.line.name() + "/";
        fairlead_.push_back(file_->declare({base + "fairlead_tension", 1, "N", "line tension at the fairlead"}));
        anchor_.push_back(file_->declare({base + "anchor_tension", 1, "N", "line tension at the anchor"}));
      }
    }
    file_->start();
  }

  double elevation(double t) const { return model_.sea->elevation(0.0, 0.0, t); }

  // Records one output instant; returns the fairlead tensions for the summary.
  std::vector<double> record(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                             const Eigen::VectorXd& a) {
    std::vector<double> tensions;
    const Vector6 zero = Vector6::Zero();
    const BodyMotion<double> motion = BodyMotion<double>::from_coordinates(q.head<6>(), zero, zero);
    std::vector<CatenarySolution> states;
    if (model_.mooring) states = model_.mooring->line_states(motion);
    for (const CatenarySolution& s : states) tensions.push_back(std::hypot(s.fairlead_h, s.fairlead_v));
    if (!file_) return tensions;
    const double eta = model_.sea->elevation(0.0, 0.0, t);
    file_->append(time_, &t);
    file_->append(position_, q.data());
    file_->append(velocity_, v.data());
    file_->append(acceleration_, a.data());
    file_->append(elevation_, &eta);
    for (size_t i = 0; i < states.size(); ++i) {
      const double anchor = std::hypot(states[i].anchor_h, states[i].anchor_v);
      file_->append(fairlead_[i], &tensions[i]);
      file_->append(anchor_[i], &anchor);
    }
    file_->end_row();
    return tensions;
  }

  void finish(const RunSummary& summary) {
    if (!file_) return;
    const SolverStatistics& s = summary.statistics;
    file_->finish({{"solver/steps", double(s.steps)},
                   {"solver/residual_evaluations", double(s.residual_evaluations)},
                   {"solver/jacobian_evaluations", double(s.jacobian_evaluations)},
                   {"solver/linear_solves", double(s.linear_solves)},
                   {"solver/factorizations", double(s.factorizations)},
                   {"solver/newton_iterations", double(s.newton_iterations)},
                   {"solver/newton_failures", double(s.newton_failures)},
                   {"solver/error_test_failures", double(s.error_test_failures)},
                   {"solver/integrator_wall_time", s.wall_time},
                   {"solver/run_wall_time", summary.wall_time}},
                  {{"solver/integrator", summary.integrator}});
  }

  void fail(const std::string& reason) {
    if (file_) file_->fail(reason);
  }

 private:
  const BuiltModel& model_;
  std::unique_ptr<ResultFile> file_;
  int time_ = -1, position_ = -1, velocity_ = -1, acceleration_ = -1, elevation_ = -1;
  std::vector<int> fairlead_, anchor_;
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

}  // namespace

RunSummary run_simulation(const ModelDescription& model, const RunOptions& options) {
  const Clock::time_point start = Clock::now();
  const SimulationDescription& sim = model.simulation;
  RunSummary summary;
  summary.integrator = sim.integrator;
  summary.duration = sim.duration;
  summary.analysis_start = sim.duration / 2.0;

  Eigen::VectorXd q0 = Eigen::VectorXd::Zero(body_dofs);
  if (sim.start_from_equilibrium) {
    BuiltModel still = build_model(model, SeaCondition::still_water);
    q0 = solve_static_equilibrium(*still.system, q0).q;
  }
  q0 += sim.initial_offset;
  const Eigen::VectorXd v0 = sim.initial_velocity;
  summary.start_position = q0;

  BuiltModel built = build_model(with_rayleigh_damping(model, q0.head<6>() - sim.initial_offset),
                                 SeaCondition::as_described);
  std::unique_ptr<TimeIntegrator> integrator = make_integrator(sim, *built.system, built.system->angle_coordinates());
  integrator->initialise(0.0, q0, v0);

  RunRecorder recorder(built, options.output_path, options, model);
  std::vector<SignalStatistics> motion(body_dofs);
  std::vector<SignalStatistics> tension(built.mooring ? built.mooring->lines().size() : 0);
  const auto observe = [&](double t) {
    const std::vector<double> tensions = recorder.record(t, integrator->q(), integrator->v(), integrator->a());
    ++summary.output_rows;
    for (size_t i = 0; i < tensions.size(); ++i) tension[i].add(tensions[i]);
    if (t >= summary.analysis_start - 1e-9)
      for (int i = 0; i < body_dofs; ++i) motion[static_cast<size_t>(i)].add(integrator->q()[i]);
    if (!options.keep_series) return;
    RunSeries& s = summary.series;
    s.time.push_back(t);
    s.position.push_back(integrator->q().head<6>());
    s.elevation.push_back(recorder.elevation(t));
    s.fairlead_tension.resize(tensions.size());
    for (size_t i = 0; i < tensions.size(); ++i) s.fairlead_tension[i].push_back(tensions[i]);
  };
  if (built.mooring)
    for (const MooredLine& l : built.mooring->lines()) summary.series.line_names.push_back(l.line.name());

  observe(0.0);
  const long outputs = std::lround(sim.duration / sim.output_dt);
  const Clock::time_point integration_start = Clock::now();
  try {
    for (long k = 1; k <= outputs; ++k) {
      const double t = static_cast<double>(k) * sim.output_dt;
      integrator->advance_to(t);
      observe(t);
      if (options.on_progress) options.on_progress({t, sim.duration, seconds_since(integration_start)});
    }
  } catch (const IntegrationError& e) {
    recorder.fail(e.what());
    throw;
  }

  for (int i = 0; i < body_dofs; ++i)
    summary.motions[CoupledSystem::coordinate_label(i)] = motion[static_cast<size_t>(i)].summary();
  if (built.mooring)
    for (size_t i = 0; i < tension.size(); ++i)
      summary.fairlead_tension[built.mooring->lines()[i].line.name()] = tension[i].summary();
  summary.statistics = integrator->statistics();
  summary.wall_time = seconds_since(start);
  recorder.finish(summary);
  return summary;
}

}  // namespace floatdyn
