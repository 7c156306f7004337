#pragma once
// The HLLC approximate Riemann solver, Toro 2009, chapter 10. Wave speeds: Toro's
// pressure-based estimate (10.59)-(10.61), with p* from Toro's adaptive non-iterative solver
// (9.5.1): PVRS (9.20) wherever the pressure ratio is below 2 and PVRS is bracketed by the
// data, TRRS/TSRS otherwise. PVRS alone (10.67) fails on Toro's test 5: it gives p* = 781
// against the exact 1692, and then S_L = 6.50 > S_R = 6.37 and a negative star density.
// Where both waves are shocks, p* is refined to the exact root of the two-shock function
// (Toro 4.5 with both shock branches): TSRS linearises at p0 = PVRS, which for cold gas is
// far below p*, and on two cold streams colliding at speed 2 (p = 1e-6, gamma 5/3) it gave
// p* = 0.042 against the exact 1.33, hence S_L = 0.76 > S_R = -0.76 (Noh's wall). With the
// exact p* the HLLC star state of an isolated shock is exact (its speeds are the shock's).
// Contact speed S* from Toro (10.37), so that the left and right star pressures (10.36)
// agree. Problems with vacuum take the exact vacuum solution (no iteration is needed
// there), as SWIFT's HLLC does.
#include <string_view>

#include "solver/riemann/detail.hpp"

namespace hydro::riemann {

struct Hllc {
  static constexpr std::string_view name = "hllc";
  /// p* (10.36) and S* (10.37) of a problem without vacuum.
  static Contact contact(const IdealGas& gas, const State& left, const State& right,
                         const detail::SoundSpeeds& a);
  /// The HLLC star of a problem without vacuum, its densities from its wave speeds (10.39).
  static Star star(const IdealGas& gas, const State& left, const State& right,
                   const detail::SoundSpeeds& a);
  /// The HLLC approximate solution at xi (Toro 10.4, eq. 10.39); a vacuum star samples the
  /// exact vacuum solution.
  static Sample sample(const IdealGas& gas, const State& left, const State& right, const Star& star,
                       double xi);
  /// The HLLC flux (Toro 10.38) on checked states, from the same wave speeds as star()
  /// without building a Star; with vacuum the exact solution's flux.
  static Flux flux(const IdealGas& gas, const State& left, const State& right);
};

}  // namespace hydro::riemann
