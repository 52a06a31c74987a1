#pragma once
// Sweeps over the ranks of an MPI job (docs/cluster.md): what `sweep` and `reproduce` ask of
// one, and what they know of the launcher. The MPI implementation is apps/swarmbuild/mpi/, a
// library only the program links, and only when CMake found MPI; the CLI library, its tests
// and the fuzzer never touch MPI.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "swarmbuild/experiments/sweep.hpp"

namespace swarmbuild::app {

/// True when a launcher of MPI jobs started this process (mpirun sets OMPI_COMM_WORLD_SIZE,
/// srun and MPICH's mpiexec PMI_SIZE, a PMIx launcher PMIX_RANK).
[[nodiscard]] bool started_by_mpi_launcher();

/// This process's rank as the launcher's environment says it (0 without a launcher).
[[nodiscard]] int launcher_rank();

/// The number of ranks the launcher's environment says the job has (1 without a launcher, or
/// when it does not say).
[[nodiscard]] int launcher_size();

/// Why an MPI sweep cannot run in a program built without MPI, and how to get it, as one line;
/// `what` names what asked for MPI ("--mpi", or the command started by mpirun).
[[nodiscard]] std::string no_mpi_message(const std::string& what);

/// The processes of one MPI job. Rank 0 reads and writes every file; the others only run the
/// jobs it hands out, one at a time, and send back their rows.
class Cluster {
 public:
  virtual ~Cluster() = default;
  [[nodiscard]] virtual int rank() const = 0;
  [[nodiscard]] virtual int size() const = 0;
  /// Rank 0: the executor that runs a sweep's jobs on every rank (itself too, on a thread),
  /// handing out the next job to whichever rank asks first.
  [[nodiscard]] virtual experiments::JobExecutor& executor() = 0;
  /// Other ranks: runs the jobs of `tables` rank 0 hands out until it says stop; returns 0,
  /// whatever rank 0 ends with: rank 0 alone says what went wrong and gives the job its status.
  [[nodiscard]] virtual int serve(const std::vector<experiments::Table>& tables) = 0;
  /// Other ranks that cannot build the sweep: tells rank 0 `problem` (which it reports and fails
  /// with) and waits for it to stop; returns 0.
  [[nodiscard]] virtual int refuse(const std::string& problem) = 0;
  /// Rank 0, done: lets every other rank go.
  virtual void finish() = 0;
};

/// Starts MPI for a command; returns null and sets `error` when it cannot.
using ClusterFactory = std::function<std::unique_ptr<Cluster>(std::string& error)>;

}  // namespace swarmbuild::app
