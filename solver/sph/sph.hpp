#pragma once
// The sph family: density-entropy SPH (Springel & Hernquist 2002) with signal-velocity
// artificial viscosity. The scheme is scheme.hpp, the time loop simulation.hpp.
#include <array>
#include <string_view>

#include "solver/family.hpp"
#include "solver/run_config.hpp"
#include "solver/sph/options.hpp"

namespace hydro::sph {

struct Family {
  static constexpr std::string_view name = "sph";
  static constexpr std::string_view description =
      "density-entropy SPH with grad-h terms and signal-velocity viscosity";
  static constexpr std::array<MethodInfo, 1> methods{
      {{"sph",
        name,
        "density-entropy SPH (Springel & Hernquist 2002)",
        {.kernel = true},
        Equations::euler,
        true}}};
  /// Peak memory per particle in 1D, 2D, 3D at the default eta (cubic spline, lattice, one
  /// thread; docs/hardening-2026-12-18.md), for the estimate before a run (check_memory).
  static constexpr std::array<double, 3> bytes_per_element{800, 2100, 8300};
  /// Elements from which a run uses its OpenMP threads: measured on 2 cores, 2D Sod, 2
  /// threads were 1.4x faster at 4,500 particles (docs/hardening-2026-12-18.md).
  static constexpr double min_elements_for_threads = 2000;
  using Options = SphOptions;
  /// Runs one SPH simulation of `config` to scene.t_end, dispatching dimension and kernel
  /// once. Bad input -> Error; numerical failure -> status unstable with a reason.
  static RunResult run(const RunConfig& config);
};

/// The name and parameters of the formulation `config` runs (for results.json).
void describe(const RunConfig& config, RunResult& result);

}  // namespace hydro::sph
