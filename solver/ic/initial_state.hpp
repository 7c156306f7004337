#pragma once
// Initial conditions evaluated at a point, shared by the grid and the particle schemes: the
// gas state of the scene's initial condition (each scene of ic/scenes.hpp gives its own).
#include <array>

#include "solver/scene.hpp"

namespace hydro::ic {

/// The gas state at x (components beyond the scene's dimension are ignored) for every gas
/// initial condition. `spacing` is the run's resolution length along x (cell size, or mean
/// particle spacing), needed by conditions sized in resolution elements
/// (SedovIC::radius_cells; Error if 0). Throws Error for an advection initial condition.
GasState gas_state_at(const Scene& scene, const Point& x, double spacing = 0);

}  // namespace hydro::ic
