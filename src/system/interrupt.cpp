#include "src/system/interrupt.hpp"

#include <signal.h>

#include <atomic>

namespace floatdyn {

namespace {

std::atomic<int> received_signal{0};
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs a lock-free atomic");

extern "C" void record_signal(int signal) { received_signal.store(signal, std::memory_order_relaxed); }

// A signal ignored when the process started (a background job of a non-interactive shell, nohup) stays
// ignored, as the shell meant.
void catch_once(int signal) {
  struct sigaction current = {};
  if (sigaction(signal, nullptr, &current) == 0 && current.sa_handler == SIG_IGN) return;
  struct sigaction action = {};
  action.sa_handler = record_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND | SA_RESTART;  // the next one kills; interrupted system calls resume
  sigaction(signal, &action, nullptr);
}

}  // namespace

void install_interrupt_handlers() {
  catch_once(SIGINT);
  catch_once(SIGTERM);
}

int pending_interrupt() { return received_signal.load(std::memory_order_relaxed); }

const char* interrupt_name(int signal) {
  switch (signal) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    default: return "a signal";
  }
}

}  // namespace floatdyn
