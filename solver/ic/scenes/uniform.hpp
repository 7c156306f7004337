#pragma once
// A uniform gas: the state's keys are the [initial] table's own (initial.rho, initial.u...).
#include <string_view>

#include "solver/gas/gas_state.hpp"
#include "solver/setting.hpp"

namespace hydro {

struct UniformIC {
  static constexpr std::string_view name = "uniform";
  GasState state;

  template <class K>
  void keys(K& k) {
    state.keys(k);
  }

  GasState state_at(const Setting&, const Point&, double) const { return state; }
};

}  // namespace hydro
