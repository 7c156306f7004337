#pragma once
// A uniform gas state as scenes give it (case keys rho, u, v, w, p): density, velocity (the
// components beyond the scene's dimension stay zero) and pressure.
#include <array>
#include <cmath>

#include "solver/keys.hpp"

namespace hydro {

struct GasState {
  double rho = 1;
  std::array<double, 3> v{0, 0, 0};
  double p = 1;

  template <class K>
  void keys(K& k) {
    k.real(rho, {"rho", "density", range::positive(), true});
    k.real(v[0], {"u", "velocity along x"});
    if (k.applies(k.scene().dimension >= 2))
      k.real(v[1], {"v", "velocity along y (dimension >= 2)"});
    if (k.applies(k.scene().dimension >= 3)) k.real(v[2], {"w", "velocity along z (dimension 3)"});
    k.real(p, {"p", "pressure", range::positive(), true});
    // Each finite, their energy may still overflow (u = 1e308): no solver can use that.
    const double kinetic = 0.5 * rho * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    k.check(std::isfinite(kinetic), "u", "the kinetic energy density 1/2 rho |v|^2 overflows");
    k.check(std::isfinite(p / (k.scene().gamma - 1)), "p",
            "the internal energy density p / (gamma - 1) overflows");
  }
};

}  // namespace hydro
