#pragma once
// Particle initial conditions. Every generator returns a Snapshot (the same value the HDF5
// and ASCII readers return), with the prescribed state per particle: `densities` holds the
// target density of the state (not an SPH estimate), `pressures` the state pressure,
// `internal_energies` = p / ((gamma - 1) rho_state), and smoothing lengths 0 (the scheme
// solves them). Lattices start half a spacing from the low faces, so that mirror ghosts of
// walls and periodic images continue the lattice without a gap or an overlap.
#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>

#include "solver/ic/profile.hpp"
#include "solver/scene.hpp"
#include "solver/snapshot.hpp"

namespace hydro::ic {

/// Points on a cubic lattice with `resolution` points along axis 0; the spacing along the
/// other axes is fitted to the box (round(L/spacing) points), and the mass per particle gives
/// the state density exactly.
Snapshot cubic_lattice(int dim, const std::array<double, 3>& box, int resolution,
                       const GasState& state, double gamma);

/// A hexagonal (triangular) lattice in 2D, face-centred cubic (close packed) in 3D, the cubic
/// lattice in 1D; `resolution` rows along axis 0, rows fitted to the box on the other axes.
Snapshot hexagonal_lattice(int dim, const std::array<double, 3>& box, int resolution,
                           const GasState& state, double gamma);

/// `count` points uniformly at random in the box (std::mt19937_64 seeded with `seed`).
Snapshot random_uniform(int dim, const std::array<double, 3>& box, std::size_t count,
                        const GasState& state, double gamma, std::uint64_t seed);

/// Two states with equal-mass particles. The denser state has `resolution` particles along
/// axis 0 across the box (spacing L_0 / resolution); each state's spacing follows from
/// m = rho spacing^nu. Planar interface: each side is a lattice anchored half its own spacing
/// from the plane x0, so the gap across the plane is the mean of the two spacings (neither a
/// hole nor a pile-up), the SPH density moves monotonically from one state to the other over
/// one kernel support, and every particle carries its state's exact pressure (a scheme that
/// derives u from p and its own density starts without the pressure blip). Each side is
/// fitted to its region with a whole number of layers, so the outer face may sit up to half a
/// spacing of that side from the box face. With `problem.smoothing` > 0 the planar jump is a
/// logistic step instead, the layers spaced to its density from the box faces inward (their
/// outer layers where the sharp jump's are). Circular interface: each state's lattice is cut
/// by the circle (sphere). With `glass_seed` (planar and sharp only, else Error), each side is
/// instead a glass (ic::glass, seeds glass_seed and glass_seed + 1) relaxed in a periodic box
/// of its own region, as many particles as its mass at the common mass, the two stacked at x0.
Snapshot riemann(int dim, const std::array<double, 3>& box, const RiemannIC& problem,
                 int resolution, double gamma, std::optional<std::uint64_t> glass_seed = {});

/// The particles per axis of a tile (initial.arrangement = "file"): n with N = n^dim; Error
/// naming `file` for another dimension, a box that is no cube or N no such power.
int tile_count(const Snapshot& tile, int dim, const std::string& file);

/// The box filled with copies of Scene::tile (positions in a periodic cube, e.g. a glass from
/// another code): k = resolution / n copies along x (Error unless a whole number), along the
/// other axes as many as fit the box as the cubic lattice's rows do, each copy scaled to its
/// cell; equal masses.
Snapshot tiled(const Scene& scene, int resolution, const GasState& state);

/// The scene's arrangement (Scene::arrangement) of the uniform `state` with `resolution`
/// particles along axis 0: cubic_lattice, hexagonal_lattice, random_uniform with the cubic
/// lattice's particle count and Scene::seed, glass, or tiled. Every arrangement fills the box
/// with equal masses whose total is state.rho times the box volume exactly.
Snapshot arranged(const Scene& scene, int resolution, const GasState& state);

/// The profile of a scene whose density varies along one axis (its mass_profile, the density
/// from its state_at); nullopt for every other scene.
std::optional<AxisProfile> axis_profile(const Scene& scene);

/// The Lagrangian (mass-coordinate) map: moves each particle's coordinate X along
/// profile.axis to the x with cumulative(x) = cumulative(L) X / L, solved by Newton's method
/// safeguarded by bisection to round-off. Applied to a uniform arrangement of the profile's
/// mean density cumulative(L) / L, equal-mass particles then sample rho(x): neighbours along
/// the axis, uniform spacing s apart before the map, end s rho_mean / rho(x_mid) (1 + O(s^2))
/// apart. Masses and other coordinates are unchanged.
void map_to_profile(Snapshot& s, const AxisProfile& profile);

/// The mean particle spacing (box volume / N)^(1/dim).
double mean_spacing(const Snapshot& s);

/// The resolution that particles given by a file stand for: box[0] / mean_spacing, rounded
/// (at least 2): what a sweep point of initial.type = file records.
int equivalent_resolution(const Snapshot& s);

/// The particle IC of a scene: the scene's own particles if it places them (riemann), else
/// the scene's arrangement of its mean density, mapped along the profile's axis where the
/// density varies along one axis (axis_profile), each particle then given the analytic state
/// at its final position (ic::gas_state_at), and the scene's finish_particles (Sedov's
/// energy). Error for advection (grid only) and for an arrangement the scene does not
/// support, naming the case key. A file scene's particles are Scene::particles (Error here).
Snapshot from_scene(const Scene& scene, int resolution);

/// Reads the seed C code's ASCII particle IC: lines `ndim = D` and `npart = N`, then one row
/// per particle, `x m u p` in 1D, `x y m ux uy p` in 2D ('#' starts a comment). Error naming
/// the file and line for a missing header, a bad row, or a truncated file.
Snapshot read_ascii_ic(const std::filesystem::path& path);

/// The particles of the IC file `path` for `scene` (hydro run --ic): a SWIFT / GADGET HDF5 file
/// (told by HDF5's signature; io::read_snapshot) or the seed's ASCII particle IC. Its
/// dimension and (HDF5) box must be the scene's and its particles inside the box; the
/// pressures are the file's, else (gamma - 1) rho u from its densities and internal energies,
/// else (no densities, as in SWIFT's and GADGET's ICs) none: the internal energies u, from
/// which a run takes p = (gamma - 1) rho u at its first kernel density (particles::InitialHeat).
/// Error naming the file and the dataset or attribute otherwise.
Snapshot particles_from_file(const Scene& scene, const std::filesystem::path& path);

}  // namespace hydro::ic
