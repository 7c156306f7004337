#pragma once
// The Sedov-Taylor point explosion: a uniform gas (rho0, background pressure p0, at rest)
// with the blast energy deposited as a Gaussian of width `radius` about `centre`:
//   p = p0 + (gamma - 1) E_dep exp(-r^2 / (2 radius^2)) / (2 pi radius^2)^(dim/2),
// E_dep = E in 2D and 3D and 2E in 1D (Kamm & Timmes 2007: the 1D E is per unit area on one
// side of the plane). Sampled at cell centres, the midpoint rule gives the deposited energy
// to a relative 2 exp(-2 pi^2 radius^2 / dx^2) (1e-8 at radius = dx); with `centre` in a
// corner and reflective walls through it, the box holds the 1/2^dim share of a full blast.
// With radius_cells > 0 the width is radius_cells times the run's spacing (cell size or mean
// particle spacing along x): the deposition shrinks with the resolution, so the runs converge
// to the point blast of the reference instead of to a blast of fixed finite width.
#include <cmath>
#include <numbers>
#include <string_view>

#include "solver/error.hpp"
#include "solver/gas/gas_state.hpp"
#include "solver/ic/scenes/radial.hpp"
#include "solver/setting.hpp"
#include "solver/snapshot.hpp"

namespace hydro {

struct SedovIC {
  static constexpr std::string_view name = "sedov";
  double rho0 = 1;
  double p0 = 1e-6;
  double energy = 1;
  double radius = 0.01;
  double radius_cells = 0;
  Point centre{0, 0, 0};

  template <class K>
  void keys(K& k) {
    k.real(rho0, {"rho0", "background density", range::positive()});
    k.real(p0, {"p0", "background pressure (the cold gas's 0)", range::positive()});
    k.real(energy, {"energy", "blast energy E (Kamm & Timmes: 1D per unit area on one side)",
                    range::positive()});
    k.real(radius_cells,
           {"radius_cells", "> 0: the width in cells (shrinks with resolution, replaces radius)",
            range::at_least(0)});
    if (k.applies(radius_cells == 0))
      k.real(radius,
             {"radius", "width of the Gaussian deposition (keep >= one cell: energy exact to 2e-8)",
              range::positive()});
    k.point(centre, {"centre", "blast centre, one number or one per axis"});
  }

  /// The deposition's width for a run of resolution length `spacing`.
  double width(double spacing) const { return radius_cells > 0 ? radius_cells * spacing : radius; }

  GasState state_at(const Setting& s, const Point& x, double spacing) const {
    Point unit{};
    const double r = ic::radial(s.dimension, x, centre, unit);
    if (radius_cells > 0 && !(spacing > 0))
      throw Error("initial condition: sedov radius_cells needs the run's spacing");
    const double s2 = width(spacing) * width(spacing);
    const double e_dep = s.dimension == 1 ? 2 * energy : energy;
    const double norm = std::pow(2 * std::numbers::pi * s2, 0.5 * s.dimension);
    return {rho0, {0, 0, 0}, p0 + (s.gamma - 1) * e_dep * std::exp(-r * r / (2 * s2)) / norm};
  }

  /// The blast energy inside the box: E_dep times the share of the Gaussian deposition that
  /// lies in it, prod_d [erf((L_d - c_d) / (sqrt 2 w)) + erf(c_d / (sqrt 2 w))] / 2, w the
  /// width for a run of mean particle spacing `spacing` (1/2^dim of E_dep with the centre in
  /// a corner).
  double box_energy(const Setting& s, double spacing) const {
    const double w = width(spacing);
    double share = 1;
    for (int d = 0; d < s.dimension; ++d)
      share *= 0.5 * (std::erf((s.box[d] - centre[d]) / (std::numbers::sqrt2 * w)) +
                      std::erf(centre[d] / (std::numbers::sqrt2 * w)));
    return (s.dimension == 1 ? 2 : 1) * energy * share;
  }

  /// Rescales the particles' excess pressure so that they carry box_energy exactly (ic.cpp).
  void finish_particles(const Setting& s, Snapshot& particles) const;
};

}  // namespace hydro
