#pragma once
// Finite-volume baselines on a uniform grid: the Euler solvers grid-godunov, grid-waf,
// grid-muscl and the linear advection solvers advection-pwconst, -pwlin, -waf.
#include "solver/run_config.hpp"

namespace hydro::grid {

/// Runs one grid simulation of `config` (its method must be a grid or advection method) to
/// scene.t_end. Numerical failures end the run with status unstable and a reason.
RunResult run(const RunConfig& config);

}  // namespace hydro::grid
