#include "src/system/mpi_sweep.hpp"

#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <string>

#include "src/system/interrupt.hpp"

#ifdef FLOATDYN_HAVE_MPI
#define OMPI_SKIP_MPICXX 1  // the C API only (OpenMPI's and MPICH's mpi.h would pull in the C++ bindings)
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#endif

namespace floatdyn {

bool launched_by_mpi() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "MPI_LOCALNRANKS"})
    if (std::getenv(name) != nullptr) return true;
  return false;
}

#ifdef FLOATDYN_HAVE_MPI

namespace {

constexpr int tag_request = 1;  // worker -> 0: the report of the last case (or none) and a request
constexpr int tag_reply = 2;    // 0 -> worker: the next case index, or -1: stop

// A worker's report: "index status stopping wall cpu\nmessage" (index -1: no case yet).
std::string report_text(int index, const CaseOutcome& o, bool stopping) {
  std::ostringstream out;
  out.precision(17);
  out << index << ' ' << int(o.status) << ' ' << (stopping ? 1 : 0) << ' ' << o.wall_seconds << ' ' << o.cpu_seconds
      << '\n'
      << o.message;
  return out.str();
}

struct Report {
  int index = -1;
  bool stopping = false;
  CaseOutcome outcome;
};

Report parse_report(const std::string& text) {
  std::istringstream in(text);
  Report r;
  int status = 0, stopping = 0;
  in >> r.index >> status >> stopping >> r.outcome.wall_seconds >> r.outcome.cpu_seconds;
  in.get();
  std::getline(in, r.outcome.message, '\0');
  r.outcome.status = CaseOutcome::Status(status);
  r.stopping = stopping != 0;
  return r;
}

class MpiWorkers : public RemoteWorkers {
 public:
  explicit MpiWorkers(int workers) : active_(workers) {}

  bool serve(const CaseQueue& queue) override {
    bool any = false;
    for (;;) {
      int flag = 0;
      MPI_Status status;
      MPI_Iprobe(MPI_ANY_SOURCE, tag_request, MPI_COMM_WORLD, &flag, &status);
      if (!flag) return any;
      any = true;
      int length = 0;
      MPI_Get_count(&status, MPI_CHAR, &length);
      std::string text(size_t(length), '\0');
      MPI_Recv(text.data(), length, MPI_CHAR, status.MPI_SOURCE, tag_request, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      const Report r = parse_report(text);
      if (r.index >= 0) queue.record(r.index, r.outcome);
      const std::optional<int> next = r.stopping ? std::nullopt : queue.next();
      const int reply = next ? *next : -1;
      MPI_Send(&reply, 1, MPI_INT, status.MPI_SOURCE, tag_reply, MPI_COMM_WORLD);
      if (reply < 0) --active_;
    }
  }
  bool busy() const override { return active_ > 0; }

 private:
  int active_;
};

}  // namespace

bool mpi_available() { return true; }

MpiSession::MpiSession() {
  MPI_Init(nullptr, nullptr);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() { MPI_Finalize(); }

void MpiSession::abort(int status) const {
  MPI_Abort(MPI_COMM_WORLD, status);
  std::_Exit(status);
}

std::unique_ptr<RemoteWorkers> mpi_workers(const MpiSession& session) {
  return std::make_unique<MpiWorkers>(session.size() - 1);
}

void serve_as_mpi_worker(const SweepPlan& plan) {
  int index = -1;
  CaseOutcome last;
  for (;;) {
    const std::string text = report_text(index, last, pending_interrupt() != 0);
    MPI_Send(text.data(), int(text.size()), MPI_CHAR, 0, tag_request, MPI_COMM_WORLD);
    MPI_Recv(&index, 1, MPI_INT, 0, tag_reply, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (index < 0) return;
    last = run_one_case(plan, index);
  }
}

#else

bool mpi_available() { return false; }
MpiSession::MpiSession() = default;
MpiSession::~MpiSession() = default;
void MpiSession::abort(int status) const { std::_Exit(status); }
std::unique_ptr<RemoteWorkers> mpi_workers(const MpiSession&) { return nullptr; }
void serve_as_mpi_worker(const SweepPlan&) { throw std::logic_error("serve_as_mpi_worker: built without MPI"); }

#endif

}  // namespace floatdyn
