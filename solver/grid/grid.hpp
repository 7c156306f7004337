#pragma once
// The grid family: finite-volume baselines on a uniform grid, the Euler solvers grid-godunov,
// grid-waf, grid-muscl and the linear advection solvers advection-pwconst, -pwlin, -waf.
#include <array>
#include <string_view>

#include "solver/family.hpp"
#include "solver/run_config.hpp"

namespace hydro::grid {

struct Family {
  static constexpr std::string_view name = "grid";
  static constexpr std::string_view description =
      "finite-volume baselines on a uniform grid, dimensionally split";
  static constexpr std::array<MethodInfo, 6> methods{
      {{"grid-godunov", name, "Godunov's first-order upwind scheme", {.riemann = true}},
       {"grid-waf", name, "Toro's weighted average flux", {.riemann = true, .limiter = true}},
       {"grid-muscl", name, "MUSCL-Hancock", {.riemann = true, .limiter = true}},
       {"advection-pwconst", name, "upwind advection", {}, Equations::advection},
       {"advection-pwlin",
        name,
        "piecewise-linear advection",
        {.limiter = true},
        Equations::advection},
       {"advection-waf", name, "WAF advection", {.limiter = true}, Equations::advection}}};
  /// Peak memory per cell in 1D, 2D, 3D (MUSCL-Hancock; see sph::Family).
  static constexpr std::array<double, 3> bytes_per_element{320, 320, 320};
  /// Cells from which a run uses its OpenMP threads: 2 threads were slower at 64^2 cells
  /// and 1.45x faster at 256^2 (2D MUSCL-Hancock, docs/hardening-2026-12-18.md).
  static constexpr double min_elements_for_threads = 30000;
  using Options = NoOptions;
  /// Runs one grid simulation of `config` to scene.t_end. Numerical failures end the run
  /// with status unstable and a reason.
  static RunResult run(const RunConfig& config);
};

}  // namespace hydro::grid
