#pragma once
// The Gresho-Chan vortex (Liska & Wendroff 2003, section 4.4) about `centre` in the x-y plane:
// v_phi = 5r, 2 - 5r, 0 for r < 0.2, < 0.4, beyond, and the balancing pressure about p0 at the
// centre (for rho0 = 1; rho0 scales the pressure's rise).
#include <cmath>
#include <string_view>

#include "solver/gas/gas_state.hpp"
#include "solver/keys.hpp"
#include "solver/setting.hpp"

namespace hydro {

struct GreshoIC {
  static constexpr std::string_view name = "gresho";
  double rho0 = 1;
  double p0 = 5;
  Point centre{0.5, 0.5, 0};

  template <class K>
  void keys(K& k) {
    const auto& s = k.scene();
    k.check(s.dimension == 2, "type", "gresho needs dimension = 2");
    k.real(rho0, {"rho0", "density", range::positive()});
    // The lowest pressure is p0 at the centre (p grows outwards).
    k.real(p0, {"p0", "pressure at the vortex centre", range::positive()});
    k.set_default(centre, Point{0.5 * s.box[0], 0.5 * s.box[1], 0});
    k.point(centre, {"centre", "vortex centre [x, y]", {}, false, "<box centre>"});
  }

  static double v_phi(double r) { return r < 0.2 ? 5 * r : r < 0.4 ? 2 - 5 * r : 0; }
  /// p(r) - p0 for rho0 = 1.
  static double pressure_rise(double r) {
    if (r < 0.2) return 12.5 * r * r;
    if (r < 0.4) return 4 + 12.5 * r * r - 20 * r + 4 * std::log(5 * r);
    return -2 + 4 * std::log(2.0);
  }

  GasState state_at(const Setting&, const Point& x, double) const {
    const double dx = x[0] - centre[0], dy = x[1] - centre[1];
    const double r = std::hypot(dx, dy);
    const double c = r > 0 ? v_phi(r) / r : 0;
    return {rho0, {-c * dy, c * dx, 0}, p0 + rho0 * pressure_rise(r)};
  }
};

}  // namespace hydro
