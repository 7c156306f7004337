#pragma once
// The two-rarefaction Riemann solver, Toro 2009 section 9.4.1 (approximate.cpp): exact when
// both waves are rarefactions; sampled on the exact wave curves.
#include <string_view>

#include "solver/riemann/detail.hpp"

namespace hydro::riemann {

struct Trrs : detail::OnWaveCurves<Trrs> {
  static constexpr std::string_view name = "trrs";
  /// p* (Toro 9.32) and u* (9.33) of a problem without vacuum.
  static Contact contact(const IdealGas& gas, const State& left, const State& right,
                         const detail::SoundSpeeds& a);
};

}  // namespace hydro::riemann
