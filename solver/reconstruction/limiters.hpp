#pragma once
// The slope and flux limiters none, minmod, superbee, vanleer and mc (Sweby 1984; Toro 2009,
// chapter 13) as types of one list, so that a scheme takes its limiter as a template
// parameter and picks it once per run. Each is Sweby's limiter function phi(r) of the ratio r
// of consecutive jumps, used in two forms: as a slope limiter for piecewise-linear
// reconstruction (MUSCL-Hancock, PWLIN advection, the meshless face states) and as the WAF
// flux limiter of Toro 2009 (sections 13.7 and 14.3), which depends on r and the Courant
// number of the wave. A new limiter: its type (name, phi and, for a TVD limiter, the slope
// magnitude of limited_slope) and one entry in AllLimiters.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string_view>
#include <type_traits>
#include <utility>

#include "solver/choices.hpp"

namespace hydro::reconstruction {

/// No limiting: phi = 1 (Lax-Wendroff for WAF) and the unlimited centred slope.
struct NoLimiter {
  static constexpr std::string_view name = "none";
  static constexpr bool tvd = false;
  static double phi(double) { return 1; }
};

/// minmod: phi = max(0, min(1, r)); slope magnitude min(a, b).
struct Minmod {
  static constexpr std::string_view name = "minmod";
  static constexpr bool tvd = true;
  static double phi(double r) { return std::max(0.0, std::min(1.0, r)); }
  static double magnitude(double a, double b) { return std::min(a, b); }
};

/// superbee: phi = max(0, min(2r, 1), min(r, 2)); slope max(min(2a, b), min(a, 2b)).
struct Superbee {
  static constexpr std::string_view name = "superbee";
  static constexpr bool tvd = true;
  static double phi(double r) { return std::max({0.0, std::min(2 * r, 1.0), std::min(r, 2.0)}); }
  static double magnitude(double a, double b) {
    return std::max(std::min(2 * a, b), std::min(a, 2 * b));
  }
};

/// van Leer: phi = (r + |r|) / (1 + |r|); slope 2ab / (a + b).
struct VanLeer {
  static constexpr std::string_view name = "vanleer";
  static constexpr bool tvd = true;
  // Written so that r = inf gives 2 instead of inf / inf.
  static double phi(double r) { return r > 0 ? 2 / (1 + 1 / r) : 0.0; }
  static double magnitude(double a, double b) { return 2 * a * b / (a + b); }
};

/// monotonised central: phi = max(0, min(2r, (1 + r) / 2, 2)); slope min(2a, 2b, (a + b) / 2).
struct Mc {
  static constexpr std::string_view name = "mc";
  static constexpr bool tvd = true;
  static double phi(double r) { return std::max(0.0, std::min({2 * r, 0.5 * (1 + r), 2.0})); }
  static double magnitude(double a, double b) { return std::min({2 * a, 2 * b, 0.5 * (a + b)}); }
};

/// Every limiter, in the order `--limiter all` uses.
using AllLimiters = TypeList<NoLimiter, Minmod, Superbee, VanLeer, Mc>;

/// The names of all limiters, in list order.
constexpr auto limiter_names() {
  return names_of(AllLimiters{});
}

/// Calls f.template operator()<L>() for the limiter L named `name`; Error for an unknown one.
template <class F>
decltype(auto) with_limiter(std::string_view name, F&& f) {
  return with_choice(AllLimiters{}, name, "limiter", std::forward<F>(f));
}

/// The limited slope (jump per cell) from the jumps d_minus = q_i - q_{i-1} and
/// d_plus = q_{i+1} - q_i: phi(r) d_plus with r = d_minus / d_plus (LeVeque 2002, eq. 6.39),
/// zero at extrema for the TVD limiters. NoLimiter gives the unlimited centred slope
/// (d_minus + d_plus) / 2 (Fromm), since phi = 1 would be a direction-biased one-sided slope.
/// The TVD limiters are written in the equivalent forms without the ratio r (LeVeque 2002,
/// section 6.12; Toro 2009, section 14.4.2) with a = |d_minus|, b = |d_plus| and the sign of
/// both jumps: only van Leer divides; limiters_test checks that each equals phi(r) d_plus.
template <class L>
double limited_slope(double d_minus, double d_plus) {
  if constexpr (!L::tvd) {
    return 0.5 * (d_minus + d_plus);
  } else {
    // phi(r) = 0 for r <= 0 for every TVD limiter; d_plus = 0 gives r = inf and a zero slope.
    if (d_minus * d_plus <= 0) return 0;
    const double slope = L::magnitude(std::abs(d_minus), std::abs(d_plus));
    return d_plus > 0 ? slope : -slope;
  }
}

/// Toro's WAF limiter function A(r, c) = 1 - (1 - |c|) phi(r) (Toro 2009, sections 13.7.2 and
/// 14.3.3): |c| without limiting (the original WAF), 1 (Godunov upwind) where phi = 0.
/// `courant` is the Courant number c = dt S / dx of the wave.
template <class L>
double waf_limiter(double r, double courant) {
  return 1 - (1 - std::abs(courant)) * L::phi(r);
}

/// The ratio of the upwind jump to the local jump for the WAF limiter: +-inf when only the
/// local jump is zero and 1 (smooth, nothing to limit) when both are zero.
inline double jump_ratio(double upwind, double local) {
  if (local != 0) return upwind / local;
  if (upwind == 0) return 1;
  return upwind > 0 ? std::numeric_limits<double>::infinity()
                    : -std::numeric_limits<double>::infinity();
}

}  // namespace hydro::reconstruction
