#pragma once
// The linear advection equation q_t + a q_x = 0 on a grid line (internal to solver/grid):
// the system and the three face-flux schemes advection-pwconst, -pwlin and -waf (Toro 2009,
// chapter 13), each plugged into the one sweep of sweep.hpp, the limiter L a template
// parameter (chosen once per run).
#include "solver/grid/sweep.hpp"
#include "solver/reconstruction/limiters.hpp"

namespace hydro::grid {

/// The scalar advection equation with speed a.
struct Advection {
  using State = double;
  double a = 1;

  double reflect(double q, int /*axis*/) const { return q; }
};

/// Piecewise constant: the upwind flux a q_upwind (Godunov's first-order scheme).
struct PwconstScheme {
  using State = double;
  double a;
  void fluxes(int, double, Line<double>& line) const {
    for (int f = 0; f <= line.n; ++f) {
      const auto l = static_cast<std::size_t>(kGhosts + f - 1);
      line.flux[static_cast<std::size_t>(f)] = a * (a >= 0 ? line.u[l] : line.u[l + 1]);
    }
  }
};

/// Piecewise linear: limited slopes and the exact evolution of the upwind linear profile,
/// F = a (q_i + (1 - c) Delta_i / 2) for a > 0 (Toro 2009, section 13.4; with the centred
/// slope of limiter `none` it is Fromm's scheme).
template <class L>
struct PwlinScheme {
  using State = double;
  double a;
  void fluxes(int, double dt_dx, Line<double>& line) const {
    const double c = a * dt_dx;
    const auto& q = line.u;
    const auto slope = [&](std::size_t i) {
      return reconstruction::limited_slope<L>(q[i] - q[i - 1], q[i + 1] - q[i]);
    };
    for (int f = 0; f <= line.n; ++f) {
      const auto l = static_cast<std::size_t>(kGhosts + f - 1);
      line.flux[static_cast<std::size_t>(f)] = a >= 0
                                                   ? a * (q[l] + 0.5 * (1 - c) * slope(l))
                                                   : a * (q[l + 1] - 0.5 * (1 + c) * slope(l + 1));
    }
  }
};

/// Weighted average flux: F = a (q_i + q_{i+1}) / 2 - sign(c) A(r, c) a (q_{i+1} - q_i) / 2
/// with Toro's WAF limiter A (Toro 2009, section 13.7); without limiting it is Lax-Wendroff.
template <class L>
struct WafAdvectionScheme {
  using State = double;
  double a;
  void fluxes(int, double dt_dx, Line<double>& line) const {
    const double c = a * dt_dx;
    const auto& q = line.u;
    for (int f = 0; f <= line.n; ++f) {
      const auto l = static_cast<std::size_t>(kGhosts + f - 1);
      const double local = q[l + 1] - q[l];
      const double upwind = c >= 0 ? q[l] - q[l - 1] : q[l + 2] - q[l + 1];
      const double lim =
          reconstruction::waf_limiter<L>(reconstruction::jump_ratio(upwind, local), c);
      line.flux[static_cast<std::size_t>(f)] =
          0.5 * a * (q[l] + q[l + 1]) - 0.5 * (c >= 0 ? lim : -lim) * a * local;
    }
  }
};

}  // namespace hydro::grid
