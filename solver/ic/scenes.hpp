#pragma once
// The scene list: every initial condition a case can name (initial.type), each a type of
// ic/scenes/ with its name, its case keys, and its state at a point (state_at, or the scalar
// value_at of the advection equation). Optional members add what a scene needs beyond that:
//   equations          Equations::advection for a scalar scene (default: the Euler equations)
//   mass_profile(s)    the density varies along one axis: particles follow it (ic::from_scene)
//   particles(s, n)    the scene places its own particles (riemann: a lattice per state)
//   check_particles(s) Error when particles cannot represent it (piecewise: one density)
//   finish_particles(s, p)  a correction after the particles got their states (sedov: energy)
// FileIC has no state: its particles are the file's (Scene::particles).
// A new scene: its header in ic/scenes/ and one entry here.
#include <variant>

#include "solver/equations.hpp"
#include "solver/ic/scenes/advection.hpp"
#include "solver/ic/scenes/file.hpp"
#include "solver/ic/scenes/gresho.hpp"
#include "solver/ic/scenes/hydrostatic.hpp"
#include "solver/ic/scenes/kelvin_helmholtz.hpp"
#include "solver/ic/scenes/noh.hpp"
#include "solver/ic/scenes/piecewise.hpp"
#include "solver/ic/scenes/riemann.hpp"
#include "solver/ic/scenes/sedov.hpp"
#include "solver/ic/scenes/sound_wave.hpp"
#include "solver/ic/scenes/uniform.hpp"

namespace hydro {

using InitialCondition =
    std::variant<RiemannIC, PiecewiseIC, UniformIC, AdvectionIC, SedovIC, NohIC, GreshoIC,
                 SoundWaveIC, KelvinHelmholtzIC, HydrostaticIC, FileIC>;

/// The equations the initial condition `ic` is a problem of.
inline Equations equations_of(const InitialCondition& ic) {
  return std::visit(
      []<class T>(const T&) {
        if constexpr (requires { T::equations; })
          return T::equations;
        else
          return Equations::euler;
      },
      ic);
}

}  // namespace hydro
