// The HLLC solver of hllc.hpp.
#include <algorithm>
#include <cmath>
#include <limits>

#include "solver/riemann/hllc.hpp"

namespace hydro::riemann {
namespace {

using namespace detail;

/// a_K q_K of Toro (10.60)-(10.61), written without dividing by p_K.
double speed_factor(const IdealGas& gas, const State& w, double a, double p_star) {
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
bool rounding_jumps(const State& left, const State& right, const SoundSpeeds& a) {
  constexpr double tolerance = 64 * std::numeric_limits<double>::epsilon();
  return std::abs(right.p - left.p) <= tolerance * std::max(left.p, right.p) &&
         std::abs(right.u - left.u) <= tolerance * (a.left + a.right);
}

Waves waves(const IdealGas& gas, const State& left, const State& right, const SoundSpeeds& a) {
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
StarState star_state(const State& w, double e, double s, double s_star) {
  const double inv = 1 / (s - s_star);
  const double m = w.rho * (s - w.u);  // mass flux through the wave
  const double p_star = w.p + m * (s_star - w.u);
  const double rho = m * inv;
  return {rho, rho * s_star, ((s - w.u) * e - w.p * w.u + p_star * s_star) * inv};
}

/// F*_K = F_K + S_K (U*_K - U_K), Toro (10.38).
Flux star_flux(const IdealGas& gas, const State& w, double s, double s_star, bool left_of_contact) {
  const double e = total_energy(gas, w);
  const Flux f = physical_flux(w, e, left_of_contact);
  const StarState u = star_state(w, e, s, s_star);
  return {f.mass + s * (u.rho - w.rho), f.momentum + s * (u.momentum - w.rho * w.u),
          f.energy + s * (u.energy - e), left_of_contact};
}

/// The primitive form of the HLLC star state U*_K (its thermodynamic pressure, which is not
/// the p* of (10.36): the HLLC star states are not on the gas's Hugoniot curves).
State star_primitive(const IdealGas& gas, const State& w, double s, double s_star) {
  const StarState u = star_state(w, total_energy(gas, w), s, s_star);
  return {u.rho, s_star, (gas.gamma - 1) * (u.energy - 0.5 * u.rho * s_star * s_star)};
}

}  // namespace

Contact Hllc::contact(const IdealGas& gas, const State& left, const State& right,
                      const SoundSpeeds& a) {
  const Waves k = waves(gas, left, right, a);
  return {k.p_star, k.s_star};
}

Star Hllc::star(const IdealGas& gas, const State& left, const State& right, const SoundSpeeds& a) {
  const Waves k = waves(gas, left, right, a);
  Star s;
  s.p = k.p_star;
  s.u = k.s_star;
  s.rho_left = left.rho * (k.s_l - left.u) / (k.s_l - k.s_star);  // (10.39)
  s.rho_right = right.rho * (k.s_r - right.u) / (k.s_r - k.s_star);
  s.left = k.p_est > left.p ? Wave::shock : Wave::rarefaction;
  s.right = k.p_est > right.p ? Wave::shock : Wave::rarefaction;
  s.left_head = s.left_tail = k.s_l;
  s.right_head = s.right_tail = k.s_r;
  return s;
}

Sample Hllc::sample(const IdealGas& gas, const State& left, const State& right, const Star& star,
                    double xi) {
  if (star.vacuum) return sample_wave_curves(gas, left, right, star, xi);
  if (xi <= star.left_head) return {left, true};
  if (xi <= star.u) return {star_primitive(gas, left, star.left_head, star.u), true};
  if (xi < star.right_head) return {star_primitive(gas, right, star.right_head, star.u), false};
  return {right, false};
}

Flux Hllc::flux(const IdealGas& gas, const State& left, const State& right) {
  const SoundSpeeds a = sound_speeds(gas, left, right);
  if (has_vacuum(gas, left, right, a)) {
    const Star star = vacuum_star(gas, left, right);
    const Sample w = sample_wave_curves(gas, left, right, star, 0);
    return physical_flux(gas, w.w, w.left_of_contact);
  }
  const Waves k = waves(gas, left, right, a);
  if (0 <= k.s_l) return physical_flux(gas, left, true);
  if (0 <= k.s_star) return star_flux(gas, left, k.s_l, k.s_star, true);
  if (0 < k.s_r) return star_flux(gas, right, k.s_r, k.s_star, false);
  return physical_flux(gas, right, false);
}

}  // namespace hydro::riemann
