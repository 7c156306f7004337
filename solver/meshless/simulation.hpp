#pragma once
// The MFV / MFM time loop for one kernel (and so one dimension), on the shared particle loop
// (solver/particles/simulation.hpp). One step from a state whose volumes, primitives and
// gradients are current (Hopkins 2015, sect. 2; the MUSCL-Hancock step on particles):
//   fluxes with the face states predicted dt/2 (force pass), Q^{n+1} = Q^n + dt dQ/dt (kick),
//   x^{n+1} = x^n + dt (v^n + v^{n+1}) / 2 (drift), then neighbours, volumes, primitives and
//   gradients at the new positions for the next step;
// sources by Strang splitting around it (solver/sources). Instantiated per kernel in
// meshless_1d.cpp, meshless_2d.cpp, meshless_3d.cpp; tests use it directly to watch a run.
#include <algorithm>
#include <string>

#include "solver/error.hpp"
#include "solver/family.hpp"
#include "solver/first_error.hpp"
#include "solver/kernels/kernels.hpp"
#include "solver/loop.hpp"
#include "solver/meshless/face_fluxes.hpp"
#include "solver/meshless/scheme.hpp"
#include "solver/particles/driver.hpp"
#include "solver/particles/ghosts.hpp"
#include "solver/particles/simulation.hpp"
#include "solver/run_config.hpp"
#include "solver/sources/sources.hpp"

namespace hydro::meshless {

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
        scheme_(make_scheme(config)),
        driver_(particles::domain_of<Dim>(config.scene),
                particles::Walls<Dim>::from_scene(config.scene), ic.size(),
                particles::driver_options(config)),
        field_(sources::make_field(config.scene)),
        heat_(ic) {
    particles::load(p_, ic);
    for (std::size_t i = 0; i < ic.size(); ++i) {
      p_.fields.momentum[i] = p_.m[i] * p_.v[i];
      p_.fields.v_old[i] = p_.v[i];
      p_.fields.energy[i] = heat_.held(ic, i);  // until the first volumes give E
      p_.fields.lambda[i].setZero();            // the face closure's first solve starts from 0
    }
  }

  /// Volumes, primitives and gradients at t = 0. E = m v^2 / 2 + p V / (gamma - 1) with the
  /// kernel volume, so the initial pressure is the prescribed one even where the kernel
  /// smooths a density jump (no pressure blip at a contact at t = 0).
  void start() {
    driver_.neighbours(p_);
    driver_.density(scheme_, p_);
    const double g = scheme_.gas.gamma;
    for (std::size_t i = 0; i < real(); ++i) {
      const double pressure = heat_.pressure(p_.fields.energy[i], p_.fields.W[i][0], g);
      p_.fields.energy[i] =
          0.5 * p_.m[i] * p_.v[i].squaredNorm() + pressure * p_.fields.volume[i] / (g - 1);
      p_.fields.entropy[i] = p_.m[i] * scheme_.gas.entropy_function(p_.fields.W[i][0], pressure);
    }
    driver_.refresh(p_);
    driver_.density(scheme_, p_);
  }

  /// The global step: min over particles of 2 cfl V_i^(1/D) / v_sig,i.
  double time_step() const { return driver_.time_step(scheme_, p_); }

  /// One step S(dt/2) H(dt) S(dt/2) from t.
  void step(double t, double dt) {
    sources::strang_split(
        field_, t, dt, [&](double ts, double h) { apply_sources(ts, h); },
        [&](double, double h) { hydro(h); });
  }

  /// Runs to scene.t_end with the shared loop (limits, dt collapse, failures -> status).
  RunResult run() {
    RunResult r = run_loop(config_, *this, name());
    r.parameters.emplace_back("fallback_particle_steps", static_cast<double>(fallbacks_));
    // The face closure's cost: its sweeps over the pair lists (one to assemble, one per
    // conjugate-gradient iteration, one per true residual); 0 when it is off.
    r.parameters.emplace_back("face_closure_sweeps",
                              static_cast<double>(driver_.between_passes_work()));
    return r;
  }

  std::string name() const { return scheme_.finite_mass ? "mfm" : "mfv"; }
  /// The real particles (what a step advances).
  std::size_t size() const { return real(); }
  /// All particles: the real ones (0 .. real() - 1), then the wall ghosts.
  const P& particles() const { return p_; }
  std::size_t real() const { return driver_.real_count(); }
  const particles::Driver<Dim, K, S>& driver() const { return driver_; }
  const S& scheme() const { return scheme_; }
  /// Particle-steps that used the SPH-style fallback of an ill-conditioned E_i.
  long long fallbacks() const { return fallbacks_; }

  double mass() const {
    double sum = 0;
    for (std::size_t i = 0; i < real(); ++i) sum += p_.m[i];
    return sum;
  }
  Vec<Dim> momentum() const {
    Vec<Dim> sum = Vec<Dim>::Zero();
    for (std::size_t i = 0; i < real(); ++i) sum += p_.fields.momentum[i];
    return sum;
  }
  double energy() const {
    double sum = 0;
    for (std::size_t i = 0; i < real(); ++i) sum += p_.fields.energy[i];
    return sum;
  }

  /// The particles in id order in the layout of DESIGN.md.
  Snapshot snapshot(double t) const {
    return particles::snapshot_of(p_, real(), config_.scene, t, [&](std::size_t i) {
      const auto& w = p_.fields.W[i];
      return particles::ParticleState{w[0], scheme_.gas.internal_energy(w[0], w[Dim + 1]),
                                      w[Dim + 1]};
    });
  }

 private:
  static S make_scheme(const RunConfig& config) {
    S s;
    s.gas = IdealGas{config.scene.gamma};
    s.finite_mass = config.choice.method == "mfm";
    s.face_fluxes = face_fluxes<Dim>(config.choice.riemann, config.choice.limiter, s.finite_mass);
    s.options = family_options<MeshlessOptions>(config.choice);
    s.cfl = config.choice.cfl;
    return s;
  }

  /// Fluxes with face states predicted dt/2, kick, drift, then the new geometry.
  void hydro(double dt) {
    if (field_.active()) driver_.density(scheme_, p_);  // primitives after the source step
    scheme_.half_dt = 0.5 * dt;
    driver_.force(scheme_, p_);
    for (std::size_t i = 0; i < real(); ++i)
      if (p_.fields.geometry[i] == Geometry::sph_fallback) ++fallbacks_;
    driver_.kick(scheme_, p_, dt);
    driver_.drift(scheme_, p_, dt);
    driver_.neighbours(p_);
    driver_.density(scheme_, p_);
  }

  /// Sources on each particle's (m, m v, E) with its position held fixed (seed eq. 45).
  void apply_sources(double t, double dt) {
    auto& f = p_.fields;
    particles::apply_sources(
        field_, t, dt, p_, real(), config_.threads,
        [&](std::size_t i) {
          return Conserved<Dim>{p_.m[i], f.momentum[i], f.energy[i]};
        },
        [&](std::size_t i, const Conserved<Dim>& u) {
          f.momentum[i] = u.momentum;
          f.energy[i] = u.energy;
          p_.v[i] = u.momentum / p_.m[i];
          f.v_old[i] = p_.v[i];
        });
  }

  RunConfig config_;
  S scheme_;
  particles::Driver<Dim, K, S> driver_;
  sources::Field field_;
  particles::InitialHeat heat_;  ///< how the IC gave the particles' heat
  P p_;
  long long fallbacks_ = 0;
};

}  // namespace hydro::meshless
