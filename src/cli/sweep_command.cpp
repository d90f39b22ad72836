// floatdyn sweep SWEEP.yaml -o DIR [--jobs N] [--resume] [--case K] [--slurm]: every case of a sweep file
// (src/io/sweep_file.hpp) is a `floatdyn run` of the base model with the case's --set assignments, written to
// DIR/case-NNNN.h5 (src/system/sweep_case.hpp); DIR/summary.h5 holds per case the settings, status, wall and CPU
// time and the statistics of the chosen channels (src/system/sweep_statistics.hpp). Locally N case processes run
// at once (default: every core); under mpirun the ranks share the cases (src/system/mpi_sweep.hpp). Every case
// is read as a model before anything is written, so a bad key or value is one error naming the sweep file.
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>
#include <thread>

#include "floatdyn_version.hpp"
#include "src/cli/command_support.hpp"
#include "src/io/input_error.hpp"
#include "src/io/sweep_file.hpp"
#include "src/io/table_file.hpp"
#include "src/system/interrupt.hpp"
#include "src/system/mpi_sweep.hpp"
#include "src/system/sweep_runner.hpp"
#include "src/system/sweep_statistics.hpp"

namespace floatdyn::cli {

namespace {

namespace fs = std::filesystem;

struct SweepOptions {
  std::string sweep_path;
  std::string directory;
  int jobs = 0;
  bool resume = false;
  int single_case = -1;  // --case K
  bool slurm = false;
};

std::string joined(const std::vector<std::string>& items, const std::string& separator) {
  std::string out;
  for (const std::string& s : items) out += (out.empty() ? "" : separator) + s;
  return out;
}

// The --set texts of case i: the common settings, then its own.
std::vector<std::string> case_assignments(const SweepDescription& sweep, size_t i) {
  std::vector<std::string> out;
  for (const SweepSetting& s : sweep.common) out.push_back(s.assignment());
  for (const SweepSetting& s : sweep.cases[i]) out.push_back(s.assignment());
  return out;
}

// An error in a --set of the sweep, renamed after the sweep file's key it came from.
[[noreturn]] void rethrow_in_sweep(const InputError& e, const SweepDescription& sweep, size_t i) {
  std::vector<SweepSetting> all = sweep.common;
  all.insert(all.end(), sweep.cases[i].begin(), sweep.cases[i].end());
  for (const SweepSetting& s : all)
    if (e.file().rfind("--set " + s.key + "=", 0) == 0)
      throw InputError(sweep.file, s.where, "case " + std::to_string(i) + ": " + e.what());
  throw e;
}

// Reads every case as a model (nothing is written before all are good); the line names of the first case. The
// models' notes are kept once (those of the first case), not once per case.
std::vector<std::string> check_cases(const SweepDescription& sweep) {
  std::vector<std::string> lines;
  std::vector<std::string> notes;
  for (size_t i = 0; i < sweep.cases.size(); ++i) {
    try {
      const auto [model, text] = load_model(sweep.model, case_assignments(sweep, i));
      if (i == 0)
        for (const MooringLineDescription& l : model.mooring.lines) lines.push_back(l.name);
    } catch (const InputError& e) {
      rethrow_in_sweep(e, sweep, i);
    }
    if (i == 0) notes = pending_notes();
  }
  pending_notes() = notes;
  return lines;
}

std::vector<std::string> chosen_channels(const SweepDescription& sweep, const std::vector<std::string>& lines) {
  if (sweep.statistics.channels.empty()) return default_channels(lines);
  const std::vector<std::string> known = available_channels(lines);
  for (size_t i = 0; i < sweep.statistics.channels.size(); ++i) {
    const std::string& c = sweep.statistics.channels[i];
    if (std::find(known.begin(), known.end(), c) == known.end())
      throw InputError(sweep.file, "statistics.channels[" + std::to_string(i) + "]",
                       "expected one of " + joined(known, ", ") + ", got \"" + c + "\"");
  }
  return sweep.statistics.channels;
}

// -o DIR: a folder, or a path where one can be made.
void check_directory(const std::string& directory) {
  std::error_code error;
  if (fs::exists(directory, error) && !fs::is_directory(directory, error))
    throw InputError("command line", "-o", "expected a folder for the case files, got the file " + directory);
}

std::string host_name() {
  char buffer[256] = {};
  gethostname(buffer, sizeof buffer - 1);
  return buffer;
}

// Partial files and logs of earlier sweeps on this host whose process is gone (a killed sweep).
void remove_stale_partials(const std::string& directory) {
  const std::string host = host_name();
  std::error_code error;
  for (const fs::directory_entry& entry : fs::directory_iterator(directory, error)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(".case-", 0) != 0) continue;
    for (const std::string marker : {".partial-", ".stderr-"}) {
      const size_t at = name.find(marker);
      if (at == std::string::npos) continue;
      std::string tag = name.substr(at + marker.size());
      if (tag.size() > 3 && tag.compare(tag.size() - 3, 3, ".h5") == 0) tag.resize(tag.size() - 3);
      const size_t dash = tag.rfind('-');
      if (dash == std::string::npos || tag.substr(0, dash) != host) continue;
      const pid_t pid = pid_t(std::atol(tag.c_str() + dash + 1));
      if (pid > 0 && kill(pid, 0) != 0 && errno == ESRCH) fs::remove(entry.path(), error);
    }
  }
}

SweepPlan make_plan(const SweepDescription& sweep, const SweepOptions& options) {
  SweepPlan plan;
  plan.executable = own_executable();
  plan.sweep_file = sweep.file;
  plan.model = sweep.model;
  plan.directory = options.directory;
  plan.owner_tag = host_name() + "-" + std::to_string(getpid());
  for (size_t i = 0; i < sweep.cases.size(); ++i) {
    plan.assignments.push_back(case_assignments(sweep, i));
    plan.settings.push_back(joined(plan.assignments.back(), "; "));
  }
  return plan;
}

void add_statistics(TableFile& table, const SweepDescription& sweep, const SweepPlan& plan,
                    const std::vector<CaseOutcome>& outcomes, const std::vector<std::string>& channels,
                    std::vector<std::string>& messages) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const SweepStatisticsSettings& settings = sweep.statistics;
  for (const std::string& channel : channels) {
    std::vector<double> mean, std, min, max, extreme, rate, del, cycles;
    for (size_t i = 0; i < outcomes.size(); ++i) {
      ChannelStatistics s{nan, nan, nan, nan, nan, nan, nan, nan};
      if (outcomes[i].status == CaseOutcome::Status::ok) {
        try {
          s = channel_statistics(case_file(plan, int(i)), channel, settings);
        } catch (const std::exception& e) {
          messages[i] += (messages[i].empty() ? "" : "; ") + std::string("statistics of ") + channel + ": " + e.what();
        }
      }
      mean.push_back(s.mean), std.push_back(s.std), min.push_back(s.min), max.push_back(s.max);
      extreme.push_back(s.expected_maximum), rate.push_back(s.upcrossing_rate), del.push_back(s.del);
      cycles.push_back(s.equivalent_cycles);
    }
    const std::string g = "channels/" + channel + "/", u = channel_units(channel);
    const std::string window = "over t >= " + std::to_string(settings.from) + " s";
    table.numbers.push_back({g + "mean", mean, u, "mean " + window});
    table.numbers.push_back({g + "std", std, u, "standard deviation " + window});
    table.numbers.push_back({g + "min", min, u, "smallest sample " + window});
    table.numbers.push_back({g + "max", max, u, "largest sample " + window});
    if (!is_tension_channel(channel)) continue;
    table.numbers.push_back({g + "expected_maximum", extreme, u,
                             "expected largest value over extreme_duration: Davenport's Gaussian formula mean + std "
                             "(sqrt(2 ln(nu0 T)) + 0.5772 / sqrt(2 ln(nu0 T))), nu0 the record's mean up-crossing rate"});
    table.numbers.push_back({g + "upcrossing_rate", rate, "1/s", "nu0: up-crossings of the mean per second " + window});
    table.numbers.push_back({g + "del", del, u,
                             "damage-equivalent load range (sum n_i S_i^m / N_eq)^(1/m), rainflow ranges S_i (ASTM "
                             "E1049), slope m = sn_slope, N_eq = equivalent_cycles"});
    table.numbers.push_back({g + "equivalent_cycles", cycles, "-", "N_eq = equivalent_frequency x analysed duration"});
  }
}

