#pragma once
// What the harness keeps of one finished run: its configuration, status, cost and errors.
#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "verification/case.hpp"

namespace hydro::verification {

/// Volume-weighted error norms of one field (definitions in measures.hpp).
struct Norms {
  double L1 = 0;
  double L2 = 0;
  double Linf = 0;

  double get(Norm n) const { return n == Norm::L1 ? L1 : n == Norm::L2 ? L2 : Linf; }
};

struct RunRecord {
  MethodChoice choice;
  std::string id;
  Status status = Status::ok;
  std::string reason;
  long steps = 0;
  long long element_steps = 0;  ///< particle-steps or cell-steps
  double wall_s = 0;
  double cpu_s = 0;
  double peak_rss_mb = 0;       ///< the process's peak resident set (shared with other jobs)
  std::size_t state_bytes = 0;  ///< bytes of the final snapshot's arrays
  std::size_t particles = 0;    ///< particles or cells of the final state
  std::string state_hash;       ///< runner.hpp state_hash() of the final state
  std::map<Field, Norms> errors;
  /// (front of the run - front of the reference) / (box / resolution), when measured.
  std::optional<double> front_offset_cells;
  /// The [series] measure (t, value) and the growth rate of ln(value), when the case has one.
  std::vector<std::pair<double, double>> series;
  std::optional<double> growth_rate;
  std::string snapshot;     ///< path of the final snapshot relative to the case folder, or ""
  bool reused = false;      ///< taken from a previous results.json
  std::string formulation;  ///< the scheme as run (RunResult::formulation), or ""
  std::vector<std::pair<std::string, double>> parameters;  ///< its parameters
  int rank = 0;  ///< the MPI rank that ran it (0 without MPI): the progress line's, not recorded

  /// CPU seconds per element-step (0 when no step was taken).
  double cost_per_element_step() const {
    return element_steps > 0 ? cpu_s / static_cast<double>(element_steps) : 0.0;
  }
};

}  // namespace hydro::verification
