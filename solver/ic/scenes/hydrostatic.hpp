#pragma once
// An isothermal atmosphere at rest: rho = rho0 exp(-d / H), p = p0 exp(-d / H), H = p0 /
// (rho0 g), with d = x_axis - y0 (a constant gravity g to -axis) or, `mirrored`, d =
// |x_axis - y0| (the two halves of a radial field pointing to y0). Hydrostatic: dp/dd = -rho g.
#include <cmath>
#include <string_view>

#include "solver/gas/gas_state.hpp"
#include "solver/ic/profile.hpp"
#include "solver/setting.hpp"

namespace hydro {

struct HydrostaticIC {
  static constexpr std::string_view name = "hydrostatic";
  int axis = 1;
  double g = 1;
  double rho0 = 1;
  double p0 = 1;
  double y0 = 0;
  bool mirrored = false;

  template <class K>
  void keys(K& k) {
    const auto& s = k.scene();
    k.set_default(axis, s.dimension - 1);
    k.integer(axis,
              {"axis", "the vertical", range::in(0, s.dimension - 1), false, "<dimension - 1>"});
    k.real(g, {"g", "gravity towards -axis (or y0)", range::positive()});
    k.real(rho0, {"rho0", "density at y0", range::positive()});
    k.real(p0, {"p0", "pressure at y0", range::positive()});
    k.real(y0, {"y0", "reference height"});
    k.boolean(mirrored, {"mirrored", "d = |x - y0| (a radial field towards y0) instead of x - y0"});
  }

  GasState state_at(const Setting&, const Point& x, double) const {
    const double d = mirrored ? std::abs(x[axis] - y0) : x[axis] - y0;
    const double f = std::exp(-d * rho0 * g / p0);
    return {rho0 * f, {0, 0, 0}, p0 * f};
  }

  ic::MassProfile mass_profile(const Setting&) const {
    // rho = rho0 exp(-d / H); G is an antiderivative of exp(-d(t) / H), continuous at y0.
    const double H = p0 / (rho0 * g), y = y0, rho = rho0;
    const bool m = mirrored;
    auto G = [=](double t) {
      if (m && t < y) return H * std::exp((t - y) / H);
      return (m ? 2 * H : 0) - H * std::exp(-(t - y) / H);
    };
    return {axis, [=](double x) { return rho * (G(x) - G(0)); }};
  }
};

}  // namespace hydro
