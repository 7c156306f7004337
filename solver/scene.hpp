#pragma once
// What a case's scene fixes, whatever the method: dimension, gas, box and boundaries, the
// initial condition (one of the scene list, ic/scenes.hpp), the sources and (particle
// methods) the arrangement.
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <variant>
#include <vector>
#include "solver/equations.hpp"
#include "solver/ic/scenes.hpp"
#include "solver/keys.hpp"
#include "solver/names.hpp"
#include "solver/setting.hpp"
#include "solver/snapshot.hpp"
#include "solver/sources/config.hpp"

namespace hydro {

enum class Boundary { periodic, reflective, transmissive };
inline constexpr NameTable<Boundary, 3> boundary_names{{{"periodic", Boundary::periodic},
                                                        {"reflective", Boundary::reflective},
                                                        {"transmissive", Boundary::transmissive}}};

/// How particle methods place their particles before a scene's profile is applied (case key
/// `initial.arrangement`; grid methods ignore it). A new arrangement: one value here and one
/// case in ic::arranged.
enum class Arrangement { cubic, hexagonal, random, glass, file };
inline constexpr NameTable<Arrangement, 5> arrangement_names{{{"cubic", Arrangement::cubic},
                                                              {"hexagonal", Arrangement::hexagonal},
                                                              {"random", Arrangement::random},
                                                              {"glass", Arrangement::glass},
                                                              {"file", Arrangement::file}}};

/// What a particle keeps of its state where the kernel density differs from the state's
/// density at t = 0 (case key `initial.heat`; grid methods start from the states' cell
/// averages either way): the pressure, so that a contact starts in pressure equilibrium, or the
/// specific internal energy u = p / ((gamma - 1) rho), as SWIFT's and GADGET's IC files give
/// it, so that p = (gamma - 1) rho_kernel u is as smooth as the kernel density.
enum class Heat { pressure, energy };
inline constexpr NameTable<Heat, 2> heat_names{
    {{"pressure", Heat::pressure}, {"energy", Heat::energy}}};

/// What the case's scene fixes, independent of the sweep point (case keys: the top level,
/// [initial] and [sources]).
struct Scene : Setting {
  double t_end = 0.1;
  /// boundary[axis][side], side 0 = low, 1 = high.
  std::array<std::array<Boundary, 2>, 3> boundary{};
  InitialCondition initial;
  Sources sources;
  Arrangement arrangement = Arrangement::cubic;  ///< particle methods only
  Heat heat = Heat::pressure;                    ///< particle methods only
  std::uint64_t seed = 1;  ///< of Arrangement::random and glass (its random start)
  /// Arrangement::file: the tile file as the case gives it (the loader resolves it), and its
  /// particles, read by the loader (ic::tiled repeats them).
  std::string arrangement_file;
  std::shared_ptr<const Snapshot> tile;
  /// Times in [0, t_end], increasing, at which a run shows its state to RunConfig::observe;
  /// steps are cut to end on them, as on t_end.
  std::vector<double> output_times;
  /// Particles read from an IC file (initial.type = file, hydro run --ic;
  /// ic::particles_from_file): particle methods start from them instead of placing their
  /// own. Empty otherwise.
  std::shared_ptr<const Snapshot> particles;

  template <class K>
  void keys(K& k) {
    k.integer(dimension, {"dimension", "1, 2 or 3", range::in(1, 3)});
    k.real(gamma, {"gamma", "adiabatic index", range::above(1)});
    k.real(t_end, {"t_end", "end time", range::at_least(0), true});
    k.point(box, {"box", "box side: one number for every axis or one per axis", range::positive()});
    k.boundary(boundary, {"boundary", "one name, or per axis a name or [low, high]"});
    k.one_of(initial,
             {"initial",
              "the initial condition, named by initial.type",
              {},
              true,
              {},
              "initial condition"},
             [&](auto& t) { particle_keys(t); });
    k.table(sources, {"sources", "external accelerations"});
  }

 private:
  /// The keys of [initial] that place particles (a scalar scene has none, a file its own).
  template <class K>
  void particle_keys(K& k) {
    if (!k.applies(equations_of(initial) == Equations::euler &&
                   !std::holds_alternative<FileIC>(initial)))
      return;
    k.choice(arrangement, arrangement_names,
             {"arrangement",
              "particle methods: the particles before the scene's profile (glass: random "
              "relaxed by ic::glass in a periodic box, riemann: one per state's region; file: "
              "copies of the tile "
              "initial.arrangement_file); grid methods ignore it"});
    if (k.applies(arrangement == Arrangement::file))
      k.text(arrangement_file,
             {"arrangement_file",
              "arrangement file: a tile of particles in a periodic cube (a glass from another "
              "code, HDF5), N = n^dim; resolutions are multiples of n; relative to the case "
              "file's folder (to the working folder in --set)",
              {},
              true});
    k.choice(heat, heat_names,
             {"heat",
              "particle methods: what each particle keeps of its state where the kernel "
              "density differs from the state's at t = 0: pressure (a contact starts in "
              "pressure equilibrium) or energy (the specific internal energy p / ((gamma - 1) "
              "rho), as SWIFT's and GADGET's IC files give it; p then follows the kernel "
              "density); grid methods ignore it"});
    const auto* riemann = std::get_if<RiemannIC>(&initial);
    const bool glass_per_state = riemann && !riemann->circular && riemann->smoothing == 0;
    k.check(!riemann || arrangement == Arrangement::cubic ||
                (arrangement == Arrangement::glass && glass_per_state),
            "arrangement",
            "riemann places a cubic lattice per state, or a glass per state for a sharp planar "
            "jump: \"cubic\", or \"glass\" with circular = false and smoothing = 0");
    bool periodic = true;
    for (int d = 0; d < dimension; ++d)
      periodic = periodic && boundary[static_cast<std::size_t>(d)][0] == Boundary::periodic;
    k.check(arrangement != Arrangement::glass || periodic || riemann, "arrangement",
            "glass is relaxed in a periodic box: needs boundary = \"periodic\" on every axis");
    if (k.applies(arrangement == Arrangement::random || arrangement == Arrangement::glass))
      k.integer(seed, {"seed",
                       "arrangement random or glass: seed of its std::mt19937_64 (glass: "
                       "of its random start)",
                       range::at_least(0)});
  }
};

/// Checks the scene against its declaration (keys::validate: dimension, gamma, box, the
/// initial condition's ranges and checks, the sources); throws Error naming the key (for
/// example `initial.left.p`).
void validate(const Scene& scene);

}  // namespace hydro
