#include "src/system/simulation.hpp"

#include <chrono>
#include <cmath>
#include <ctime>

#include "floatdyn_version.hpp"
#include "src/io/result_file.hpp"
#include "src/system/integrator_factory.hpp"
#include "src/system/line_outputs.hpp"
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
  RunRecorder(BuiltModel& model, const std::string& path, const RunOptions& options,
              const ModelDescription& description)
      : model_(model), simulation_(description.simulation), names_(line_names(model)) {
    if (path.empty()) return;
    file_ = std::make_unique<ResultFile>(path);
    file_->set_root_attribute("floatdyn_version", version_string);
    file_->set_root_attribute("command_line", options.command_line);
    file_->set_root_attribute("model", options.model_text);
    file_->set_root_attribute("model_file", description.file);
    file_->set_root_attribute("model_name", description.name);
    file_->set_root_attribute("created", utc_now());
    file_->set_root_attribute("integrator", description.simulation.integrator);
    file_->set_root_attribute("mooring_model", description.mooring.model);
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
    const LineAssembly& dynamic = model.system->lines();
    const size_t quasi_static = names_.size() - static_cast<size_t>(dynamic.count());
    for (size_t i = 0; i < names_.size(); ++i) {
      const std::string base = "mooring/" + names_[i] + "/";
      LineColumns c;
      c.fairlead = file_->declare({base + "fairlead_tension", 1, "N", "line tension at the fairlead"});
      c.anchor = file_->declare({base + "anchor_tension", 1, "N", "line tension at the anchor"});
      c.seabed = file_->declare({base + "seabed_length", 1, "m", "unstretched length resting on the seabed"});
      if (i >= quasi_static) {
        const DynamicLine& line = dynamic.line(static_cast<int>(i - quasi_static));
        c.contacts = file_->declare({base + "nodes_in_contact", 1, "-", "nodes touching or held on the seabed"});
        if (simulation_.line_tensions)
          c.tensions = file_->declare({base + "element_tension", line.elements(), "N",
                                       "tension of each element, anchor to fairlead"});
        if (simulation_.line_nodes_every > 0) {
          c.nodes_width = 3 * line.nodes();
          c.nodes = file_->declare({base + "node_positions", c.nodes_width, "m",
                                    "x, y, z of each node, anchor to fairlead, every " +
                                        std::to_string(simulation_.line_nodes_every) + "-th output (others NaN)"});
        }
      }
      columns_.push_back(c);
    }
    file_->start();
  }

  double elevation(double t) const { return model_.sea->elevation(0.0, 0.0, t); }

  // Records one output instant; returns the fairlead tensions for the summary.
  std::vector<double> record(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& a) {
    const bool details = file_ && (simulation_.line_tensions || simulation_.line_nodes_every > 0);
    const std::vector<LineOutput> lines = line_outputs(model_, t, q, v, a, details);
    std::vector<double> tensions;
    for (const LineOutput& l : lines) tensions.push_back(l.fairlead_tension);
    if (!file_) return tensions;
    const double eta = elevation(t);
    file_->append(time_, &t);
    file_->append(position_, q.data());
    file_->append(velocity_, v.data());
    file_->append(acceleration_, a.data());
    file_->append(elevation_, &eta);
    const bool nodes_now = simulation_.line_nodes_every > 0 && rows_ % simulation_.line_nodes_every == 0;
    for (size_t i = 0; i < lines.size(); ++i) {
      const LineColumns& c = columns_[i];
      const double contacts = lines[i].nodes_in_contact;
      file_->append(c.fairlead, &lines[i].fairlead_tension);
      file_->append(c.anchor, &lines[i].anchor_tension);
      file_->append(c.seabed, &lines[i].seabed_length);
      if (c.contacts >= 0) file_->append(c.contacts, &contacts);
      if (c.tensions >= 0) file_->append(c.tensions, lines[i].element_tension.data());
      if (c.nodes >= 0) {
        std::vector<double> row(static_cast<size_t>(c.nodes_width), std::nan(""));
        if (nodes_now)
          for (size_t n = 0; n < lines[i].nodes.size(); ++n)
            for (int d = 0; d < 3; ++d) row[3 * n + static_cast<size_t>(d)] = lines[i].nodes[n][d];
        file_->append(c.nodes, row.data());
      }
    }
    file_->end_row();
    ++rows_;
    return tensions;
  }

  const std::vector<std::string>& names() const { return names_; }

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
  struct LineColumns {
    int fairlead = -1, anchor = -1, seabed = -1, contacts = -1, tensions = -1, nodes = -1;
    int nodes_width = 0;
  };
  BuiltModel& model_;
  const SimulationDescription& simulation_;
  std::vector<std::string> names_;
  std::unique_ptr<ResultFile> file_;
  int time_ = -1, position_ = -1, velocity_ = -1, acceleration_ = -1, elevation_ = -1;
  std::vector<LineColumns> columns_;
  long rows_ = 0;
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

  BuiltModel still = build_model(model, SeaCondition::still_water);
  Eigen::VectorXd q0 = still.system->initial_state(Vector6::Zero());
  if (sim.start_from_equilibrium) q0 = still.system->solve_equilibrium(Vector6::Zero());
  const Eigen::VectorXd equilibrium = q0;
  q0.head<6>() += sim.initial_offset;
  Eigen::VectorXd v0 = Eigen::VectorXd::Zero(q0.size());
  v0.head<6>() = sim.initial_velocity;
  summary.start_position = q0.head<6>();

  BuiltModel built = build_model(with_rayleigh_damping(model, equilibrium), SeaCondition::as_described);
  built.system->lines().copy_contacts_from(still.system->lines());
  std::unique_ptr<TimeIntegrator> integrator = make_integrator(sim, *built.system, built.system->angle_coordinates());
  integrator->initialise(0.0, q0, v0);

  RunRecorder recorder(built, options.output_path, options, model);
  std::vector<SignalStatistics> motion(body_dofs);
  std::vector<SignalStatistics> tension(recorder.names().size());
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
  summary.series.line_names = recorder.names();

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
  for (size_t i = 0; i < tension.size(); ++i) summary.fairlead_tension[recorder.names()[i]] = tension[i].summary();
  summary.statistics = integrator->statistics();
  summary.wall_time = seconds_since(start);
  recorder.finish(summary);
  return summary;
}

}  // namespace floatdyn
