#pragma once
// The meshless Godunov methods mfv and mfm (Hopkins 2015) of the harness. The scheme is
// scheme.hpp, the time loop simulation.hpp (on the shared particle loop and driver).
#include "solver/run_config.hpp"

namespace hydro::meshless {

/// Runs one MFV or MFM simulation of `config` to scene.t_end, dispatching dimension and
/// kernel once. Bad input -> Error; numerical failure -> status unstable with a reason.
RunResult run(const RunConfig& config);

/// The name and parameters of the formulation `config` runs (for results.json).
void describe(const RunConfig& config, RunResult& result);

}  // namespace hydro::meshless
