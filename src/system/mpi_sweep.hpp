// A sweep under MPI (built when CMake finds MPI, FLOATDYN_MPI): `mpirun -n N floatdyn sweep ...` runs one
// case at a time on every rank; rank 0 hands the cases out on request (dynamic load balancing: a rank asks for
// the next case when it has finished its last, and reports that case's outcome with the request), runs cases
// itself between requests, and writes the summary. Case files go to the shared output folder from every rank.
#pragma once

#include <memory>

#include "src/system/sweep_runner.hpp"

namespace floatdyn {

// True when this process was started by mpirun/mpiexec/srun (their environment variables), whether or not
// this build has MPI.
bool launched_by_mpi();

// True when this build has the MPI path.
bool mpi_available();

// MPI_Init on construction, MPI_Finalize on destruction (only when mpi_available()).
class MpiSession {
 public:
  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }
  // MPI_Abort: ends every rank with this status (rank 0 failed while the others wait for cases).
  [[noreturn]] void abort(int status) const;

 private:
  int rank_ = 0;
  int size_ = 1;
};

// Rank 0's view of the other ranks (size - 1 workers).
std::unique_ptr<RemoteWorkers> mpi_workers(const MpiSession& session);

// A rank other than 0: asks rank 0 for cases until it is told to stop.
void serve_as_mpi_worker(const SweepPlan& plan);

}  // namespace floatdyn
