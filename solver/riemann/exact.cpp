// The exact Riemann solver of Toro 2009, chapter 4: Newton-Raphson on the pressure function
// from Toro's adaptive initial guess, and the sampling of every wave pattern, vacuum included.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "solver/error.hpp"
#include "solver/riemann/exact.hpp"

namespace hydro::riemann::detail {
namespace {

constexpr double kTolerance = 1e-12;  // relative pressure change that ends the iteration
constexpr int kMaxIterations = 100;

struct PressureFunction {
  double f = 0;   ///< f_K(p)
  double df = 0;  ///< f_K'(p)
};

/// f_K(p) and its derivative for the side K, Toro (4.6), (4.7) and (4.37): the shock branch
/// for p > p_K, the rarefaction branch otherwise. Requires p > 0 and a non-vacuum side.
PressureFunction pressure_function(const IdealGas& gas, const State& w, double p) {
  const double g = gas.gamma;
  if (p > w.p) {
    const double a = 2 / ((g + 1) * w.rho);
    const double b = (g - 1) / (g + 1) * w.p;
    const double root = std::sqrt(a / (p + b));
    return {(p - w.p) * root, root * (1 - 0.5 * (p - w.p) / (p + b))};
  }
  const double c = gas.sound_speed(w.rho, w.p);
  const double ratio = p / w.p;
  return {2 * c / (g - 1) * (std::pow(ratio, (g - 1) / (2 * g)) - 1),
          std::pow(ratio, -(g + 1) / (2 * g)) / (w.rho * c)};
}

std::string describe(const State& w) {
  std::ostringstream out;
  out.precision(17);
  out << "(rho " << w.rho << ", u " << w.u << ", p " << w.p << ")";
  return out.str();
}

/// bracket^exponent for the fan formulas Toro (4.56), (4.63). At a vacuum front the bracket
/// is zero, and round-off may push it a hair below, where pow would give NaN.
double fan_power(double bracket, double exponent) {
  return std::pow(std::max(0.0, bracket), exponent);
}

}  // namespace

Star vacuum_star(const IdealGas& gas, const State& left, const State& right) {
  const double g = gas.gamma;
  Star s;
  s.vacuum = true;
  const bool vac_l = is_vacuum(left), vac_r = is_vacuum(right);
  if (vac_l && vac_r) {
    s.left = s.right = Wave::vacuum;
    return s;
  }
  if (vac_r) {  // Toro (4.77): the left rarefaction ends at the front uL + 2 aL / (g - 1)
    const double a = gas.sound_speed(left.rho, left.p);
    s.u = left.u + 2 * a / (g - 1);
    s.left_head = left.u - a;
    s.left_tail = s.u;
    s.right = Wave::vacuum;
    s.right_head = s.right_tail = s.u;
    return s;
  }
  if (vac_l) {  // Toro (4.80): the right rarefaction ends at the front uR - 2 aR / (g - 1)
    const double a = gas.sound_speed(right.rho, right.p);
    s.u = right.u - 2 * a / (g - 1);
    s.right_head = right.u + a;
    s.right_tail = s.u;
    s.left = Wave::vacuum;
    s.left_head = s.left_tail = s.u;
    return s;
  }
  // Toro (4.82)-(4.83): two rarefactions with vacuum between their fronts. The velocity of
  // the vacuum is undefined; u is put midway between the fronts to split left from right.
  const double a_l = gas.sound_speed(left.rho, left.p);
  const double a_r = gas.sound_speed(right.rho, right.p);
  s.left_head = left.u - a_l;
  s.left_tail = left.u + 2 * a_l / (g - 1);
  s.right_head = right.u + a_r;
  s.right_tail = right.u - 2 * a_r / (g - 1);
  s.u = 0.5 * (s.left_tail + s.right_tail);
  return s;
}

Star star_on_wave_curves(const IdealGas& gas, const State& left, const State& right, double p,
                         double u) {
  const double g = gas.gamma;
  const double mu = (g - 1) / (g + 1);
  Star s;
  s.p = p;
  s.u = u;
  const double a_l = gas.sound_speed(left.rho, left.p);
  if (p > left.p) {  // shock: Toro (4.50), (4.52)
    s.left = Wave::shock;
    s.rho_left = left.rho * (p + mu * left.p) / (mu * p + left.p);
    s.left_head = s.left_tail =
        left.u - a_l * std::sqrt((g + 1) / (2 * g) * p / left.p + (g - 1) / (2 * g));
  } else {  // rarefaction: Toro (4.53)-(4.55)
    s.left = Wave::rarefaction;
    s.rho_left = left.rho * std::pow(p / left.p, 1 / g);
    s.left_head = left.u - a_l;
    s.left_tail = u - a_l * std::pow(p / left.p, (g - 1) / (2 * g));
  }
  const double a_r = gas.sound_speed(right.rho, right.p);
  if (p > right.p) {  // shock: Toro (4.57), (4.59)
    s.right = Wave::shock;
    s.rho_right = right.rho * (p + mu * right.p) / (mu * p + right.p);
    s.right_head = s.right_tail =
        right.u + a_r * std::sqrt((g + 1) / (2 * g) * p / right.p + (g - 1) / (2 * g));
  } else {  // rarefaction: Toro (4.60)-(4.62)
    s.right = Wave::rarefaction;
    s.rho_right = right.rho * std::pow(p / right.p, 1 / g);
    s.right_head = right.u + a_r;
    s.right_tail = u + a_r * std::pow(p / right.p, (g - 1) / (2 * g));
  }
  return s;
}

Sample sample_wave_curves(const IdealGas& gas, const State& left, const State& right,
                          const Star& star, double xi) {
  const double g = gas.gamma;
  const State vacuum{};
  if (xi <= star.u) {
    if (star.left == Wave::vacuum) return {vacuum, true};
    if (xi <= star.left_head) return {left, true};
    if (star.left == Wave::rarefaction && xi < star.left_tail) {  // inside the fan, (4.56)
      const double a = gas.sound_speed(left.rho, left.p);
      const double bracket = 2 / (g + 1) + (g - 1) / ((g + 1) * a) * (left.u - xi);
      return {{left.rho * fan_power(bracket, 2 / (g - 1)),
               2 / (g + 1) * (a + 0.5 * (g - 1) * left.u + xi),
               left.p * fan_power(bracket, 2 * g / (g - 1))},
              true};
    }
    if (star.vacuum) return {vacuum, true};
    return {{star.rho_left, star.u, star.p}, true};
  }
  if (star.right == Wave::vacuum) return {vacuum, false};
  if (xi >= star.right_head) return {right, false};
  if (star.right == Wave::rarefaction && xi > star.right_tail) {  // inside the fan, (4.63)
    const double a = gas.sound_speed(right.rho, right.p);
    const double bracket = 2 / (g + 1) - (g - 1) / ((g + 1) * a) * (right.u - xi);
    return {{right.rho * fan_power(bracket, 2 / (g - 1)),
             2 / (g + 1) * (-a + 0.5 * (g - 1) * right.u + xi),
             right.p * fan_power(bracket, 2 * g / (g - 1))},
            false};
  }
  if (star.vacuum) return {vacuum, false};
  return {{star.rho_right, star.u, star.p}, false};
}

double two_shock_pressure(const IdealGas& gas, const State& left, const State& right,
                          double p_start) {
  const double p_max = std::max(left.p, right.p), du = right.u - left.u;
  const auto f = [&](double p) {
    const PressureFunction fl = pressure_function(gas, left, p);
    const PressureFunction fr = pressure_function(gas, right, p);
    return PressureFunction{fl.f + fr.f + du, fl.df + fr.df};
  };
  // The root has a rarefaction iff f(p_max) >= 0. At p_max the side of p_max contributes
  // exactly 0 (either branch), so only the other side is evaluated (its shock branch, no pow,
  // unless the pressures are equal).
  const State& low = left.p < right.p ? left : right;
  if (!(p_start > p_max) || pressure_function(gas, low, p_max).f + du >= 0) return p_start;
  double p = p_start;
  for (int i = 0; i < kMaxIterations; ++i) {
    const PressureFunction fp = f(p);
    double next = p - fp.f / fp.df;
    // From above, a step of the concave f may overshoot below p_max: halve the way instead.
    if (!(next > p_max)) next = 0.5 * (p + p_max);
    if (2 * std::abs(next - p) / (next + p) < kTolerance) return next;
    p = next;
  }
  return p_start;
}

}  // namespace hydro::riemann::detail

