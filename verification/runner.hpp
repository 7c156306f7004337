#pragma once
// The parallel runner: a pool of --jobs worker threads takes sweep points in order, runs each
// (single-threaded when jobs > 1, so jobs x threads <= cores), measures its cost and errors,
// and reports every finished run. A run that throws or goes bad becomes a status, never a
// crash of the sweep. Results land in their point's slot, so they do not depend on --jobs.
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "solver/families.hpp"
#include "verification/measures.hpp"
#include "verification/sweep.hpp"

namespace hydro::verification {

/// A simulation: configuration in, result out (run_method of families.hpp, or a test double).
using Scheme = std::function<RunResult(const RunConfig&)>;

/// Runs one point and measures it. `threads` goes to the scheme (OpenMP inside a run); CPU
/// time is the calling thread's (CLOCK_THREAD_CPUTIME_ID) unless `process_cpu` (jobs = 1,
/// where the run may use OpenMP threads), then the process's. `snapshot` receives the final
/// state. Statuses: NumericalFailure or a scheme-reported unstable -> unstable; Error or any
/// other exception -> failed with its message; ok but slower than limits.wall_seconds ->
/// failed "timed out after ..."; non-finite errors -> unstable.
RunRecord run_point(const Case& c, const SweepPoint& point, const Scheme& scheme,
                    const Reference& reference, int threads, bool process_cpu,
                    Snapshot* snapshot = nullptr);

/// Called (one at a time) after each run with its index in `points`, its record (which the
/// callback may complete, e.g. with the snapshot's path) and its final state.
using OnFinished = std::function<void(std::size_t index, RunRecord& record, const Snapshot&)>;

/// Runs `points` on `jobs` workers (0 = hardware cores), each run with `threads` OpenMP
/// threads (0 = threads_per_run(jobs)), and returns the records in the order of `points`.
/// After a stop request (solver/interrupt.hpp) the running points are abandoned, the
/// finished ones have been reported, and Interrupted is thrown.
std::vector<RunRecord> run_points(const Case& c, std::span<const SweepPoint> points,
                                  const Scheme& scheme, int jobs, int threads,
                                  const OnFinished& on_finished);

/// Runs a sweep's points elsewhere instead of run_points here: the MPI farm of rank 0
/// (verification/mpi_farm.hpp). Same contract as run_points, without the records returned.
struct PointFarm {
  std::string where;  ///< for the log, e.g. "2 MPI worker ranks, 1 thread per run"
  std::function<void(const Case&, std::span<const SweepPoint>, const OnFinished&)> run;
};

/// A rough cost of a point for ordering work, largest first: elements x resolution / cfl
/// (elements x steps, the step count scaling as resolution / cfl).
double estimated_cost(const Case& c, const SweepPoint& point);

/// FNV-1a 64 of the final state's arrays (coordinates, velocities, masses, densities, internal
/// energies, pressures, smoothing lengths, ids, in that order), as 16 hex digits: equal hashes
/// mean bit-identical states (on one platform).
std::string state_hash(const Snapshot& s);

/// Hardware threads of this machine (at least 1).
int hardware_cores();

/// OpenMP threads for each run when `jobs` run at once: 1 if jobs > 1 (jobs x threads <=
/// cores), else OpenMP's maximum (OMP_NUM_THREADS when set, else the cores). A family runs
/// small runs on one thread whatever this says (min_elements_for_threads).
int threads_per_run(int jobs);

}  // namespace hydro::verification
