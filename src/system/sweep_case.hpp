// One case of a sweep (src/io/sweep_file.hpp) as a `floatdyn run` of the base model with the case's --set
// assignments, in a child process (child_process.hpp). The run writes DIR/.case-NNNN.partial-<pid>.h5; once it
// has ended complete, the sweep adds the case's attributes (sweep_case, sweep_settings, sweep_wall_time,
// sweep_cpu_time) and renames it to DIR/case-NNNN.h5, so a case file under its final name is always complete
// (a killed sweep leaves only partial names, which a --resume runs again). A failed run's file, if it started,
// is kept as DIR/case-NNNN.failed.h5 (rows up to the failure).
#pragma once

#include <string>
#include <vector>

#include "src/system/child_process.hpp"

namespace floatdyn {

struct SweepPlan {
  std::string executable;   // floatdyn itself
  std::string sweep_file;   // for the case files' attributes
  std::string model;        // the base model
  std::string directory;    // DIR
  std::vector<std::vector<std::string>> assignments;  // per case: the common then the case's own --set texts
  std::vector<std::string> settings;                  // per case: its own settings, "key=value; key=value"
  std::string owner_tag;    // distinguishes this sweep's partial files ("<hostname>-<pid>")
};

struct CaseOutcome {
  enum class Status { not_run, ok, failed, interrupted };
  Status status = Status::not_run;
  std::string message;       // why it failed (the run's last line on stderr), or how it was interrupted
  double wall_seconds = 0.0;
  double cpu_seconds = 0.0;  // user + system of its process
  bool resumed = false;      // complete from an earlier sweep (--resume)
};

const char* status_name(CaseOutcome::Status status);

std::string case_file(const SweepPlan& plan, int index);  // DIR/case-NNNN.h5

// Starts case `index` (its `floatdyn run` process).
ChildProcess start_case(const SweepPlan& plan, int index);
// After the process ended: the outcome, the file renamed (ok) or kept as failed, the partial file and the log
// removed otherwise.
CaseOutcome finish_case(const SweepPlan& plan, int index, const ChildResult& result);

// True when DIR/case-NNNN.h5 is a complete case file of this sweep's settings (status complete, the same
// sweep_settings); its stored outcome in *outcome.
bool complete_case(const SweepPlan& plan, int index, CaseOutcome* outcome);

}  // namespace floatdyn
