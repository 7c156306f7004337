#pragma once
// The smooth Kelvin-Helmholtz shear layers of McNally, Lyra & Passy 2012 (ApJS 201, 18,
// eqs. 1-4) in the unit-periodic y: bands rho2, u2 for 1/4 < y < 3/4 and rho1, u1 outside,
// joined by exponential profiles of width `width`, uniform pressure p, seeded with
// v_y = amplitude sin(2 pi x / wavelength).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string_view>

#include "solver/gas/gas_state.hpp"
#include "solver/ic/profile.hpp"
#include "solver/setting.hpp"

namespace hydro {

struct KelvinHelmholtzIC {
  static constexpr std::string_view name = "kelvin-helmholtz";
  double rho1 = 1, rho2 = 2;
  double u1 = 0.5, u2 = -0.5;
  double width = 0.025;
  double p = 2.5;
  double amplitude = 0.01;
  double wavelength = 0.5;

  template <class K>
  void keys(K& k) {
    k.check(k.scene().dimension == 2, "type", "kelvin-helmholtz needs dimension = 2");
    k.real(rho1, {"rho1", "density outside the band", range::positive()});
    k.real(rho2, {"rho2", "density of the band", range::positive()});
    k.real(u1, {"u1", "x velocity outside the band"});
    k.real(u2, {"u2", "x velocity of the band"});
    k.real(width, {"width", "layer width L", range::positive()});
    k.real(p, {"p", "uniform pressure", range::positive()});
    k.real(amplitude, {"amplitude", "seed v_y amplitude"});
    k.real(wavelength, {"wavelength", "seed wavelength", range::positive()});
  }

  /// McNally, Lyra & Passy 2012, eqs. 1-2: the smooth two-layer profile of f (f1 outside
  /// 1/4 < y < 3/4, f2 inside) at y in [0, 1).
  static double layer(double f1, double f2, double w, double y) {
    const double fm = 0.5 * (f1 - f2);
    if (y < 0.25) return f1 - fm * std::exp((y - 0.25) / w);
    if (y < 0.5) return f2 + fm * std::exp((0.25 - y) / w);
    if (y < 0.75) return f2 + fm * std::exp((y - 0.75) / w);
    return f1 - fm * std::exp((0.75 - y) / w);
  }

  /// The integral of layer() over [0, y], y in [0, 1]: four exponential segments, each
  /// c + d exp(sigma (t - t0) / w), integrated in closed form.
  static double layer_integral(double f1, double f2, double w, double y) {
    const double fm = 0.5 * (f1 - f2);
    struct Segment {
      double a, b, c, d, sigma, t0;
    };
    const Segment segments[4] = {{0, 0.25, f1, -fm, 1, 0.25},
                                 {0.25, 0.5, f2, fm, -1, 0.25},
                                 {0.5, 0.75, f2, fm, 1, 0.75},
                                 {0.75, 1, f1, -fm, -1, 0.75}};
    double sum = 0;
    for (const Segment& g : segments) {
      if (y <= g.a) break;
      const double b = std::min(y, g.b);
      sum += g.c * (b - g.a) +
             g.d * w * g.sigma *
                 (std::exp(g.sigma * (b - g.t0) / w) - std::exp(g.sigma * (g.a - g.t0) / w));
    }
    return sum;
  }

  GasState state_at(const Setting& s, const Point& x, double) const {
    const double y = x[1] / s.box[1];
    return {layer(rho1, rho2, width, y),
            {layer(u1, u2, width, y),
             amplitude * std::sin(2 * std::numbers::pi * x[0] / wavelength), 0},
            p};
  }

  ic::MassProfile mass_profile(const Setting& s) const {
    const double L = s.box[1], r1 = rho1, r2 = rho2, w = width;
    return {1, [=](double y) { return L * layer_integral(r1, r2, w, y / L); }};
  }
};

}  // namespace hydro
