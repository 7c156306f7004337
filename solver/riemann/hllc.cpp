// The HLLC solver of hllc.hpp.
#include <algorithm>
#include <cmath>
#include <limits>

#include "solver/riemann/hllc.hpp"

namespace hydro::riemann {
namespace {

using namespace detail;
using namespace detail::hllc;

/// The primitive form of the HLLC star state U*_K (its thermodynamic pressure, which is not
/// the p* of (10.36): the HLLC star states are not on the gas's Hugoniot curves).
State star_primitive(const IdealGas& gas, const State& w, double s, double s_star) {
  const StarState u = star_state(w, total_energy(gas, w), s, s_star);
  return {u.rho, s_star, (gas.gamma - 1) * (u.energy - 0.5 * u.rho * s_star * s_star)};
}

}  // namespace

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

}  // namespace hydro::riemann
