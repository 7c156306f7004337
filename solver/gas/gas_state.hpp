#pragma once
// A uniform gas state as scenes give it (case keys rho, u, v, w, p): density, velocity (the
// components beyond the scene's dimension stay zero) and pressure.
#include <array>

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
  }
};

}  // namespace hydro
