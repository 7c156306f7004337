#pragma once
// `mpirun -n R verify ...` (or `srun`): the sweep's runs are independent, so rank 0 farms
// them out. Rank 0 is verify as without MPI (it loads the cases, locks the output folder,
// computes converged references, writes every record, fits, checks and reports) but hands
// each point to an idle worker rank, largest first (estimated_cost). A worker runs its point
// in a child process (solver/child_process.hpp) with --threads threads, so a run that dies of
// a signal or outlives its wall limit is that run's `failed` status, not the end of the
// sweep, and sends back the record; the snapshot it writes into the shared output folder, or
// with --no-shared-fs sends to rank 0. Every rank parses the same command line and reads the
// same case files: the run ids, and so the results, are those of `verify --jobs 1`.
//
// A worker rank stopped by a signal ends its point `failed` and leaves; rank 0 goes on with
// the others. A worker rank killed outright (SIGKILL, a lost node) ends the MPI job: mpirun
// stops rank 0, which keeps every finished run as after Ctrl-C, and a rerun does the rest.
#include <iosfwd>
#include <memory>
#include <vector>

#include "verification/verify.hpp"

namespace hydro::verification {

class MpiFarm {
 public:
  /// Joins MPI when this process was started by mpirun or srun with more than one rank;
  /// nullptr otherwise (also in a build without MPI), and verify runs alone. Call in main
  /// before any OpenMP region (a worker forks its runs, and libgomp's threads do not survive
  /// fork). A worker's stderr is held back until it serves, so that an error every rank
  /// meets in the command line is printed once, by rank 0.
  static std::unique_ptr<MpiFarm> join(int& argc, char**& argv);
  ~MpiFarm();  ///< rank 0 tells every worker to stop; then MPI_Finalize
  MpiFarm(const MpiFarm&) = delete;
  MpiFarm& operator=(const MpiFarm&) = delete;

  int rank() const;
  int ranks() const;

  /// Rank 0: the VerifyOptions::farm that runs points on the workers. `options` (out,
  /// snapshots, shared_fs, threads) is copied; messages of workers that leave go to `log`.
  PointFarm dispatcher(const VerifyOptions& options, std::ostream& log);

  /// A worker: runs the points rank 0 sends, of `cases` (those of its own command line),
  /// until rank 0 says stop.
  void serve(const std::vector<Case>& cases, const VerifyOptions& options);

  struct State;

 private:
  explicit MpiFarm(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

}  // namespace hydro::verification
