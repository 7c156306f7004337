#pragma once
// Uniform slabs along `axis`: states[k] between interfaces[k - 1] and interfaces[k] (the box
// faces at the ends), for problems of more than two states, e.g. the interacting blast waves
// of Woodward & Colella 1984 (JCP 54, 115, section IVa).
#include <algorithm>
#include <string>
#include <string_view>
#include <vector>

#include "solver/error.hpp"
#include "solver/gas/gas_state.hpp"
#include "solver/setting.hpp"

namespace hydro {

struct PiecewiseIC {
  static constexpr std::string_view name = "piecewise";
  int axis = 0;
  std::vector<double> interfaces;  ///< increasing, inside the box
  std::vector<GasState> states;    ///< interfaces.size() + 1 states, from low to high

  template <class K>
  void keys(K& k) {
    const auto& s = k.scene();
    k.integer(axis, {"axis", "the axis across the slabs (0 = x)", range::in(0, s.dimension - 1)});
    k.list(interfaces, {"interfaces", "positions of the interfaces along the axis, increasing",
                        range::in_open(0, s.box[static_cast<std::size_t>(axis)]), true});
    k.check(std::is_sorted(interfaces.begin(), interfaces.end()) &&
                std::adjacent_find(interfaces.begin(), interfaces.end()) == interfaces.end(),
            "interfaces", "must increase");
    k.tables(states,
             {"states", "gas states, one more than interfaces, from low to high", {}, true});
    k.check(states.size() == interfaces.size() + 1, "states",
            "expected " + std::to_string(interfaces.size() + 1) +
                " states (one more than interfaces), got " + std::to_string(states.size()));
  }

  GasState state_at(const Setting&, const Point& x, double) const {
    const auto slab =
        std::upper_bound(interfaces.begin(), interfaces.end(), x[static_cast<std::size_t>(axis)]);
    return states[static_cast<std::size_t>(slab - interfaces.begin())];
  }

  /// Equal-mass particles sample one density only.
  void check_particles(const Setting&) const {
    for (const GasState& state : states)
      if (state.rho != states.front().rho)
        throw Error(
            "initial.states: particles of a piecewise scene sample one density (the slabs' "
            "densities differ; use riemann for two states of equal-mass particles)");
  }
};

}  // namespace hydro
