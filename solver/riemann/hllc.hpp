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
#include <algorithm>
#include <cmath>
#include <limits>
#include <string_view>

#include "solver/riemann/detail.hpp"

namespace hydro::riemann {

// The pieces of the common path of contact() and flux(), inline so that the meshless faces and
// grid lines that use HLLC compile it into their loops.
namespace detail::hllc {

/// a_K q_K of Toro (10.60)-(10.61), written without dividing by p_K.
inline double speed_factor(const IdealGas& gas, const State& w, double a, double p_star) {
  if (p_star <= w.p) return a;
  return std::sqrt(((gas.gamma + 1) * p_star + (gas.gamma - 1) * w.p) / (2 * w.rho));
}

/// The HLLC waves of a problem without vacuum: S_L, S_R from p* (10.59), S* from (10.37),
/// p* (10.36, left form) and Toro's estimate p_est that gave S_L and S_R.
struct Waves {
  double s_l = 0, s_star = 0, s_r = 0;
  double p_star = 0, p_est = 0;
};

/// Data whose pressure and velocity jumps are at the rounding level of the data (below 64
/// eps of the larger pressure and of a_L + a_R). Every estimate of p* then agrees with PVRS
/// to first order in those jumps, so to that rounding level (Toro 9.3: PVRS linearises
/// about the mean state; the impedance jumps of a contact enter multiplied by them), and the
/// nonlinear branches (TRRS's pows, TSRS and the two-shock Newton) are skipped. Uniform
/// regions of particle and grid flows carry such jumps on almost every face.
inline bool rounding_jumps(const State& left, const State& right, const SoundSpeeds& a) {
  constexpr double tolerance = 64 * std::numeric_limits<double>::epsilon();
  return std::abs(right.p - left.p) <= tolerance * std::max(left.p, right.p) &&
         std::abs(right.u - left.u) <= tolerance * (a.left + a.right);
}

inline Waves waves(const IdealGas& gas, const State& left, const State& right,
                   const SoundSpeeds& a) {
  Waves k;
  k.p_est = rounding_jumps(left, right, a)
                ? std::max(0.0, pvrs_pressure(left, right, a))
                : two_shock_pressure(gas, left, right, adaptive_pressure(gas, left, right, a));
  k.s_l = left.u - speed_factor(gas, left, a.left, k.p_est);
  k.s_r = right.u + speed_factor(gas, right, a.right, k.p_est);
  const double m_l = left.rho * (k.s_l - left.u), m_r = right.rho * (k.s_r - right.u);
  k.s_star = (right.p - left.p + m_l * left.u - m_r * right.u) / (m_l - m_r);
  k.p_star = left.p + m_l * (k.s_star - left.u);  // equals right.p + m_r (s_star - right.u)
  return k;
}

/// The HLLC star state U*_K next to the wave of speed s, Toro (10.39), as (rho, rho u, E).
/// The energy is written E* = ((S_K - u_K) E_K - p_K u_K + p*_K S*) / (S_K - S*), which is
/// (10.39) with p*_K = p_K + rho_K (S_K - u_K)(S* - u_K) of (10.36), so that one division
/// serves the density and the energy.
struct StarState {
  double rho = 0, momentum = 0, energy = 0;
};
inline StarState star_state(const State& w, double e, double s, double s_star) {
  const double inv = 1 / (s - s_star);
  const double m = w.rho * (s - w.u);  // mass flux through the wave
  const double p_star = w.p + m * (s_star - w.u);
  const double rho = m * inv;
  return {rho, rho * s_star, ((s - w.u) * e - w.p * w.u + p_star * s_star) * inv};
}

/// F*_K = F_K + S_K (U*_K - U_K), Toro (10.38).
inline Flux star_flux(const IdealGas& gas, const State& w, double s, double s_star,
                      bool left_of_contact) {
  const double e = total_energy(gas, w);
  const Flux f = physical_flux(w, e, left_of_contact);
  const StarState u = star_state(w, e, s, s_star);
  return {f.mass + s * (u.rho - w.rho), f.momentum + s * (u.momentum - w.rho * w.u),
          f.energy + s * (u.energy - e), left_of_contact};
}

}  // namespace detail::hllc

struct Hllc {
  static constexpr std::string_view name = "hllc";
  /// p* (10.36) and S* (10.37) of a problem without vacuum.
  static Contact contact(const IdealGas& gas, const State& left, const State& right,
                         const detail::SoundSpeeds& a) {
    const detail::hllc::Waves k = detail::hllc::waves(gas, left, right, a);
    return {k.p_star, k.s_star};
  }

  /// The HLLC star of a problem without vacuum, its densities from its wave speeds (10.39).
  static Star star(const IdealGas& gas, const State& left, const State& right,
                   const detail::SoundSpeeds& a);
  /// The HLLC approximate solution at xi (Toro 10.4, eq. 10.39); a vacuum star samples the
  /// exact vacuum solution.
  static Sample sample(const IdealGas& gas, const State& left, const State& right, const Star& star,
                       double xi);
  /// The HLLC flux (Toro 10.38) on checked states, from the same wave speeds as star()
  /// without building a Star; with vacuum the exact solution's flux.
  static Flux flux(const IdealGas& gas, const State& left, const State& right) {
    const detail::SoundSpeeds a = detail::sound_speeds(gas, left, right);
    if (detail::has_vacuum(gas, left, right, a)) {
      const Star star = detail::vacuum_star(gas, left, right);
      const Sample w = detail::sample_wave_curves(gas, left, right, star, 0);
      return detail::physical_flux(gas, w.w, w.left_of_contact);
    }
    const detail::hllc::Waves k = detail::hllc::waves(gas, left, right, a);
    if (0 <= k.s_l) return detail::physical_flux(gas, left, true);
    if (0 <= k.s_star) return detail::hllc::star_flux(gas, left, k.s_l, k.s_star, true);
    if (0 < k.s_r) return detail::hllc::star_flux(gas, right, k.s_r, k.s_star, false);
    return detail::physical_flux(gas, right, false);
  }
};

}  // namespace hydro::riemann