namespace hydro::riemann {

using namespace detail;

Contact Exact::contact(const IdealGas& gas, const State& left, const State& right,
                       const SoundSpeeds& a) {
  const double du = right.u - left.u;
  double p = adaptive_pressure(gas, left, right, a);  // Toro (9.5.1), as Toro advises
  for (int i = 1; i <= kMaxIterations; ++i) {
    const PressureFunction fl = pressure_function(gas, left, p);
    const PressureFunction fr = pressure_function(gas, right, p);
    double next = p - (fl.f + fr.f + du) / (fl.df + fr.df);
    // f is increasing and concave (Toro 4.3.1), so a step from above the root may land at
    // p <= 0 but never a step from below. Halving keeps p in (0, p_old), above zero without
    // any floor, and the iteration then approaches the root monotonically from below.
    if (!(next > 0)) next = 0.5 * p;
    const double change = 2 * std::abs(next - p) / (next + p);
    p = next;
    if (change < kTolerance) {
      const double u = 0.5 * (left.u + right.u) + 0.5 * (pressure_function(gas, right, p).f -
                                                         pressure_function(gas, left, p).f);
      return {p, u, i};  // Toro (4.9) for u
    }
  }
  throw NumericalFailure("exact Riemann solver: Newton iteration did not converge in " +
                         std::to_string(kMaxIterations) + " iterations for left " + describe(left) +
                         ", right " + describe(right));
}

}  // namespace hydro::riemann
