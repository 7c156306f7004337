#pragma once
// Noh's implosion (Noh 1987, section 4): a uniform gas rho0 streaming with speed u0 towards
// `centre` (plane, axis or point by dimension), pressure p0 (the problem's zero, made tiny).
#include <string_view>

#include "solver/gas/gas_state.hpp"
#include "solver/ic/scenes/radial.hpp"
#include "solver/setting.hpp"

namespace hydro {

struct NohIC {
  static constexpr std::string_view name = "noh";
  double rho0 = 1;
  double u0 = 1;
  double p0 = 1e-6;
  Point centre{0, 0, 0};

  template <class K>
  void keys(K& k) {
    k.real(rho0, {"rho0", "inflow density", range::positive()});
    k.real(u0, {"u0", "inflow speed towards the centre", range::positive()});
    k.real(p0, {"p0", "pressure (the cold gas's 0)", range::positive()});
    k.point(centre, {"centre", "implosion centre, one number or one per axis"});
  }

  GasState state_at(const Setting& s, const Point& x, double) const {
    Point unit{};
    ic::radial(s.dimension, x, centre, unit);
    return {rho0, {-u0 * unit[0], -u0 * unit[1], -u0 * unit[2]}, p0};
  }
};

}  // namespace hydro
