#pragma once
// What a run gives back: its status, counters, final state and the scheme as run.
#include <string>
#include <utility>
#include <vector>
#include "solver/names.hpp"
#include "solver/snapshot.hpp"

namespace hydro {

enum class Status { ok, unstable, failed };
inline constexpr NameTable<Status, 3> status_names{
    {{"ok", Status::ok}, {"unstable", Status::unstable}, {"failed", Status::failed}}};

/// What a run gives back. Cost (wall, CPU, memory) is measured by the harness around run().
struct RunResult {
  Status status = Status::ok;
  std::string reason;  ///< for unstable/failed: what, where (particle/cell, position), when
  long steps = 0;
  long long element_steps = 0;  ///< particle-steps or cell-steps
  double child_cpu_s = 0;       ///< CPU seconds of the processes the run started (an outside code)
  Snapshot final;
  /// The scheme as run, for results.json: a name and its parameters (empty when a method
  /// does not fill them).
  std::string formulation;
  std::vector<std::pair<std::string, double>> parameters;
};

}  // namespace hydro
