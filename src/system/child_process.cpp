#include "src/system/child_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace floatdyn {

namespace {

double seconds(const timeval& t) { return double(t.tv_sec) + 1e-6 * double(t.tv_usec); }

// In the child between fork and exec: only async-signal-safe calls, _exit(127) on failure.
[[noreturn]] void exec_child(char* const* argv, const char* stderr_path, pid_t parent) {
  if (prctl(PR_SET_PDEATHSIG, SIGTERM) != 0 || getppid() != parent) _exit(127);  // the parent is already gone
  setpgid(0, 0);
  struct sigaction action = {};
  action.sa_handler = SIG_DFL;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  const int null = open("/dev/null", O_RDWR);
  const int err = open(stderr_path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (null < 0 || err < 0) _exit(127);
  dup2(null, STDIN_FILENO);
  dup2(null, STDOUT_FILENO);
  dup2(err, STDERR_FILENO);
  execv(argv[0], argv);
  _exit(127);
}

}  // namespace

ChildProcess::ChildProcess(const std::vector<std::string>& argv, const std::string& stderr_path) {
  std::vector<std::string> copy = argv;  // owned here until exec
  std::vector<char*> pointers;
  for (std::string& a : copy) pointers.push_back(a.data());
  pointers.push_back(nullptr);
  const pid_t parent = getpid();
  started_ = std::chrono::steady_clock::now();
  pid_ = fork();
  if (pid_ < 0) throw std::runtime_error(std::string("cannot start a case process: fork: ") + std::strerror(errno));
  if (pid_ == 0) exec_child(pointers.data(), stderr_path.c_str(), parent);
  setpgid(pid_, pid_);  // also from the parent, so a signal forwarded right away finds the group
}

std::optional<ChildResult> ChildProcess::poll(bool block) {
  if (ended_) return std::nullopt;
  int status = 0;
  rusage usage = {};
  pid_t got;
  do got = wait4(pid_, &status, block ? 0 : WNOHANG, &usage);
  while (got < 0 && errno == EINTR);
  if (got == 0) return std::nullopt;
  if (got < 0) throw std::runtime_error(std::string("wait4: ") + std::strerror(errno));
  ended_ = true;
  ChildResult r;
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
  r.cpu_seconds = seconds(usage.ru_utime) + seconds(usage.ru_stime);
  if (WIFEXITED(status)) r.exit_status = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  return r;
}

void ChildProcess::send(int signal) const {
  if (!ended_) kill(pid_, signal);
}

std::string own_executable() { return std::filesystem::read_symlink("/proc/self/exe").string(); }

}  // namespace floatdyn