std::string sweep_status(const std::vector<CaseOutcome>& outcomes, int interrupted_by) {
  int failed = 0, not_done = 0;
  for (const CaseOutcome& o : outcomes) {
    failed += o.status == CaseOutcome::Status::failed;
    not_done += o.status == CaseOutcome::Status::not_run || o.status == CaseOutcome::Status::interrupted;
  }
  std::ostringstream out;
  if (interrupted_by) out << "interrupted by " << interrupt_name(interrupted_by) << ": " << not_done << " cases not run; ";
  if (failed) out << failed << " of " << outcomes.size() << " cases failed";
  std::string s = out.str();
  if (s.empty()) return "complete";
  if (s.size() >= 2 && s.compare(s.size() - 2, 2, "; ") == 0) s.resize(s.size() - 2);
  return s;
}

void write_summary(const SweepDescription& sweep, const SweepPlan& plan, const std::vector<CaseOutcome>& outcomes,
                   const std::vector<std::string>& channels, const std::string& command_line, int workers,
                   double wall_seconds, int interrupted_by) {
  TableFile table;
  table.text_attributes = {{"floatdyn_version", version_string},
                           {"command_line", command_line},
                           {"sweep_file", sweep.file},
                           {"sweep", sweep.text},
                           {"model_file", sweep.model},
                           {"keys", joined(sweep.keys, ", ")},
                           {"channels", joined(channels, ", ")},
                           {"status", sweep_status(outcomes, interrupted_by)}};
  table.number_attributes = {{"cases", double(outcomes.size())},
                             {"workers", double(workers)},
                             {"wall_time", wall_seconds},
                             {"analysis_from", sweep.statistics.from},
                             {"sn_slope", sweep.statistics.sn_slope},
                             {"equivalent_frequency", sweep.statistics.equivalent_frequency},
                             {"extreme_duration", sweep.statistics.extreme_duration}};
  std::vector<std::string> status, messages, files;
  std::vector<double> wall, cpu, resumed;
  for (size_t i = 0; i < outcomes.size(); ++i) {
    status.push_back(status_name(outcomes[i].status));
    messages.push_back(outcomes[i].message);
    files.push_back(fs::path(case_file(plan, int(i))).filename().string());
    wall.push_back(outcomes[i].wall_seconds);
    cpu.push_back(outcomes[i].cpu_seconds);
    resumed.push_back(outcomes[i].resumed ? 1.0 : 0.0);
  }
  add_statistics(table, sweep, plan, outcomes, channels, messages);
  for (const std::string& key : sweep.keys) {
    std::vector<std::string> values;
    for (const std::vector<SweepSetting>& c : sweep.cases) {
      std::string v;
      for (const SweepSetting& s : c)
        if (s.key == key) v = s.value;
      values.push_back(v);
    }
    table.texts.push_back({"settings/" + key, values, "the case's value of the model key (empty: the base model's)"});
  }
  table.texts.push_back({"cases/status", status, "ok, failed, interrupted or not run"});
  table.texts.push_back({"cases/message", messages, "why a case failed (its run's error line), else empty"});
  table.texts.push_back({"cases/file", files, "the case's result file in this folder"});
  table.texts.push_back({"cases/settings", plan.settings, "every --set of the case (the common ones first)"});
  table.numbers.push_back({"cases/wall_time", wall, "s", "wall time of the case's process (start to end)"});
  table.numbers.push_back({"cases/cpu_time", cpu, "s", "user + system CPU time of the case's process"});
  table.numbers.push_back({"cases/resumed", resumed, "-", "1: complete from an earlier sweep (--resume), not rerun"});
  write_table_file((fs::path(plan.directory) / "summary.h5").string(), table);
}

