#pragma once
// The exact Riemann solver of Toro 2009, chapter 4: Newton-Raphson on the pressure function
// from Toro's adaptive initial guess (exact.cpp); star densities, waves and samples on the
// exact wave curves.
#include <string_view>

#include "solver/riemann/detail.hpp"

namespace hydro::riemann {

struct Exact : detail::OnWaveCurves<Exact> {
  static constexpr std::string_view name = "exact";
  /// p* and u* of a problem without vacuum; NumericalFailure if Newton does not converge.
  static Contact contact(const IdealGas& gas, const State& left, const State& right,
                         const detail::SoundSpeeds& a);
};

}  // namespace hydro::riemann
