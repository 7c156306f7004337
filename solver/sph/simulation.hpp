#pragma once
// The SPH time loop for one kernel (and so one dimension): kick-drift-kick leapfrog with a
// global step from the CFL condition on the signal velocity, ending exactly at t_end; sources
// by Strang splitting around each hydro step (solver/sources, as the grid does); stability
// checks that end the run with status unstable and what, where and when. Instantiated per
// kernel in sph_1d.cpp, sph_2d.cpp, sph_3d.cpp; tests use it directly to watch a run.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>
#include <string>

#include "solver/error.hpp"
#include "solver/family.hpp"
#include "solver/first_error.hpp"
#include "solver/kernels/kernels.hpp"
#include "solver/loop.hpp"
#include "solver/particles/driver.hpp"
#include "solver/particles/ghosts.hpp"
#include "solver/particles/simulation.hpp"
#include "solver/particles/smoothing_length.hpp"
#include "solver/run_config.hpp"
#include "solver/sources/sources.hpp"
#include "solver/sph/scheme.hpp"

namespace hydro::sph {

template <kernels::Kernel K>
class Simulation {
 public:
  static constexpr int Dim = K::dimension;
  using S = Scheme<Dim>;
  using P = particles::Particles<Dim, Fields<Dim>>;

  explicit Simulation(const RunConfig& config) : Simulation(config, initial_particles(config)) {}

  /// A run of `config` from the particles of `ic` (positions, velocities, masses, and the
  /// state's pressures or internal energies: particles::InitialHeat) instead of the scene's
  /// initial condition.
  Simulation(const RunConfig& config, const Snapshot& ic)
      : config_(config),
        scheme_{IdealGas{config.scene.gamma}, family_options<SphOptions>(config.choice),
                config.choice.cfl},
        driver_(particles::domain_of<Dim>(config.scene),
                particles::Walls<Dim>::from_scene(config.scene), ic.size(),
                particles::driver_options(config)),
        field_(sources::make_field(config.scene)),
        heat_(ic) {
    particles::load(p_, ic);
    for (std::size_t i = 0; i < ic.size(); ++i) {
      p_.fields.w[i] = p_.v[i];
      p_.fields.alpha[i] = scheme_.options.alpha_switch == ViscositySwitch::none
                               ? scheme_.options.alpha
                               : scheme_.options.alpha_min;
      p_.fields.A[i] = heat_.held(ic, i);  // until the first density pass gives A
    }
  }

  /// Densities and forces at t = 0. A = p / rho^gamma with the SPH density, so the initial
  /// pressure is the prescribed one even where the kernel smooths a density jump (no
  /// pressure blip at a contact at t = 0).
  void start() {
    driver_.neighbours(p_);
    driver_.density(scheme_, p_);
    for (std::size_t i = 0; i < real(); ++i) {
      const double rho = p_.fields.rho[i];
      const double pressure = heat_.pressure(p_.fields.A[i], rho, scheme_.gas.gamma);
      p_.fields.A[i] = scheme_.gas.entropy_function(rho, pressure);
      p_.fields.A_pred[i] = p_.fields.A[i];
    }
    driver_.refresh(p_);
    driver_.force(scheme_, p_);
  }

  /// The global step: min over particles of cfl h_i / v_sig,i.
  double time_step() const { return driver_.time_step(scheme_, p_); }

  /// One step S(dt/2) KDK(dt) S(dt/2) from t.
  void step(double t, double dt) {
    sources::strang_split(
        field_, t, dt, [&](double ts, double h) { apply_sources(ts, h); },
        [&](double, double h) { kdk(h); });
  }

  /// Runs to scene.t_end with the shared loop (limits, dt collapse, failures -> status).
  RunResult run() { return run_loop(config_, *this, "sph"); }

  /// The real particles (what a step advances).
  std::size_t size() const { return real(); }
  /// All particles: the real ones (0 .. real() - 1), then the wall ghosts.
  const P& particles() const { return p_; }
  std::size_t real() const { return driver_.real_count(); }
  const particles::Driver<Dim, K, S>& driver() const { return driver_; }
  const S& scheme() const { return scheme_; }

  /// sum m v (at the current, fully kicked velocities).
  Vec<Dim> momentum() const {
    Vec<Dim> sum = Vec<Dim>::Zero();
    for (std::size_t i = 0; i < real(); ++i) sum += p_.m[i] * p_.v[i];
    return sum;
  }
  /// sum m (v^2 / 2 + u) with u = A rho^(gamma-1) / (gamma - 1).
  double energy() const {
    double sum = 0;
    for (std::size_t i = 0; i < real(); ++i)
      sum += p_.m[i] * (0.5 * p_.v[i].squaredNorm() + internal_energy(i));
    return sum;
  }
  double internal_energy(std::size_t i) const {
    const double g = scheme_.gas.gamma;
    return p_.fields.A[i] * std::pow(p_.fields.rho[i], g - 1) / (g - 1);
  }

  /// The particles in id order in the layout of DESIGN.md.
  Snapshot snapshot(double t) const {
    return particles::snapshot_of(p_, real(), config_.scene, t, [&](std::size_t i) {
      const double rho = p_.fields.rho[i];
      return particles::ParticleState{rho, internal_energy(i),
                                      scheme_.gas.pressure_from_entropy(rho, p_.fields.A[i])};
    });
  }

 private:
  /// Kick dt/2, drift dt, densities and forces at the new positions, kick dt/2.
  void kdk(double dt) {
    if (field_.active()) refresh_forces();
    driver_.kick(scheme_, p_, 0.5 * dt);
    driver_.drift(scheme_, p_, dt);
    driver_.neighbours(p_);
    driver_.density(scheme_, p_);
    driver_.force(scheme_, p_);
    driver_.kick(scheme_, p_, 0.5 * dt);
  }

  /// After a source step the velocities changed but the forces (viscosity depends on
  /// velocity) were computed before it: redo them at the current positions and velocities.
  void refresh_forces() {
    driver_.drift(scheme_, p_, 0);  // v = w, A_pred = A
    driver_.refresh(p_);
    driver_.density(scheme_, p_);
    driver_.force(scheme_, p_);
  }

  /// Sources on each particle's (m, m v, E) with its position held fixed (seed eq. 45): they
  /// change momentum and kinetic energy only, so A stays.
  void apply_sources(double t, double dt) {
    particles::apply_sources(
        field_, t, dt, p_, real(), config_.threads,
        [&](std::size_t i) {
          return Conserved<Dim>{p_.m[i], p_.m[i] * p_.v[i], 0.5 * p_.m[i] * p_.v[i].squaredNorm()};
        },
        [&](std::size_t i, const Conserved<Dim>& u) {
          p_.v[i] = u.momentum / u.rho;
          p_.fields.w[i] = p_.v[i];
        });
  }

  RunConfig config_;
  S scheme_;
  particles::Driver<Dim, K, S> driver_;
  sources::Field field_;
  particles::InitialHeat heat_;  ///< how the IC gave the particles' heat
  P p_;
};

}  // namespace hydro::sph
