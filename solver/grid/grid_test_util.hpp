#pragma once
// Helpers shared by the grid tests: scenes, the exact Sod solution and error norms.
#include <cmath>
#include <span>
#include <vector>

#include "solver/grid/grid.hpp"
#include "solver/riemann/riemann.hpp"

namespace hydro::grid::testing {

/// A 1D Riemann problem in [0, 1] with the discontinuity at 0.5 (Sod 1978 by default).
inline RunConfig riemann_config(std::string method, std::string solver, std::string limiter,
                                int resolution, GasState left = {1.0, {0, 0, 0}, 1.0},
                                GasState right = {0.125, {0, 0, 0}, 0.1}, double t_end = 0.2) {
  RunConfig c;
  c.scene.dimension = 1;
  c.scene.gamma = 1.4;
  c.scene.t_end = t_end;
  for (auto& axis : c.scene.boundary) axis = {Boundary::transmissive, Boundary::transmissive};
  RiemannIC ic;
  ic.left = left;
  ic.right = right;
  c.scene.initial = ic;
  c.choice.method = method;
  c.choice.riemann = solver;
  c.choice.limiter = limiter;
  c.choice.resolution = resolution;
  c.choice.cfl = 0.8;
  return c;
}

/// The mean absolute density error against the exact Riemann solution (riemann::solve and
/// riemann::sample with the exact solver) of the 1D problem of `config`.
inline double riemann_l1_rho(const RunConfig& config, const Snapshot& s) {
  const auto& ic = std::get<RiemannIC>(config.scene.initial);
  const IdealGas gas{config.scene.gamma};
  const riemann::State l{ic.left.rho, ic.left.v[0], ic.left.p};
  const riemann::State r{ic.right.rho, ic.right.v[0], ic.right.p};
  const riemann::Star star = riemann::solve<riemann::Exact>(gas, l, r);
  double sum = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double xi = (s.coordinates[i][0] - ic.x0) / s.time;
    sum += std::abs(s.densities[i] - riemann::sample<riemann::Exact>(gas, l, r, star, xi).w.rho);
  }
  return sum / static_cast<double>(s.size());
}

/// Least-squares slope of -log(error) against log(resolution): the measured order.
inline double order(std::span<const int> n, std::span<const double> error) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const double x = std::log(static_cast<double>(n[i])), y = -std::log(error[i]);
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  const double k = static_cast<double>(n.size());
  return (k * sxy - sx * sy) / (k * sxx - sx * sx);
}

}  // namespace hydro::grid::testing
