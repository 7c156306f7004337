#pragma once
// The one sweep of the grid schemes (internal to solver/grid): a 1D line of cells along one
// axis, padded with ghost cells, is advanced by the conservative update
// U_i -= dt/dx (F_{i+1/2} - F_{i-1/2}) (Toro 2009, eq. 5.6). Every axis and every scheme uses
// it; schemes differ only in how they compute the face fluxes F (their fluxes() member).
#include <array>
#include <string>
#include <utility>
#include <vector>

#include "solver/scene.hpp"

namespace hydro::grid {

/// Ghost cells on each side of a line: enough for a slope (MUSCL, PWLIN) or an upwind jump
/// ratio (WAF) at the first interior face.
inline constexpr int kGhosts = 2;

/// A failure inside one line, at a line-local interior cell index (the driver adds the axis,
/// the global cell index, its position, the step and the time).
struct LineFailure {
  int cell = 0;
  std::string what;
};

/// A line of n interior cells at u[kGhosts .. kGhosts + n) and its n + 1 face fluxes (face f
/// lies between cells kGhosts + f - 1 and kGhosts + f).
template <class State>
struct Line {
  int n = 0;
  std::vector<State> u;
  std::vector<State> flux;

  void resize(int cells) {
    n = cells;
    u.resize(static_cast<std::size_t>(cells + 2 * kGhosts));
    flux.resize(static_cast<std::size_t>(cells + 1));
  }
};

/// Fills the ghost cells of `line` for boundary conditions bc[side] (side 0 = low): periodic
/// wrap, transmissive mirror copy (zero gradient), reflective mirror with the normal velocity
/// reversed by system.reflect (Toro 2009, section 6.3.3).
template <class System, class State>
void fill_ghosts(const System& system, const std::array<Boundary, 2>& bc, int axis,
                 Line<State>& line) {
  const int g = kGhosts, n = line.n;
  auto& u = line.u;
  for (int k = 0; k < g; ++k) {
    const std::size_t low = static_cast<std::size_t>(g - 1 - k);
    const std::size_t high = static_cast<std::size_t>(g + n + k);
    const std::size_t first = static_cast<std::size_t>(g + k);         // mirror of low ghost
    const std::size_t last = static_cast<std::size_t>(g + n - 1 - k);  // mirror of high ghost
    switch (bc[0]) {
      case Boundary::periodic:
        u[low] = u[last];
        break;
      case Boundary::transmissive:
        u[low] = u[first];
        break;
      case Boundary::reflective:
        u[low] = system.reflect(u[first], axis);
        break;
    }
    switch (bc[1]) {
      case Boundary::periodic:
        u[high] = u[first];
        break;
      case Boundary::transmissive:
        u[high] = u[last];
        break;
      case Boundary::reflective:
        u[high] = system.reflect(u[last], axis);
        break;
    }
  }
}

/// The face fluxes of a line by one scheme, behind one virtual call per line: the driver is
/// compiled once per system and dimension, and each scheme, with its Riemann solver and
/// limiter as types, once on its own (grid.cpp picks it once per run).
template <class State>
struct LineFluxes {
  virtual ~LineFluxes() = default;
  /// The n + 1 face fluxes of `line` (ghosts filled) for a step dt_dx = dt / dx along `axis`.
  virtual void fluxes(int axis, double dt_dx, Line<State>& line) = 0;
};

/// A scheme type (a struct with State and fluxes()) as LineFluxes.
template <class Scheme>
struct FluxesOf final : LineFluxes<typename Scheme::State> {
  explicit FluxesOf(Scheme s) : scheme(std::move(s)) {}
  void fluxes(int axis, double dt_dx, Line<typename Scheme::State>& line) override {
    scheme.fluxes(axis, dt_dx, line);
  }
  Scheme scheme;  ///< with its scratch: one per thread
};

/// Advances the interior of `line` (ghosts filled) by dt with the face fluxes of `scheme`
/// along `axis`; dt_dx = dt / dx.
template <class State>
void sweep(LineFluxes<State>& scheme, int axis, double dt_dx, Line<State>& line) {
  scheme.fluxes(axis, dt_dx, line);
  for (int i = 0; i < line.n; ++i) {
    const auto c = static_cast<std::size_t>(kGhosts + i);
    const auto f = static_cast<std::size_t>(i);
    line.u[c] -= dt_dx * (line.flux[f + 1] - line.flux[f]);
  }
}

}  // namespace hydro::grid
