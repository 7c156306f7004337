#pragma once
// The meshless family: the Godunov methods mfv and mfm of Hopkins 2015. The scheme is
// scheme.hpp, the time loop simulation.hpp (on the shared particle loop and driver).
#include <array>
#include <string_view>

#include "solver/family.hpp"
#include "solver/meshless/options.hpp"
#include "solver/run_config.hpp"

namespace hydro::meshless {

struct Family {
  static constexpr std::string_view name = "meshless";
  static constexpr std::string_view description =
      "meshless finite volume and finite mass (Hopkins 2015)";
  static constexpr Axes axes{.kernel = true, .riemann = true, .limiter = true};
  // MFV's 3D default: on a 3D glass at rest (uniform-3d) its round-off grows to O(1) at
  // CFL 0.8 and starts growing at 0.7; 0.4-0.6 stay at round-off (docs/3d-2026-12-24.md).
  static constexpr std::array<MethodInfo, 2> methods{
      {{"mfv",
        name,
        "meshless finite volume: mass flows through the faces",
        axes,
        Equations::euler,
        true,
        {0.8, 0.8, 0.5}},
       {"mfm", name, "meshless finite mass: the faces move with the contact", axes,
        Equations::euler, true}}};
  /// Peak memory per particle in 1D, 2D, 3D at the default eta (MFM, cubic spline; see sph).
  static constexpr std::array<double, 3> bytes_per_element{1200, 4200, 18000};
  static constexpr double min_elements_for_threads = 2000;  ///< as sph::Family
  using Options = MeshlessOptions;
  /// Runs one MFV or MFM simulation of `config` to scene.t_end, dispatching dimension and
  /// kernel once. Bad input -> Error; numerical failure -> status unstable with a reason.
  static RunResult run(const RunConfig& config);
};

/// The name and parameters of the formulation `config` runs (for results.json).
void describe(const RunConfig& config, RunResult& result);

}  // namespace hydro::meshless
