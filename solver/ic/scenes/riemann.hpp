#pragma once
// Two uniform states separated by a plane x_axis = x0, or by a circle (sphere) of `radius`
// about the box centre when `circular` (left = inside): shock tubes and their 2D/3D kin.
// Particles: equal masses, one cubic lattice (or glass) per state (ic::riemann), optionally with
// the planar jump smoothed (`smoothing`, which a discrete start from a sharp jump needs to avoid
// the start-up pulse of docs/startup-2026-12-21.md).
#include <string_view>

#include "solver/gas/gas_state.hpp"
#include "solver/setting.hpp"
#include "solver/snapshot.hpp"

namespace hydro {

struct Scene;

struct RiemannIC {
  static constexpr std::string_view name = "riemann";
  int axis = 0;
  double x0 = 0.5;
  bool circular = false;
  double radius = 0.25;
  double smoothing = 0;  ///< planar, particles: logistic width in the denser side's spacings
  GasState left, right;

  template <class K>
  void keys(K& k) {
    const auto& s = k.scene();
    k.integer(axis, {"axis", "the axis normal to the discontinuity (0 = x)",
                     range::in(0, s.dimension - 1)});
    k.boolean(circular, {"circular", "left state inside a circle/sphere at the box centre"});
    if (k.applies(circular)) k.real(radius, {"radius", "circular: its radius", range::positive()});
    if (k.applies(!circular)) {
      k.real(x0, {"x0", "position of the discontinuity along the axis",
                  range::in(0, s.box[static_cast<std::size_t>(axis)])});
      k.real(smoothing,
             {"smoothing",
              "particle methods: the jump's density, pressure and velocity as a logistic step "
              "1 / (1 + exp(-(x - x0) / w)) of width w = smoothing x the denser state's spacing "
              "along the axis, particles spaced to its density (0: sharp); grid methods start "
              "from the sharp jump's cell averages",
              range::in(0, 100)});
    }
    k.table(left, {"left", "gas state on the low side (inside when circular)", {}, true});
    k.table(right, {"right", "gas state on the high side", {}, true});
  }

  GasState state_at(const Setting& s, const Point& x, double) const {
    if (!circular) return x[static_cast<std::size_t>(axis)] < x0 ? left : right;
    double d2 = 0;
    for (int d = 0; d < s.dimension; ++d) {
      const double dx = x[static_cast<std::size_t>(d)] - 0.5 * s.box[static_cast<std::size_t>(d)];
      d2 += dx * dx;
    }
    return d2 < radius * radius ? left : right;
  }

  /// Its own equal-mass particles (ic.cpp): a lattice per state, or (Scene::arrangement glass,
  /// planar and sharp) a glass per state.
  Snapshot particles(const Scene& s, int resolution) const;
};

}  // namespace hydro
