#pragma once
// What a simulation takes: the scene of a case plus one sweep point and its limits. The
// harness builds RunConfigs from case files; each method family implements run().
#include <functional>
#include "solver/method.hpp"
#include "solver/result.hpp"
#include "solver/scene.hpp"
#include "solver/snapshot.hpp"

namespace hydro {

struct RunConfig {
  Scene scene;
  MethodChoice choice;
  RunLimits limits;
  int threads = 1;  ///< OpenMP threads inside the run
  /// Called with the state at each of scene.output_times the run reaches (may be empty): the
  /// harness measures it there, so a run keeps no states.
  std::function<void(const Snapshot&)> observe;
};

/// What every method checks before it runs (family run entries call it first): the scene
/// (keys::validate of its declaration), cfl in (0, 1], resolution >= 2, and a method of this
/// build whose equations are the scene's. Error naming the key or the method.
void validate(const RunConfig& config);

}  // namespace hydro
