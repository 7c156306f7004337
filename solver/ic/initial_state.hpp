#pragma once
// Initial conditions evaluated at a point, shared by the grid and the particle schemes: the
// gas state of a Riemann problem (planar along an axis, or circular), of uniform slabs, of a
// uniform gas, of the Sedov, Noh, Gresho, sound-wave and Kelvin-Helmholtz scenes (run.hpp documents
// each), and the scalar profile of the linear advection equation.
#include <array>

#include "solver/scene.hpp"

namespace hydro::ic {

/// Checks the scene's initial condition; throws Error naming the key (for example
/// `initial.left.p`) for a non-positive density, a negative pressure, an invalid profile, or a
/// scene the condition does not fit (Gresho and Kelvin-Helmholtz need dimension 2).
void validate(const Scene& scene);

/// The gas state at x (components beyond the scene's dimension are ignored) for every gas
/// initial condition. A circular Riemann problem is centred on the box centre, its `left`
/// state inside the radius. Throws Error for an advection initial condition.
/// `spacing` is the run's resolution length along x (cell size, or mean particle spacing),
/// needed by conditions sized in resolution elements (SedovIC::radius_cells; Error if 0).
GasState gas_state_at(const Scene& scene, const std::array<double, 3>& x, double spacing = 0);

/// The exact solution q(x - a t) of q_t + a q_x = 0 on the periodic interval [0, length) with
/// the profile of `ic` centred at length / 2: sine base + amplitude (1 + sin(2 pi x / L)) / 2,
/// gaussian base + amplitude exp(-d^2 / (2 width^2)) with d the periodic distance to the
/// centre, square base + amplitude for |d| < width.
double advection_value(const AdvectionIC& ic, double x, double length, double t = 0);

}  // namespace hydro::ic
