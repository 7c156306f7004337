#pragma once
// What every particle method (sph, mfv, mfm) does around its scheme, written once: the input
// checks they share, the domain and driver options of a run, loading and the snapshot in id
// order. The time loop is every method's (solver/loop.hpp).
#include <algorithm>
#include <array>
#include <chrono>
#include <numeric>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "solver/error.hpp"
#include "solver/first_error.hpp"
#include "solver/loop.hpp"
#include "solver/particles/cell_grid.hpp"
#include "solver/particles/driver.hpp"
#include "solver/particles/particles.hpp"
#include "solver/sources/sources.hpp"

namespace hydro::particles {

/// Checks what every particle method needs of a RunConfig: what every method does (validate)
/// and eta > 0, each axis periodic on both sides or neither.
void validate_particle_run(const RunConfig& config);

/// The driver options of a run (eta, threads).
DriverOptions driver_options(const RunConfig& config);

/// How an IC gives its particles' heat until the first kernel density gives their pressure:
/// as pressures, or for an IC without pressures (SWIFT's and GADGET's: u and no density) as
/// specific internal energies u, which stand for p = (gamma - 1) rho u at the kernel density.
struct InitialHeat {
  bool specific_energy = false;

  /// Error unless `ic` gives a pressure, or else an internal energy, for every particle.
  explicit InitialHeat(const Snapshot& ic) : specific_energy(ic.pressures.empty()) {
    if ((specific_energy ? ic.internal_energies : ic.pressures).size() != ic.size())
      throw Error("initial particles: " + std::to_string(ic.size()) +
                  " particles but neither a pressure nor an internal energy for each");
  }
  /// What a run holds for particle i until its first kernel density.
  double held(const Snapshot& ic, std::size_t i) const {
    return specific_energy ? ic.internal_energies[i] : ic.pressures[i];
  }
  /// The pressure that `held` stands for at kernel density rho.
  double pressure(double held, double rho, double gamma) const {
    return specific_energy ? (gamma - 1) * rho * held : held;
  }
};

/// The core arrays of `p` from the particles of `ic` (positions, velocities, masses, ids);
/// h = 0, for the driver to solve.
template <int Dim, class Fields>
void load(Particles<Dim, Fields>& p, const Snapshot& ic) {
  p.resize(ic.size());
  for (std::size_t i = 0; i < ic.size(); ++i) {
    for (int d = 0; d < Dim; ++d) {
      p.x[i][d] = ic.coordinates[i][d];
      p.v[i][d] = ic.velocities[i][d];
    }
    p.m[i] = ic.masses[i];
    p.h[i] = 0;
    p.id[i] = ic.ids.empty() ? static_cast<long long>(i) : ic.ids[i];
  }
}

/// The source step (seed eq. 45) on each of the first `count` particles with its position
/// held fixed: `conserved(i)` gives particle i's (m, m v, E), `store(i, u)` takes the result.
template <int Dim, class Fields, class Get, class Store>
void apply_sources(const sources::Field& field, double t, double dt,
                   const Particles<Dim, Fields>& p, std::size_t count, int threads, Get&& conserved,
                   Store&& store) {
  parallel_for(static_cast<long>(count), threads, [&](long ii) {
    const auto i = static_cast<std::size_t>(ii);
    Conserved<Dim> u = conserved(i);
    sources::apply<Dim>(field, t, dt, p.x[i], u);
    store(i, u);
  });
}

/// The box of a scene and its periodic axes (the others have walls: Walls::from_scene).
template <int Dim>
Domain<Dim> domain_of(const Scene& scene) {
  Domain<Dim> d;
  for (int a = 0; a < Dim; ++a) {
    d.box[a] = scene.box[a];
    d.periodic[a] = scene.boundary[a][0] == Boundary::periodic;
  }
  return d;
}

/// The thermodynamic state a method reports for one particle.
struct ParticleState {
  double rho = 0, u = 0, p = 0;
};

/// The first `count` particles (the real ones; wall ghosts follow them) in id order in the
/// layout of DESIGN.md; state(i) gives particle i's density, specific internal energy and
/// pressure.
template <int Dim, class Fields, class State>
Snapshot snapshot_of(const Particles<Dim, Fields>& p, std::size_t count, const Scene& scene,
                     double t, State&& state) {
  Snapshot s;
  s.dimension = Dim;
  s.time = t;
  s.box = scene.box;
  std::vector<std::size_t> order(count);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return p.id[a] < p.id[b]; });
  for (std::size_t i : order) {
    std::array<double, 3> x{0, 0, 0}, v{0, 0, 0};
    for (int d = 0; d < Dim; ++d) {
      x[d] = p.x[i][d];
      v[d] = p.v[i][d];
    }
    const ParticleState w = state(i);
    s.coordinates.push_back(x);
    s.velocities.push_back(v);
    s.masses.push_back(p.m[i]);
    s.densities.push_back(w.rho);
    s.internal_energies.push_back(w.u);
    s.pressures.push_back(w.p);
    s.smoothing_lengths.push_back(p.h[i]);
    s.ids.push_back(p.id[i]);
  }
  return s;
}

}  // namespace hydro::particles