void print_outcomes(const SweepDescription& sweep, const std::vector<CaseOutcome>& outcomes, const std::string& summary) {
  std::ostringstream out;
  out << "sweep " << sweep.file << ": " << outcomes.size() << " cases of " << sweep.model << "\n";
  out << "case  status         wall [s]   cpu [s]  settings\n";
  for (size_t i = 0; i < outcomes.size(); ++i) {
    std::vector<std::string> own;
    for (const SweepSetting& s : sweep.cases[i]) own.push_back(s.assignment());
    const CaseOutcome& o = outcomes[i];
    out << std::setw(4) << i << "  " << std::left << std::setw(12)
        << (std::string(status_name(o.status)) + (o.resumed ? " (r)" : "")) << std::right << std::fixed
        << std::setprecision(2) << std::setw(11) << o.wall_seconds << std::setw(10) << o.cpu_seconds << "  "
        << joined(own, " ") << (o.message.empty() ? "" : "  -- " + o.message) << "\n";
  }
  if (!summary.empty()) out << "summary: " << summary << "\n";
  std::cout << out.str();
}

// A Slurm job array running one case per task, then the summary from a --resume (which reruns none).
std::string slurm_script(const SweepDescription& sweep, const SweepOptions& options) {
  const std::string exe = own_executable();
  const std::string file = fs::absolute(sweep.file).string(), dir = fs::absolute(options.directory).string();
  std::ostringstream out;
  out << "#!/bin/bash\n"
      << "# floatdyn sweep " << file << " as a Slurm job array: one case per task.\n"
      << "# Submit: sbatch " << dir << "/sweep.slurm\n"
      << "# Then, once every task has ended, the summary (complete cases are kept, missing or failed ones rerun):\n"
      << "#   " << exe << " sweep " << file << " -o " << dir << " --resume\n"
      << "#SBATCH --job-name=floatdyn-sweep\n"
      << "#SBATCH --array=0-" << sweep.cases.size() - 1 << "\n"
      << "#SBATCH --ntasks=1\n"
      << "#SBATCH --cpus-per-task=1\n"
      << "#SBATCH --output=" << dir << "/slurm-%A_%a.out\n"
      << "exec " << exe << " sweep " << file << " -o " << dir << " --case \"$SLURM_ARRAY_TASK_ID\"\n";
  return out.str();
}

