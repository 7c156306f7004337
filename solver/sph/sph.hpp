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
      {{"sph", name, "density-entropy SPH (Springel & Hernquist 2002)", {.kernel = true}}}};
  using Options = SphOptions;
  /// Runs one SPH simulation of `config` to scene.t_end, dispatching dimension and kernel
  /// once. Bad input -> Error; numerical failure -> status unstable with a reason.
  static RunResult run(const RunConfig& config);
};

/// The name and parameters of the formulation `config` runs (for results.json).
void describe(const RunConfig& config, RunResult& result);

}  // namespace hydro::sph
