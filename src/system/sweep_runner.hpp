// Runs the cases of a sweep plan (sweep_case.hpp): up to `slots` case processes at a time on this machine, and,
// when given, remote workers (MPI ranks, mpi_sweep.hpp) that ask for cases one at a time, so a long case never
// holds up the others (dynamic load balancing: whoever is free takes the next case). A failing case is marked
// failed and the sweep goes on. After a SIGINT or SIGTERM (src/system/interrupt.hpp, installed by the caller) no
// case is started any more, the signal is forwarded once to the running cases (they end at their next output
// row), and the sweep returns with those cases marked interrupted and the rest not run.
#pragma once

#include <functional>
#include <optional>
#include <vector>

#include "src/system/sweep_case.hpp"

namespace floatdyn {

// The next case to run (nullopt: none left, or the sweep was interrupted), and where outcomes go.
struct CaseQueue {
  std::function<std::optional<int>()> next;
  std::function<void(int index, const CaseOutcome&)> record;
};

// Workers elsewhere, served by the local loop between its polls of the case processes.
class RemoteWorkers {
 public:
  virtual ~RemoteWorkers() = default;
  // Answers every pending request (each brings its previous outcome to record, and gets the next case or a stop);
  // true if there was any.
  virtual bool serve(const CaseQueue& queue) = 0;
  virtual bool busy() const = 0;  // some worker has not been told to stop yet
};

struct SweepProgress {
  int interrupted_by = 0;  // the signal that stopped the sweep, else 0
};

// Runs `todo` (case indices) with `slots` local processes (0: none, every case goes to the remote workers);
// outcomes[i] is set for each case run.
SweepProgress run_cases(const SweepPlan& plan, const std::vector<int>& todo, int slots, RemoteWorkers* remote,
                        std::vector<CaseOutcome>& outcomes);

// The outcome of a finished case process (finish_case), a failure to finish it turned into a failed outcome.
CaseOutcome finished_outcome(const SweepPlan& plan, int index, const ChildResult& result);

// Runs one case in this process's child and waits for it, forwarding a SIGINT or SIGTERM to it once.
CaseOutcome run_one_case(const SweepPlan& plan, int index);

}  // namespace floatdyn