int run_sweep(const SweepDescription& sweep, const SweepOptions& options, const std::string& command_line,
              const std::vector<std::string>& channels, MpiSession* session) {
  const auto started = std::chrono::steady_clock::now();
  fs::create_directories(options.directory);
  remove_stale_partials(options.directory);
  const SweepPlan plan = make_plan(sweep, options);
  std::vector<CaseOutcome> outcomes(sweep.cases.size());
  std::vector<int> todo;
  for (int i = 0; i < int(sweep.cases.size()); ++i) {
    if (options.single_case >= 0 && i != options.single_case) continue;
    if (options.resume && complete_case(plan, i, &outcomes[size_t(i)])) continue;
    todo.push_back(i);
  }
  install_interrupt_handlers();
  std::unique_ptr<RemoteWorkers> remote = session ? mpi_workers(*session) : nullptr;
  const int slots = session ? 1 : options.jobs;
  const SweepProgress progress = run_cases(plan, todo, slots, remote.get(), outcomes);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  if (options.single_case >= 0) {
    const CaseOutcome& o = outcomes[size_t(options.single_case)];
    std::cout << "case " << options.single_case << ": " << status_name(o.status) << (o.resumed ? " (complete before)" : "")
              << (o.message.empty() ? "" : ": " + o.message) << "\n";
    if (progress.interrupted_by) return 128 + progress.interrupted_by;
    return o.status == CaseOutcome::Status::ok ? exit_ok : exit_failure;
  }
  const int workers = session ? session->size() : options.jobs;
  write_summary(sweep, plan, outcomes, channels, command_line, workers, wall, progress.interrupted_by);
  const std::string status = sweep_status(outcomes, progress.interrupted_by);
  print_outcomes(sweep, outcomes, (fs::path(options.directory) / "summary.h5").string() + " (" + status + ")");
  if (progress.interrupted_by) return 128 + progress.interrupted_by;
  return status == "complete" ? exit_ok : exit_failure;
}

