#pragma once
// What a simulation takes: the scene of a case plus one sweep point and its limits. The
// harness builds RunConfigs from case files; each method family implements run().
#include <array>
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

/// The particles a particle method starts from: scene.particles when the scene has them (an
/// IC file, or hydro run --ic), else those ic::from_scene places at the point's resolution;
/// with scene.heat = energy without their pressures, so that each keeps its u.
Snapshot initial_particles(const RunConfig& config);

/// Cells or particles of a run, estimated before it allocates anything: `resolution` along
/// the first axis and the same spacing along the others (as double: n^D may overflow int).
double estimated_elements(const RunConfig& config);

/// Error before a run allocates when its estimated peak memory (estimated_elements times
/// `bytes_per_element[dimension - 1]`, its family's measured figure, scaled by (eta /
/// default eta)^D for particle methods) exceeds limits.memory_mb, or its elements exceed
/// 2^31 (the index range). The message gives the estimate.
void check_memory(const RunConfig& config, const std::array<double, 3>& bytes_per_element);

}  // namespace hydro
