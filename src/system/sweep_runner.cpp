#include "src/system/sweep_runner.hpp"

#include <chrono>
#include <deque>
#include <exception>
#include <memory>
#include <thread>

#include "src/system/interrupt.hpp"

namespace floatdyn {

namespace {

constexpr auto idle_pause = std::chrono::milliseconds(2);

struct RunningCase {
  int index;
  ChildProcess process;
  bool signalled = false;
};

CaseOutcome start_failure(const std::exception& e) {
  CaseOutcome out;
  out.status = CaseOutcome::Status::failed;
  out.message = e.what();
  return out;
}

// Forwards the pending interrupt once to a running case.
void forward_interrupt(RunningCase& c) {
  if (c.signalled || pending_interrupt() == 0) return;
  c.process.send(pending_interrupt());
  c.signalled = true;
}

}  // namespace

CaseOutcome finished_outcome(const SweepPlan& plan, int index, const ChildResult& result) {
  try {
    return finish_case(plan, index, result);
  } catch (const std::exception& e) {
    CaseOutcome out = start_failure(e);
    out.message = "the finished case file could not be completed: " + out.message;
    out.wall_seconds = result.wall_seconds;
    out.cpu_seconds = result.cpu_seconds;
    return out;
  }
}

CaseOutcome run_one_case(const SweepPlan& plan, int index) {
  std::optional<RunningCase> c;
  try {
    c.emplace(RunningCase{index, start_case(plan, index)});
  } catch (const std::exception& e) {
    return start_failure(e);
  }
  for (;;) {
    forward_interrupt(*c);
    if (const std::optional<ChildResult> r = c->process.poll(false)) return finished_outcome(plan, index, *r);
    std::this_thread::sleep_for(idle_pause);
  }
}

SweepProgress run_cases(const SweepPlan& plan, const std::vector<int>& todo, int slots, RemoteWorkers* remote,
                        std::vector<CaseOutcome>& outcomes) {
  std::deque<int> waiting(todo.begin(), todo.end());
  const CaseQueue queue{[&]() -> std::optional<int> {
                          if (pending_interrupt() != 0 || waiting.empty()) return std::nullopt;
                          const int i = waiting.front();
                          waiting.pop_front();
                          return i;
                        },
                        [&](int index, const CaseOutcome& o) { outcomes.at(size_t(index)) = o; }};
  std::vector<std::unique_ptr<RunningCase>> running;
  for (;;) {
    bool progress = false;
    for (auto it = running.begin(); it != running.end();) {
      forward_interrupt(**it);
      if (const std::optional<ChildResult> r = (*it)->process.poll(false)) {
        queue.record((*it)->index, finished_outcome(plan, (*it)->index, *r));
        it = running.erase(it);
        progress = true;
      } else {
        ++it;
      }
    }
    while (int(running.size()) < slots) {
      const std::optional<int> i = queue.next();
      if (!i) break;
      try {
        running.push_back(std::make_unique<RunningCase>(RunningCase{*i, start_case(plan, *i)}));
      } catch (const std::exception& e) {
        queue.record(*i, start_failure(e));
      }
      progress = true;
    }
    if (remote && remote->serve(queue)) progress = true;
    const bool remote_busy = remote && remote->busy();
    if (running.empty() && !remote_busy && (waiting.empty() || pending_interrupt() != 0)) break;
    if (running.empty() && !remote_busy && slots == 0 && !remote) break;
    if (!progress) std::this_thread::sleep_for(idle_pause);
  }
  return {pending_interrupt()};
}

}  // namespace floatdyn
