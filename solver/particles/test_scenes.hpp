#pragma once
// Scenes shared by the particle methods' tests and benchmarks: a uniform gas in a periodic
// box, and Sod's shock tube made periodic, with the L1 error of its density.
#include <cmath>
#include <string>

#include "solver/gas/ideal_gas.hpp"
#include "solver/kernels/by_name.hpp"
#include "solver/riemann/riemann.hpp"
#include "solver/run_config.hpp"

namespace hydro::particles::test_scenes {

/// A uniform gas (rho = 1, p = 1, gamma = 5/3) in the periodic unit box of `dim`, run by
/// `method` with `kernel` at its default eta.
inline RunConfig periodic(int dim, double t_end, int resolution, std::string method,
                          const std::string& kernel, double cfl) {
  RunConfig c;
  c.scene.dimension = dim;
  c.scene.gamma = 5.0 / 3.0;
  c.scene.t_end = t_end;
  for (auto& axis : c.scene.boundary) axis = {Boundary::periodic, Boundary::periodic};
  c.scene.initial = UniformIC{};
  c.choice.method = method;
  c.choice.kernel = kernel;
  c.choice.resolution = resolution;
  c.choice.eta = kernels::default_eta(kernel, dim);
  c.choice.cfl = cfl;
  c.choice.riemann = "hllc";
  return c;
}

/// Sod (1978) in the periodic box [0, 2) with the diaphragm at x = 1; the second interface
/// at x = 0 = 2 sends its waves no further than x = 0.24 and 1.65 by t = 0.2, so the single
/// Riemann problem's exact solution holds on [0.5, 1.5].
inline RunConfig sod(int resolution, std::string method, const std::string& kernel, double cfl) {
  RunConfig c = periodic(1, 0.2, resolution, method, kernel, cfl);
  c.scene.gamma = 1.4;
  c.scene.box = {2, 1, 1};
  RiemannIC r;
  r.x0 = 1;
  r.left = {1.0, {0, 0, 0}, 1.0};
  r.right = {0.125, {0, 0, 0}, 0.1};
  c.scene.initial = r;
  return c;
}

/// Mean |rho - rho_exact| over the particles of a sod() snapshot in [0.5, 1.5].
inline double sod_l1_rho(const Snapshot& s) {
  const IdealGas gas{1.4};
  const riemann::State left{1.0, 0, 1.0}, right{0.125, 0, 0.1};
  const auto star = riemann::solve<riemann::Exact>(gas, left, right);
  double sum = 0;
  int n = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double x = s.coordinates[i][0];
    if (x < 0.5 || x > 1.5) continue;
    const auto w = riemann::sample<riemann::Exact>(gas, left, right, star, (x - 1) / s.time);
    sum += std::abs(s.densities[i] - w.w.rho);
    ++n;
  }
  return sum / n;
}

}  // namespace hydro::particles::test_scenes
