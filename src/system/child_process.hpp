// A child process of floatdyn for one case of a sweep: fork and exec of a command line with its standard output
// to /dev/null and its standard error to a file, in a process group of its own (a Ctrl-C at the terminal reaches
// the sweep, which forwards it once, so every case ends cleanly), and with SIGTERM as its parent-death signal
// (a killed sweep leaves no orphan running). Wall and CPU (user + system, from wait4's rusage) time per child.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace floatdyn {

struct ChildResult {
  int exit_status = -1;      // the status it exited with, -1 if a signal ended it
  int signal = 0;            // the signal that ended it, 0 if it exited
  double wall_seconds = 0.0; // from the fork to its end
  double cpu_seconds = 0.0;  // user + system time of the child
};

class ChildProcess {
 public:
  // Starts argv[0] (a path) with argv; std::runtime_error if it cannot be started.
  ChildProcess(const std::vector<std::string>& argv, const std::string& stderr_path);

  pid_t pid() const { return pid_; }
  // The result once the child has ended (reaped), nullopt while it runs. block: wait for the end.
  std::optional<ChildResult> poll(bool block);
  void send(int signal) const;  // kill(pid, signal) while it runs

 private:
  pid_t pid_ = -1;
  std::chrono::steady_clock::time_point started_;
  bool ended_ = false;
};

// The path of the running executable (/proc/self/exe resolved).
std::string own_executable();

}  // namespace floatdyn
