#pragma once
// Pieces shared by the Riemann solvers (internal to solver/riemann): the exact wave curves of
// Toro 2009 chapter 4, the vacuum solution (Toro 4.6), the PVRS estimate, the physical flux,
// and OnWaveCurves, which completes a solver that gives only p* and u*. One place for each,
// so that no solver carries its own copy. The tests and
// estimates every HLLC flux needs (sound speeds, vacuum test, PVRS, the adaptive choice) are
// inline here so that the solvers inline them; the pow-based TRRS/TSRS estimates are not.
#include <algorithm>
#include <cmath>

#include "solver/error.hpp"
#include "solver/riemann/state.hpp"

namespace hydro::riemann::detail {

/// A vacuum state has zero density (and, by check_states, zero pressure).
inline bool is_vacuum(const State& w) {
  return w.rho == 0;
}

/// A state check_states() accepts: finite, with rho > 0 and p > 0, or rho == p == 0.
inline bool acceptable(const State& w) {
  return std::isfinite(w.rho) && std::isfinite(w.u) && std::isfinite(w.p) &&
         ((w.rho > 0 && w.p > 0) || (w.rho == 0 && w.p == 0));
}
/// Throws the Error that check_states() raises for these inputs (riemann.cpp).
[[noreturn]] void reject_states(const IdealGas& gas, const State& left, const State& right);
/// Throws Error unless gamma > 1 and both states are physical: finite, rho >= 0, p >= 0,
/// and p > 0 where rho > 0 (a gas with sound speed), p == 0 where rho == 0 (vacuum). The
/// common case is inline: it runs for every face of the particle schemes.
inline void check_states(const IdealGas& gas, const State& left, const State& right) {
  if (gas.gamma > 1 && std::isfinite(gas.gamma) && acceptable(left) && acceptable(right)) return;
  reject_states(gas, left, right);
}

/// The sound speeds of both sides (zero for a vacuum side), computed once per problem and
/// passed to the vacuum test and the pressure estimates.
struct SoundSpeeds {
  double left = 0;
  double right = 0;
};
inline SoundSpeeds sound_speeds(const IdealGas& gas, const State& left, const State& right) {
  return {is_vacuum(left) ? 0.0 : gas.sound_speed(left.rho, left.p),
          is_vacuum(right) ? 0.0 : gas.sound_speed(right.rho, right.p)};
}

/// True when the solution contains vacuum: one side is vacuum initially, or the
/// pressure-positivity condition Toro (4.40), 2(aL + aR)/(gamma - 1) > uR - uL, fails
/// (written without the division; gamma > 1).
inline bool has_vacuum(const IdealGas& gas, const State& left, const State& right,
                       const SoundSpeeds& a) {
  if (is_vacuum(left) || is_vacuum(right)) return true;
  return 2 * (a.left + a.right) <= (gas.gamma - 1) * (right.u - left.u);
}

/// The exact solution of a problem with vacuum (Toro 4.6, eqs. 4.76-4.83): no iteration.
Star vacuum_star(const IdealGas& gas, const State& left, const State& right);

/// Completes a star state (p, u) by the exact wave curves: densities next to the contact
/// (Toro 4.50, 4.53 for shocks, 4.54, 4.61 for rarefactions) and wave speeds (4.52, 4.55,
/// 4.59, 4.62, 4.64, 4.65).
Star star_on_wave_curves(const IdealGas& gas, const State& left, const State& right, double p,
                         double u);

/// Samples the solution made of exact wave curves around `star` at xi = x / t (Toro 4.5,
/// with the vacuum patterns of 4.6). Vacuum samples are rho = u = p = 0.
Sample sample_wave_curves(const IdealGas& gas, const State& left, const State& right,
                          const Star& star, double xi);

/// Primitive-variable linearised (PVRS) pressure estimate, Toro (9.20); may be negative.
inline double pvrs_pressure(const State& left, const State& right, const SoundSpeeds& a) {
  return 0.5 * (left.p + right.p) -
         0.125 * (right.u - left.u) * (left.rho + right.rho) * (a.left + a.right);
}
/// Two-rarefaction (TRRS) pressure, Toro (9.32); positive when has_vacuum() is false.
double trrs_pressure(const IdealGas& gas, const State& left, const State& right,
                     const SoundSpeeds& a);
/// Two-shock (TSRS) pressure, Toro (9.42) with p0 = max(0, PVRS); may be non-positive.
double tsrs_pressure(const IdealGas& gas, const State& left, const State& right,
                     const SoundSpeeds& a);
/// TRRS or TSRS, the branch of adaptive_pressure() away from PVRS (approximate.cpp).
double adaptive_nonlinear_pressure(const IdealGas& gas, const State& left, const State& right,
                                   const SoundSpeeds& a, double p_pvrs);
/// The exact p* of a problem whose waves are both shocks (p* > both data pressures): the root
/// of Toro's (4.5) with both shock branches, by Newton from p_start. p_start unchanged when
/// p_start is not above both pressures or the root is not (a rarefaction side) (exact.cpp).
double two_shock_pressure(const IdealGas& gas, const State& left, const State& right,
                          double p_start);
/// Toro's adaptive non-iterative star pressure (section 9.5.1, Q_user = 2): PVRS when the
/// pressure ratio is below 2 and PVRS lies between the data pressures, TRRS when PVRS is
/// below both (two rarefactions), TSRS otherwise (TRRS if TSRS is not positive). Positive
/// when has_vacuum() is false. The exact solver's starting guess and HLLC's p*. The PVRS
/// test is inline and costs no pow; only the other branches call TRRS or TSRS.
inline double adaptive_pressure(const IdealGas& gas, const State& left, const State& right,
                                const SoundSpeeds& a) {
  const double p_pv = std::max(0.0, pvrs_pressure(left, right, a));
  const double p_min = std::min(left.p, right.p), p_max = std::max(left.p, right.p);
  if (p_max < 2 * p_min && p_min <= p_pv && p_pv <= p_max) return p_pv;
  return adaptive_nonlinear_pressure(gas, left, right, a, p_pv);
}

/// Total energy per unit volume E = rho u^2 / 2 + p / (gamma - 1), Toro (3.3).
inline double total_energy(const IdealGas& gas, const State& w) {
  return 0.5 * w.rho * w.u * w.u + w.p * gas.inv_gamma_minus_1;
}

/// The physical flux F(W) of the 1D Euler equations, Toro (3.2) (zero for vacuum), from W and
/// its total energy e.
inline Flux physical_flux(const State& w, double e, bool left_of_contact) {
  return {w.rho * w.u, w.rho * w.u * w.u + w.p, (e + w.p) * w.u, left_of_contact};
}
inline Flux physical_flux(const IdealGas& gas, const State& w, bool left_of_contact) {
  return physical_flux(w, total_energy(gas, w), left_of_contact);
}

/// The star region of a problem on checked states: the exact vacuum solution where there is
/// vacuum, else the solver R's own.
template <class R>
Star solve_checked(const IdealGas& gas, const State& left, const State& right) {
  const SoundSpeeds a = sound_speeds(gas, left, right);
  if (has_vacuum(gas, left, right, a)) return vacuum_star(gas, left, right);
  return R::star(gas, left, right, a);
}

/// The rest of a solver that gives p* and u* alone (Derived::contact, for a problem without
/// vacuum): the star densities and waves from the exact wave curves, the solution sampled on
/// them, and the Godunov flux of that sample at xi = 0 (Toro 9.1 uses the approximate p*, u*
/// this way).
template <class Derived>
struct OnWaveCurves {
  static Star star(const IdealGas& gas, const State& left, const State& right,
                   const SoundSpeeds& a) {
    const Contact c = Derived::contact(gas, left, right, a);
    Star s = star_on_wave_curves(gas, left, right, c.p, c.u);
    s.iterations = c.iterations;
    return s;
  }
  static Sample sample(const IdealGas& gas, const State& left, const State& right, const Star& star,
                       double xi) {
    return sample_wave_curves(gas, left, right, star, xi);
  }
  static Flux flux(const IdealGas& gas, const State& left, const State& right) {
    const Star star = solve_checked<Derived>(gas, left, right);
    const Sample w = sample_wave_curves(gas, left, right, star, 0);
    return physical_flux(gas, w.w, w.left_of_contact);
  }
};

}  // namespace hydro::riemann::detail
