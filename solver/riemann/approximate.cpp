// The approximate star states of Toro 2009, chapter 9: the two-rarefaction (TRRS) and
// two-shock (TSRS) solvers, sampled with the exact wave curves, and the non-PVRS branches of
// the adaptive estimate (PVRS itself is inline in detail.hpp).
#include <algorithm>
#include <cmath>

#include "solver/riemann/trrs.hpp"
#include "solver/riemann/tsrs.hpp"

namespace hydro::riemann::detail {

double trrs_pressure(const IdealGas& gas, const State& left, const State& right,
                     const SoundSpeeds& a) {
  const double g = gas.gamma;
  const double z = (g - 1) / (2 * g);
  const double num = a.left + a.right - 0.5 * (g - 1) * (right.u - left.u);
  const double den = a.left / std::pow(left.p, z) + a.right / std::pow(right.p, z);
  return std::pow(num / den, 1 / z);
}

namespace {
/// g_K(p) = sqrt(A_K / (p + B_K)) of the two-shock approximation, Toro (9.43).
double shock_coefficient(const IdealGas& gas, const State& w, double p) {
  const double g = gas.gamma;
  return std::sqrt(2 / ((g + 1) * w.rho) / (p + (g - 1) / (g + 1) * w.p));
}
}  // namespace

double tsrs_pressure(const IdealGas& gas, const State& left, const State& right,
                     const SoundSpeeds& a) {
  const double p0 = std::max(0.0, pvrs_pressure(left, right, a));
  const double g_l = shock_coefficient(gas, left, p0), g_r = shock_coefficient(gas, right, p0);
  return (g_l * left.p + g_r * right.p - (right.u - left.u)) / (g_l + g_r);
}

double adaptive_nonlinear_pressure(const IdealGas& gas, const State& left, const State& right,
                                   const SoundSpeeds& a, double p_pvrs) {
  if (p_pvrs < std::min(left.p, right.p)) return trrs_pressure(gas, left, right, a);
  const double p_ts = tsrs_pressure(gas, left, right, a);
  // TRRS is positive whenever there is no vacuum, so it is the safe fallback.
  return p_ts > 0 && std::isfinite(p_ts) ? p_ts : trrs_pressure(gas, left, right, a);
}

}  // namespace hydro::riemann::detail

namespace hydro::riemann {

using namespace detail;

Contact Trrs::contact(const IdealGas& gas, const State& left, const State& right,
                      const SoundSpeeds& a) {
  const double g = gas.gamma;
  const double z = (g - 1) / (2 * g);
  const double p = trrs_pressure(gas, left, right, a);
  const double plr = std::pow(left.p / right.p, z);  // Toro (9.33)
  const double u = (plr * left.u / a.left + right.u / a.right + 2 * (plr - 1) / (g - 1)) /
                   (plr / a.left + 1 / a.right);
  return {p, u};
}

Contact Tsrs::contact(const IdealGas& gas, const State& left, const State& right,
                      const SoundSpeeds& a) {
  const double p = tsrs_pressure(gas, left, right, a);
  // For strong rarefactions the two-shock estimate can be non-positive; there the data are
  // far from two shocks, and Toro's adaptive solver (9.5) would pick TRRS, which is positive
  // whenever there is no vacuum. So does this one.
  if (!(p > 0)) return Trrs::contact(gas, left, right, a);
  const double p0 = std::max(0.0, pvrs_pressure(left, right, a));
  const double g_l = shock_coefficient(gas, left, p0), g_r = shock_coefficient(gas, right, p0);
  const double u =
      0.5 * (left.u + right.u) + 0.5 * ((p - right.p) * g_r - (p - left.p) * g_l);  // (9.42)
  return {p, u};
}

}  // namespace hydro::riemann