SweepOptions sweep_options(Arguments& args) {
  SweepOptions o;
  o.directory = args.option("-o", "");
  const bool jobs_given = args.has("--jobs");
  const double jobs = jobs_given ? args.positive("--jobs", "number of case processes at once") : 0.0;
  o.resume = args.flag("--resume");
  o.slurm = args.flag("--slurm");
  const bool single = args.has("--case");
  const double k = single ? args.non_negative("--case", "case number") : -1.0;
  o.sweep_path = args.positional("SWEEP.yaml");
  args.finish();
  if (o.directory.empty()) throw UsageError("-o DIR is required (the folder for the case files and summary.h5)");
  if (jobs_given && (jobs != std::floor(jobs) || jobs > 4096))
    throw InputError("command line", "--jobs", "expected a whole number from 1 to 4096");
  if (single && (k != std::floor(k) || k > 1e9)) throw InputError("command line", "--case", "expected a case number");
  const unsigned cores = std::thread::hardware_concurrency();
  o.jobs = jobs_given ? int(jobs) : int(cores ? cores : 1);
  o.single_case = single ? int(k) : -1;
  return o;
}

}  // namespace

int command_sweep(Arguments& args) {
  const SweepOptions options = sweep_options(args);
  std::unique_ptr<MpiSession> session;
  if (launched_by_mpi() && options.single_case < 0 && !options.slurm) {
    if (!mpi_available())
      throw UsageError("started by mpirun, but this floatdyn was built without MPI (cmake -DFLOATDYN_MPI=ON with "
                       "an MPI library installed); run the sweep without mpirun to use this machine's cores");
    session = std::make_unique<MpiSession>();
  }
  const bool rank0 = !session || session->rank() == 0;
  SweepDescription sweep;
  std::vector<std::string> channels;
  try {
    sweep = read_sweep_file(options.sweep_path);
    check_directory(options.directory);
    channels = chosen_channels(sweep, check_cases(sweep));
    if (options.single_case >= int(sweep.cases.size()))
      throw InputError("command line", "--case",
                       "expected a case number below " + std::to_string(sweep.cases.size()) + " (the sweep's cases)");
  } catch (const InputError&) {
    if (rank0) throw;
    return exit_bad_input;  // rank 0 says it
  }
  if (options.slurm) {
    fs::create_directories(options.directory);
    const std::string path = (fs::path(options.directory) / "sweep.slurm").string();
    std::ofstream(path) << slurm_script(sweep, options);
    fs::permissions(path, fs::perms::owner_exec, fs::perm_options::add);
    std::cout << "wrote " << path << " (" << sweep.cases.size() << " array tasks; sbatch " << path << ")\n";
    return exit_ok;
  }
  if (!rank0) {
    install_interrupt_handlers();
    serve_as_mpi_worker(make_plan(sweep, options));
    return exit_ok;
  }
  if (!session) return run_sweep(sweep, options, args.command_line(), channels, nullptr);
  try {
    return run_sweep(sweep, options, args.command_line(), channels, session.get());
  } catch (const std::exception& e) {
    std::cerr << "floatdyn: " << e.what() << "\n";
    session->abort(exit_failure);  // the other ranks wait for cases: end them too
  }
}

}  // namespace floatdyn::cli
