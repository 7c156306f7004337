#pragma once
// Density-entropy SPH (Springel & Hernquist 2002) with signal-velocity artificial viscosity:
// the `sph` method of the harness. The scheme is scheme.hpp, the time loop simulation.hpp.
#include "solver/run_config.hpp"

namespace hydro::sph {

/// Runs one SPH simulation of `config` (method sph) to scene.t_end, dispatching dimension and
/// kernel once. Bad input -> Error; numerical failure -> status unstable with a reason.
RunResult run(const RunConfig& config);

/// The name and parameters of the formulation `config` runs (for results.json).
void describe(const RunConfig& config, RunResult& result);

}  // namespace hydro::sph
