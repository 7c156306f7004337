#pragma once
// The two-shock Riemann solver, Toro 2009 section 9.4.2 (approximate.cpp), linearised at
// p0 = max(0, PVRS); sampled on the exact wave curves.
#include <string_view>

#include "solver/riemann/detail.hpp"

namespace hydro::riemann {

struct Tsrs : detail::OnWaveCurves<Tsrs> {
  static constexpr std::string_view name = "tsrs";
  /// p* and u* (Toro 9.42) of a problem without vacuum; TRRS where the two-shock p* is not
  /// positive (strong rarefactions, where Toro's adaptive solver picks TRRS too).
  static Contact contact(const IdealGas& gas, const State& left, const State& right,
                         const detail::SoundSpeeds& a);
};

}  // namespace hydro::riemann
