#include "src/system/sweep_case.hpp"

#include <signal.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "src/io/hdf5_file.hpp"
#include "src/system/interrupt.hpp"

namespace floatdyn {

namespace fs = std::filesystem;

namespace {

std::string numbered(int index) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "case-%04d", index);
  return buffer;
}

std::string partial_file(const SweepPlan& plan, int index) {
  return (fs::path(plan.directory) / ("." + numbered(index) + ".partial-" + plan.owner_tag + ".h5")).string();
}

std::string log_file(const SweepPlan& plan, int index) {
  return (fs::path(plan.directory) / ("." + numbered(index) + ".stderr-" + plan.owner_tag)).string();
}

// The last non-empty line the run wrote on stderr, without its "floatdyn: " prefix.
std::string last_line(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") != std::string::npos && line.rfind("floatdyn: note:", 0) != 0) last = line;
  }
  const std::string prefix = "floatdyn: ";
  return last.rfind(prefix, 0) == 0 ? last.substr(prefix.size()) : last;
}

double double_attribute(const hdf5::File& file, const std::string& name) {
  const hdf5::Attribute a = hdf5::Attribute::open(file, name);
  double value = 0.0;
  hdf5::check(H5Aread(a.id(), H5T_NATIVE_DOUBLE, &value), "H5Aread", a.name());
  return value;
}

}  // namespace

const char* status_name(CaseOutcome::Status status) {
  switch (status) {
    case CaseOutcome::Status::ok: return "ok";
    case CaseOutcome::Status::failed: return "failed";
    case CaseOutcome::Status::interrupted: return "interrupted";
    case CaseOutcome::Status::not_run: break;
  }
  return "not run";
}

std::string case_file(const SweepPlan& plan, int index) {
  return (fs::path(plan.directory) / (numbered(index) + ".h5")).string();
}

ChildProcess start_case(const SweepPlan& plan, int index) {
  std::vector<std::string> argv = {plan.executable, "run", plan.model, "-o", partial_file(plan, index), "--quiet"};
  for (const std::string& a : plan.assignments.at(size_t(index))) {
    argv.push_back("--set");
    argv.push_back(a);
  }
  return ChildProcess(argv, log_file(plan, index));
}

CaseOutcome finish_case(const SweepPlan& plan, int index, const ChildResult& result) {
  CaseOutcome out;
  out.wall_seconds = result.wall_seconds;
  out.cpu_seconds = result.cpu_seconds;
  const std::string partial = partial_file(plan, index), log = log_file(plan, index);
  std::error_code ignored;
  const bool interrupted = result.signal == SIGINT || result.signal == SIGTERM || result.exit_status == 128 + SIGINT ||
                           result.exit_status == 128 + SIGTERM;
  if (result.exit_status == 0) {
    {
      const hdf5::File file = hdf5::File::open(partial, H5F_ACC_RDWR);
      hdf5::write_attribute(file, "sweep_file", plan.sweep_file);
      hdf5::write_attribute(file, "sweep_case", double(index));
      hdf5::write_attribute(file, "sweep_settings", plan.settings.at(size_t(index)));
      hdf5::write_attribute(file, "sweep_wall_time", out.wall_seconds);
      hdf5::write_attribute(file, "sweep_cpu_time", out.cpu_seconds);
    }
    fs::rename(partial, case_file(plan, index));
    out.status = CaseOutcome::Status::ok;
  } else if (interrupted) {
    out.status = CaseOutcome::Status::interrupted;
    const int signal = result.signal ? result.signal : result.exit_status - 128;
    out.message = std::string("interrupted by ") + interrupt_name(signal) + " (run again with --resume)";
    fs::remove(partial, ignored);
  } else {
    out.status = CaseOutcome::Status::failed;
    out.message = last_line(log);
    if (out.message.empty())
      out.message = result.signal ? "ended by signal " + std::to_string(result.signal)
                                  : "exit status " + std::to_string(result.exit_status);
    if (fs::exists(partial, ignored))
      fs::rename(partial, (fs::path(plan.directory) / (numbered(index) + ".failed.h5")).string(), ignored);
  }
  fs::remove(log, ignored);
  return out;
}

bool complete_case(const SweepPlan& plan, int index, CaseOutcome* outcome) {
  const std::string path = case_file(plan, index);
  std::error_code ignored;
  if (!fs::is_regular_file(path, ignored)) return false;
  try {
    const hdf5::File file = hdf5::open_for_reading(path);
    if (hdf5::Attribute::open(file, "status").read_string() != "complete") return false;
    if (hdf5::Attribute::open(file, "sweep_settings").read_string() != plan.settings.at(size_t(index))) return false;
    outcome->status = CaseOutcome::Status::ok;
    outcome->wall_seconds = double_attribute(file, "sweep_wall_time");
    outcome->cpu_seconds = double_attribute(file, "sweep_cpu_time");
    outcome->resumed = true;
    return true;
  } catch (const std::runtime_error&) {
    return false;  // not a case file: run again
  }
}

}  // namespace floatdyn
