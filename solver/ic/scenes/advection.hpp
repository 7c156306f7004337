#pragma once
// The scalar profile of the linear advection equation q_t + a q_x = 0, periodic in x: the
// grid's advection baselines (advection-pwconst, -pwlin, -waf) start from it.
#include <cmath>
#include <numbers>
#include <string_view>

#include "solver/equations.hpp"
#include "solver/keys.hpp"
#include "solver/names.hpp"
#include "solver/setting.hpp"

namespace hydro {

struct AdvectionIC {
  static constexpr std::string_view name = "advection";
  static constexpr Equations equations = Equations::advection;
  enum class Profile { sine, gaussian, square };
  static constexpr NameTable<Profile, 3> profile_names{
      {{"sine", Profile::sine}, {"gaussian", Profile::gaussian}, {"square", Profile::square}}};

  Profile profile = Profile::sine;
  double velocity = 1;   ///< advection speed a
  double amplitude = 1;  ///< height of the profile above `base`
  double base = 0;       ///< background value
  double width = 0.1;    ///< Gaussian sigma, or half width of the square

  template <class K>
  void keys(K& k) {
    k.choice(profile, profile_names, {"profile", "the shape of q"});
    k.real(velocity, {"velocity", "speed a of q_t + a q_x = 0"});
    k.real(amplitude, {"amplitude", "height of the profile above base"});
    k.real(base, {"base", "background value"});
    if (k.applies(profile != Profile::sine))
      k.real(width, {"width", "gaussian sigma or square half width", range::positive()});
  }

  /// The exact solution q(x - a t) on the periodic interval [0, length) with the profile
  /// centred at length / 2: sine base + amplitude (1 + sin(2 pi x / L)) / 2, gaussian base +
  /// amplitude exp(-d^2 / (2 width^2)) with d the periodic distance to the centre, square
  /// base + amplitude for |d| < width.
  double value_at(double x, double length, double t = 0) const {
    // Periodic distance of the characteristic foot x - a t to the profile centre.
    double d = std::fmod(x - velocity * t - 0.5 * length, length);
    if (d < -0.5 * length) d += length;
    if (d >= 0.5 * length) d -= length;
    switch (profile) {
      case Profile::sine:
        return base + 0.5 * amplitude * (1 + std::sin(2 * std::numbers::pi * d / length));
      case Profile::gaussian:
        return base + amplitude * std::exp(-d * d / (2 * width * width));
      case Profile::square:
        return std::abs(d) < width ? base + amplitude : base;
    }
    return base;
  }
};

}  // namespace hydro
