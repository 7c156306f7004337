#pragma once
// One sweep point: the method and its parameters, and the safety limits of a run.
#include <any>
#include <string>

#include "solver/keys.hpp"

namespace hydro {

/// One sweep point: the method and its parameters. The names are those of the lists: the
/// methods of families.hpp, riemann/riemann.hpp's AllSolvers, reconstruction/limiters.hpp's
/// AllLimiters, kernels/kernels.hpp's AllKernels.
struct MethodChoice {
  std::string method = "grid-muscl";
  std::string riemann = "hllc";     ///< riemann/riemann.hpp AllSolvers
  std::string limiter = "vanleer";  ///< reconstruction/limiters.hpp AllLimiters
  std::string kernel = "cubic-spline";
  double eta = 1.2348;
  int resolution = 100;  ///< cells or particles along the first axis
  double cfl = 0.8;
  /// The options of the method's family (its Family::Options; family.hpp family_options):
  /// empty for the defaults.
  std::any options;
};

/// Safety limits of one run, so that no run hangs.
struct RunLimits {
  long max_steps = 10'000'000;
  double wall_seconds = 600;
  double min_dt_fraction = 1e-8;  ///< dt below this fraction of the first dt is a collapse
  double memory_mb = 0;           ///< estimated peak memory of a run; 0: half the machine's

  template <class K>
  void keys(K& k) {
    k.real(wall_seconds,
           {"wall_seconds", "per run: wall time after which it fails", range::positive()});
    k.integer(max_steps, {"max_steps",
                          "per run: steps after which it fails (a run whose first step "
                          "predicts more fails at once)",
                          range::at_least(1)});
    k.real(min_dt_fraction,
           {"min_dt_fraction", "per run: dt below this times the first dt = collapse",
            range::in_open(0, 1)});
    k.real(memory_mb,
           {"memory_mb",
            "per run: refuse to start when its estimated memory exceeds this many MB (0: half "
            "the machine's memory)",
            range::at_least(0)});
  }
};

}  // namespace hydro
