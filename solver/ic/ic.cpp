#include "solver/ic/ic.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "solver/error.hpp"
#include "solver/ic/initial_state.hpp"
#include "solver/ic/relax.hpp"
#include "solver/io/snapshot.hpp"

namespace hydro::ic {
namespace {

void check_common(int dim, const std::array<double, 3>& box, int resolution, double gamma) {
  if (dim < 1 || dim > 3) throw Error("initial condition: dimension must be 1, 2 or 3");
  for (int d = 0; d < dim; ++d)
    if (!(box[d] > 0)) throw Error("initial condition: box sizes must be positive");
  if (resolution < 1) throw Error("initial condition: resolution must be at least 1");
  if (!(gamma > 1)) throw Error("initial condition: gamma must exceed 1");
}

void check_state(const GasState& s, const char* which) {
  if (!(s.rho > 0) || !(s.p > 0))
    throw Error(std::string("initial condition: ") + which +
                " state needs positive density and pressure");
}

/// Appends one particle of `state` at x.
void add(Snapshot& s, const std::array<double, 3>& x, double mass, const GasState& state,
         double gamma) {
  s.coordinates.push_back(x);
  s.velocities.push_back(state.v);
  s.masses.push_back(mass);
  s.densities.push_back(state.rho);
  s.pressures.push_back(state.p);
  s.internal_energies.push_back(state.p / ((gamma - 1) * state.rho));
  s.smoothing_lengths.push_back(0);
  s.ids.push_back(static_cast<long long>(s.ids.size()));
}

Snapshot empty(int dim, const std::array<double, 3>& box) {
  Snapshot s;
  s.dimension = dim;
  s.box = box;
  for (int d = dim; d < 3; ++d) s.box[d] = 1;
  return s;
}

/// Points per transverse axis fitted to the box for a nominal spacing.
std::array<int, 3> transverse_counts(int dim, const std::array<double, 3>& box, double spacing) {
  std::array<int, 3> n{1, 1, 1};
  for (int d = 1; d < dim; ++d) n[d] = std::max(1, static_cast<int>(std::lround(box[d] / spacing)));
  return n;
}

/// Calls f(x) for the cubic lattice with the given spacings per axis, starting half a
/// spacing above `lo` and `count` points per axis.
void for_each_lattice_point(const std::array<double, 3>& lo, const std::array<double, 3>& dx,
                            const std::array<int, 3>& count,
                            const std::function<void(const std::array<double, 3>&)>& f) {
  for (int k = 0; k < count[2]; ++k)
    for (int j = 0; j < count[1]; ++j)
      for (int i = 0; i < count[0]; ++i)
        f({lo[0] + (i + 0.5) * dx[0], lo[1] + (j + 0.5) * dx[1], lo[2] + (k + 0.5) * dx[2]});
}

/// A planar jump from `left` to `right` smoothed over a logistic step of `width` (0: sharp):
/// the state at signed distance s from the plane, and the mass per unit area between the
/// plane and distance d on one side (closed form: the logistic integrates to the softplus).
struct SmoothedJump {
  GasState left, right;
  double width = 0;

  bool sharp() const { return width == 0; }
  /// The right state's share at signed distance s: 1 / (1 + exp(-s / width)).
  double share(double s) const { return 1 / (1 + std::exp(-s / width)); }
  GasState at(double s) const {
    const double f = share(s);
    GasState g;
    g.rho = left.rho + (right.rho - left.rho) * f;
    g.p = left.p + (right.p - left.p) * f;
    for (int d = 0; d < 3; ++d) g.v[d] = left.v[d] + (right.v[d] - left.v[d]) * f;
    return g;
  }
  /// Mass per unit area between the plane and distance d >= 0 on side 0 (left) or 1 (right).
  double mass_to(double d, int side) const {
    if (sharp()) return d * (side == 0 ? left.rho : right.rho);
    const auto softplus = [](double z) {
      return std::max(z, 0.0) + std::log1p(std::exp(-std::abs(z)));
    };
    const double excess = (right.rho - left.rho) * width;
    return left.rho * d + excess * (side == 0 ? std::numbers::ln2 - softplus(-d / width)
                                              : softplus(d / width) - std::numbers::ln2);
  }
  /// The distance at which mass_to(d, side) reaches `mass` (bisection: the density lies
  /// between the two states', so the root lies in [0, mass / the lower density]).
  double distance_of(double mass, int side) const {
    double lo = 0, hi = mass / std::min(left.rho, right.rho);
    for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; ++i) {
      const double mid = 0.5 * (lo + hi);
      (mass_to(mid, side) < mass ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  }
};

}  // namespace

Snapshot cubic_lattice(int dim, const std::array<double, 3>& box, int resolution,
                       const GasState& state, double gamma) {
  check_common(dim, box, resolution, gamma);
  check_state(state, "uniform");
  Snapshot s = empty(dim, box);
  const double spacing = box[0] / resolution;
  std::array<int, 3> n = transverse_counts(dim, box, spacing);
  n[0] = resolution;
  std::array<double, 3> dx{spacing, 1, 1};
  double volume = spacing;
  for (int d = 1; d < dim; ++d) {
    dx[d] = box[d] / n[d];
    volume *= dx[d];
  }
  const double mass = state.rho * volume;
  for_each_lattice_point({0, 0, 0}, dx, n, [&](const auto& x) { add(s, x, mass, state, gamma); });
  return s;
}

Snapshot hexagonal_lattice(int dim, const std::array<double, 3>& box, int resolution,
                           const GasState& state, double gamma) {
  if (dim == 1) return cubic_lattice(dim, box, resolution, state, gamma);
  check_common(dim, box, resolution, gamma);
  check_state(state, "uniform");
  Snapshot s = empty(dim, box);
  const double a = box[0] / resolution;  // nearest-neighbour distance along a row
  if (dim == 2) {
    // Rows of spacing a along x, every other row shifted by a/2, row distance a sqrt(3)/2
    // fitted to an even number of rows (so the pattern is periodic in y).
    int rows = static_cast<int>(std::lround(box[1] / (a * std::sqrt(3.0) / 2)));
    rows = std::max(2, rows + rows % 2);
    const double dy = box[1] / rows;
    const double mass = state.rho * a * dy;
    for (int j = 0; j < rows; ++j)
      for (int i = 0; i < resolution; ++i)
        add(s, {(i + 0.25 + 0.5 * (j % 2)) * a, (j + 0.5) * dy, 0}, mass, state, gamma);
    return s;
  }
  // fcc: cubic cells of side c = a sqrt(2) with four points each; `resolution` counts
  // points along x (two per cell), rounded up to whole cells.
  const int cells_x = std::max(1, (resolution + 1) / 2);
  const double c = box[0] / cells_x;
  const int cells_y = std::max(1, static_cast<int>(std::lround(box[1] / c)));
  const int cells_z = std::max(1, static_cast<int>(std::lround(box[2] / c)));
  const std::array<double, 3> side{c, box[1] / cells_y, box[2] / cells_z};
  const double mass = state.rho * side[0] * side[1] * side[2] / 4;
  const double basis[4][3] = {
      {0.25, 0.25, 0.25}, {0.75, 0.75, 0.25}, {0.75, 0.25, 0.75}, {0.25, 0.75, 0.75}};
  for (int k = 0; k < cells_z; ++k)
    for (int j = 0; j < cells_y; ++j)
      for (int i = 0; i < cells_x; ++i)
        for (const auto& b : basis)
          add(s, {(i + b[0]) * side[0], (j + b[1]) * side[1], (k + b[2]) * side[2]}, mass, state,
              gamma);
  return s;
}

Snapshot random_uniform(int dim, const std::array<double, 3>& box, std::size_t count,
                        const GasState& state, double gamma, std::uint64_t seed) {
  check_common(dim, box, 1, gamma);
  check_state(state, "uniform");
  if (count == 0) throw Error("initial condition: random_uniform needs at least one particle");
  Snapshot s = empty(dim, box);
  double volume = 1;
  for (int d = 0; d < dim; ++d) volume *= box[d];
  const double mass = state.rho * volume / static_cast<double>(count);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  for (std::size_t i = 0; i < count; ++i) {
    std::array<double, 3> x{0, 0, 0};
    for (int d = 0; d < dim; ++d) x[d] = u(rng) * box[d];
    add(s, x, mass, state, gamma);
  }
  return s;
}

Snapshot riemann(int dim, const std::array<double, 3>& box, const RiemannIC& problem,
                 int resolution, double gamma, std::optional<std::uint64_t> glass_seed) {
  check_common(dim, box, resolution, gamma);
  check_state(problem.left, "left");
  check_state(problem.right, "right");
  if (problem.axis < 0 || problem.axis >= dim)
    throw Error("initial condition: riemann axis " + std::to_string(problem.axis) +
                " outside the dimension");
  Snapshot s = empty(dim, box);
  const double dense = std::max(problem.left.rho, problem.right.rho);
  const double mass = dense * std::pow(box[0] / resolution, dim);  // equal for every particle
  const int a = problem.axis;

  /// Spacings for `state`: transverse counts fitted to the box, the spacing along the
  /// interface normal `normal` set so that mass / cell volume is the state density exactly.
  auto spacings = [&](const GasState& state, int normal, std::array<int, 3>& n) {
    const double ideal = std::pow(mass / state.rho, 1.0 / dim);
    std::array<double, 3> dx{1, 1, 1};
    double transverse = 1;
    for (int d = 0; d < dim; ++d) {
      if (d == normal) continue;
      n[d] = std::max(1, static_cast<int>(std::lround(box[d] / ideal)));
      dx[d] = box[d] / n[d];
      transverse *= dx[d];
    }
    if (normal >= 0) dx[normal] = mass / (state.rho * transverse);
    return dx;
  };

  if (!problem.circular) {
    if (!(problem.x0 > 0 && problem.x0 < box[a]))
      throw Error("initial condition: riemann x0 must lie inside the box");
    if (glass_seed) {
      if (problem.smoothing > 0)
        throw Error("initial condition: riemann with a glass per state needs a sharp jump");
      // Each side a glass relaxed in a periodic box of its own region, the two stacked at x0
      // (SWIFT's 3D shock tubes stack glass cubes so): no lattice rows for a planar shock to
      // compress into an anisotropic lattice, whose x neighbours then pair (docs/3d-2026-12-24.md).
      for (int side = 0; side < 2; ++side) {
        const GasState& state = side == 0 ? problem.left : problem.right;
        std::array<double, 3> region = box;
        region[a] = side == 0 ? problem.x0 : box[a] - problem.x0;
        double volume = 1;
        for (int d = 0; d < dim; ++d) volume *= region[d];
        const auto count =
            static_cast<std::size_t>(std::max(1.0, std::round(state.rho * volume / mass)));
        const Snapshot g = glass(dim, region, count, state, gamma, *glass_seed + side);
        for (std::size_t i = 0; i < g.size(); ++i) {
          std::array<double, 3> x = g.coordinates[i];
          if (side == 1) x[a] += problem.x0;
          add(s, x, g.masses[i], state, gamma);
        }
      }
      return s;
    }
    const GasState& denser = problem.left.rho >= problem.right.rho ? problem.left : problem.right;
    std::array<int, 3> unused{1, 1, 1};
    const SmoothedJump jump{problem.left, problem.right,
                            problem.smoothing * spacings(denser, a, unused)[a]};
    for (int side = 0; side < 2; ++side) {
      const GasState& state = side == 0 ? problem.left : problem.right;
      std::array<int, 3> n{1, 1, 1};
      const std::array<double, 3> dx = spacings(state, a, n);
      const double width = side == 0 ? problem.x0 : box[a] - problem.x0;
      // Sharp: layers at x0 -/+ (k + 1/2) dx, the outermost keeping more than dx / 4 from the
      // box face (a layer on the face would coincide with its own wall ghost: h collapses).
      // Smoothed: anchored at the box face instead, so that the outer layers sit where the
      // sharp jump puts them (a boundary that starts off its lattice sends its own start-up
      // pulse): the layer j-th from the face at (j + 1/2) layer masses from it, the innermost
      // keeping more than a quarter layer's mass from the plane.
      const double layer_mass = state.rho * dx[a];
      const double total = jump.mass_to(width, side);
      n[a] = jump.sharp() ? std::max(1, static_cast<int>(std::ceil(width / dx[a] + 0.25)) - 1)
                          : std::max(1, static_cast<int>(std::floor(total / layer_mass + 0.25)));
      std::array<std::vector<double>, 3> at;
      for (int d = 0; d < 3; ++d)
        for (int i = 0; i < n[d]; ++i) at[d].push_back((i + 0.5) * dx[d]);
      for (int k = 0; k < n[a]; ++k) {  // ascending along the axis
        const double from_face = (side == 0 ? k + 0.5 : n[a] - k - 0.5) * layer_mass;
        at[a][k] =
            jump.sharp()
                ? (side == 0 ? problem.x0 - n[a] * dx[a] : problem.x0) + (k + 0.5) * dx[a]
                : problem.x0 + (side == 0 ? -1 : 1) * jump.distance_of(total - from_face, side);
      }
      for (double z : at[2])
        for (double y : at[1])
          for (double x : at[0]) {
            const std::array<double, 3> point{x, y, z};
            add(s, point, mass, jump.sharp() ? state : jump.at(point[a] - problem.x0), gamma);
          }
    }
    return s;
  }
  // Circular: each state's lattice over the whole box, cut by the sphere around the centre.
  for (int side = 0; side < 2; ++side) {
    const GasState& state = side == 0 ? problem.left : problem.right;
    std::array<int, 3> n{1, 1, 1};
    const std::array<double, 3> dx = spacings(state, -1, n);  // every axis fitted
    double volume = 1;
    for (int d = 0; d < dim; ++d) volume *= dx[d];
    const double m = state.rho * volume;  // within rounding of the common mass
    for_each_lattice_point({0, 0, 0}, dx, n, [&](const auto& x) {
      double r2 = 0;
      for (int d = 0; d < dim; ++d) r2 += (x[d] - 0.5 * box[d]) * (x[d] - 0.5 * box[d]);
      if ((r2 < problem.radius * problem.radius) == (side == 0)) add(s, x, m, state, gamma);
    });
  }
  return s;
}

int tile_count(const Snapshot& tile, int dim, const std::string& file) {
  if (tile.dimension != dim)
    throw Error(file + ": a tile of dimension " + std::to_string(tile.dimension) +
                ", the case's dimension is " + std::to_string(dim));
  for (int d = 1; d < dim; ++d)
    if (tile.box[d] != tile.box[0])
      throw Error(file + ": attribute 'Header/BoxSize': a tile is a cube, this box is not");
  const auto n =
      static_cast<int>(std::lround(std::pow(static_cast<double>(tile.size()), 1.0 / dim)));
  if (n < 1 || std::pow(n, dim) != static_cast<double>(tile.size()))
    throw Error(file + ": " + std::to_string(tile.size()) + " particles: a tile holds n^" +
                std::to_string(dim) + " (n per axis)");
  return n;
}

Snapshot tiled(const Scene& scene, int resolution, const GasState& state) {
  check_common(scene.dimension, scene.box, resolution, scene.gamma);
  check_state(state, "uniform");
  if (!scene.tile) throw Error("initial.arrangement: file: its tile was not read");
  const Snapshot& tile = *scene.tile;
  const int n = tile_count(tile, scene.dimension, scene.arrangement_file);
  if (resolution % n != 0)
    throw Error("initial.arrangement_file: resolution " + std::to_string(resolution) +
                " is not a multiple of the tile's " + std::to_string(n) + " particles per axis");
  // Tiles per axis as the cubic lattice fits its rows: k along x, the others fitted to the box.
  std::array<int, 3> k =
      transverse_counts(scene.dimension, scene.box, scene.box[0] * n / resolution);
  k[0] = resolution / n;
  std::array<double, 3> side{1, 1, 1};
  double volume = 1;
  for (int d = 0; d < scene.dimension; ++d) {
    side[d] = scene.box[d] / k[d];
    volume *= scene.box[d];
  }
  Snapshot s = empty(scene.dimension, scene.box);
  const double mass = state.rho * volume / (static_cast<double>(tile.size()) * k[0] * k[1] * k[2]);
  for_each_lattice_point({0, 0, 0}, {1, 1, 1}, k, [&](const auto& corner) {
    for (const auto& y : tile.coordinates) {
      std::array<double, 3> x{0, 0, 0};
      for (int d = 0; d < scene.dimension; ++d) {
        // The lattice point is the tile's centre, half a unit above its corner.
        x[d] = (corner[d] - 0.5 + y[d] / tile.box[d]) * side[d];
      }
      add(s, x, mass, state, scene.gamma);
    }
  });
  return s;
}

Snapshot arranged(const Scene& scene, int resolution, const GasState& state) {
  switch (scene.arrangement) {
    case Arrangement::file:
      return tiled(scene, resolution, state);
    case Arrangement::cubic:
      return cubic_lattice(scene.dimension, scene.box, resolution, state, scene.gamma);
    case Arrangement::hexagonal:
      return hexagonal_lattice(scene.dimension, scene.box, resolution, state, scene.gamma);
    case Arrangement::random:
    case Arrangement::glass: {
      check_common(scene.dimension, scene.box, resolution, scene.gamma);
      const std::array<int, 3> n =
          transverse_counts(scene.dimension, scene.box, scene.box[0] / resolution);
      const auto count = static_cast<std::size_t>(resolution) * n[1] * n[2];
      if (scene.arrangement == Arrangement::random)
        return random_uniform(scene.dimension, scene.box, count, state, scene.gamma, scene.seed);
      for (int d = 0; d < scene.dimension; ++d)
        if (scene.boundary[d][0] != Boundary::periodic)
          throw Error(
              "initial.arrangement: glass needs a periodic box (its relaxation has no "
              "walls)");
      return glass(scene.dimension, scene.box, count, state, scene.gamma, scene.seed);
    }
  }
  throw Error("initial.arrangement: unknown arrangement");
}

namespace {

/// The x in [0, L] with profile.cumulative(x) = target: Newton steps kept inside a bracket
/// that every evaluation narrows (bisection when a step leaves it), so it always converges;
/// it stops when the step or the bracket reaches round-off of L.
double invert_cumulative(const AxisProfile& profile, double target, double L) {
  double lo = 0, hi = L;
  double x = target / profile.cumulative(L) * L;
  const double tolerance = 4 * std::numeric_limits<double>::epsilon() * L;
  for (int it = 0; it < 200 && hi - lo > tolerance; ++it) {
    const double g = profile.cumulative(x) - target;
    if (g == 0) return x;
    (g < 0 ? lo : hi) = x;
    double next = x - g / profile.density(x);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    const double step = std::abs(next - x);
    x = next;
    if (step <= tolerance) break;
  }
  return x;
}

}  // namespace

std::optional<AxisProfile> axis_profile(const Scene& scene) {
  return std::visit(
      [&](const auto& ic) -> std::optional<AxisProfile> {
        if constexpr (requires { ic.mass_profile(scene); }) {
          const MassProfile m = ic.mass_profile(scene);
          const int axis = m.axis;
          // The density of the state (the one definition the grid also uses).
          auto density = [scene, axis](double x) {
            Point point{0, 0, 0};
            point[static_cast<std::size_t>(axis)] = x;
            return gas_state_at(scene, point).rho;
          };
          return AxisProfile{axis, density, m.cumulative};
        } else {
          return std::nullopt;
        }
      },
      scene.initial);
}

void map_to_profile(Snapshot& s, const AxisProfile& profile) {
  const double L = s.box[static_cast<std::size_t>(profile.axis)];
  const double total = profile.cumulative(L);
  if (!(total > 0)) throw Error("initial condition: the density profile has no mass");
  for (auto& x : s.coordinates) {
    double& coordinate = x[static_cast<std::size_t>(profile.axis)];
    coordinate = invert_cumulative(profile, total * coordinate / L, L);
  }
}

double mean_spacing(const Snapshot& s) {
  double volume = 1;
  for (int d = 0; d < s.dimension; ++d) volume *= s.box[d];
  return std::pow(volume / static_cast<double>(s.size()), 1.0 / s.dimension);
}

int equivalent_resolution(const Snapshot& s) {
  return static_cast<int>(std::max(2.0, std::round(s.box[0] / mean_spacing(s))));
}

namespace {

/// The scene's arrangement of its mean density, mapped along its profile's axis, each
/// particle given the scene's state at its position.
Snapshot arranged_states(const Scene& scene, int resolution) {
  const std::optional<AxisProfile> profile = axis_profile(scene);
  GasState mean = gas_state_at(scene, {0, 0, 0}, scene.box[0] / resolution);
  if (profile) {
    const double L = scene.box[static_cast<std::size_t>(profile->axis)];
    mean.rho = profile->cumulative(L) / L;
  }
  mean.p = 1;  // the arrangement needs the density only; the states are set below
  Snapshot s = arranged(scene, resolution, mean);
  if (profile) map_to_profile(s, *profile);
  const double spacing = mean_spacing(s);
  const double g1 = scene.gamma - 1;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const GasState state = gas_state_at(scene, s.coordinates[i], spacing);
    s.velocities[i] = state.v;
    s.densities[i] = state.rho;
    s.pressures[i] = state.p;
    s.internal_energies[i] = state.p / (g1 * state.rho);
  }
  return s;
}

}  // namespace

Snapshot from_scene(const Scene& scene, int resolution) {
  validate(scene);
  return std::visit(
      [&]<class T>(const T& ic) {
        if constexpr (std::is_same_v<T, FileIC>) {
          throw Error(
              "initial condition: file: its particles are Scene::particles, read by "
              "the case loader from initial.path");
          return Snapshot{};
        } else if constexpr (!requires { ic.state_at(scene, Point{}, 0.0); }) {
          throw Error(std::string("initial condition: ") + std::string(T::name) +
                      " is a grid-only scene (no particles)");
          return Snapshot{};
        } else if constexpr (requires { ic.particles(scene, resolution); }) {
          // Scene::keys allows only the arrangements these place themselves.
          return ic.particles(scene, resolution);
        } else {
          if constexpr (requires { ic.check_particles(scene); }) ic.check_particles(scene);
          Snapshot s = arranged_states(scene, resolution);
          if constexpr (requires { ic.finish_particles(scene, s); }) ic.finish_particles(scene, s);
          return s;
        }
      },
      scene.initial);
}

}  // namespace hydro::ic

namespace hydro {

Snapshot RiemannIC::particles(const Scene& s, int resolution) const {
  std::optional<std::uint64_t> glass_seed;
  if (s.arrangement == Arrangement::glass) glass_seed = s.seed;
  return ic::riemann(s.dimension, s.box, *this, resolution, s.gamma, glass_seed);
}

void SedovIC::finish_particles(const Setting& setting, Snapshot& s) const {
  // The particle sum sum_i m_i (u_i - u0) is a quadrature of the Gaussian: on a lattice it
  // is the midpoint rule, off by 2 exp(-2 pi^2 w^2 / s^2) (negligible for w >= 1.5 s but
  // O(1) for a fixed radius narrower than a coarse spacing), and on a random arrangement a
  // Monte Carlo sum with an O(1) error from the few particles inside the width. Rescaling
  // the excess pressure makes the particles carry the blast's energy exactly, so the
  // Sedov solution they converge to is the one of the reference's E.
  const double g1 = setting.gamma - 1;
  double excess = 0;
  for (std::size_t i = 0; i < s.size(); ++i)
    excess += s.masses[i] * (s.pressures[i] - p0) / (g1 * rho0);
  if (!(excess > 0))
    throw Error(std::string("initial.") + (radius_cells > 0 ? "radius_cells" : "radius") +
                ": the Gaussian deposition reaches no particle (width far below the spacing)");
  const double scale = box_energy(setting, ic::mean_spacing(s)) / excess;
  for (std::size_t i = 0; i < s.size(); ++i) {
    s.pressures[i] = p0 + scale * (s.pressures[i] - p0);
    s.internal_energies[i] = s.pressures[i] / (g1 * rho0);
  }
}

}  // namespace hydro

namespace hydro::ic {

Snapshot read_ascii_ic(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw Error(path.string() + ": cannot open");
  auto fail = [&](long line, const std::string& what) -> Error {
    return Error(path.string() + ":" + std::to_string(line) + ": " + what);
  };
  int ndim = 0;
  long npart = -1;
  long line_no = 0;
  std::string line;
  Snapshot s;
  // Header: `key = value` lines until both are known.
  while ((ndim == 0 || npart < 0) && std::getline(in, line)) {
    ++line_no;
    line = line.substr(0, line.find('#'));
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const auto eq = line.find('=');
    if (eq == std::string::npos) throw fail(line_no, "expected `ndim = D` or `npart = N`");
    std::istringstream key_in(line.substr(0, eq)), value_in(line.substr(eq + 1));
    std::string key, rest;
    long value = 0;
    key_in >> key;
    if (!(value_in >> value) || (value_in >> rest)) throw fail(line_no, "bad value of " + key);
    if (key == "ndim") {
      if (value != 1 && value != 2) throw fail(line_no, "ndim must be 1 or 2");
      ndim = static_cast<int>(value);
    } else if (key == "npart") {
      if (value < 1) throw fail(line_no, "npart must be positive");
      npart = value;
    } else {
      throw fail(line_no, "unknown key '" + key + "' (known: ndim, npart)");
    }
  }
  if (ndim == 0 || npart < 0)
    throw fail(line_no,
               std::string("file ends before the header gives ") + (ndim == 0 ? "ndim" : "npart"));
  s.dimension = ndim;
  const std::size_t columns = ndim == 1 ? 4 : 6;
  while (static_cast<long>(s.size()) < npart && std::getline(in, line)) {
    ++line_no;
    line = line.substr(0, line.find('#'));
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::istringstream row(line);
    std::vector<double> v;
    double value = 0;
    while (row >> value) v.push_back(value);
    if (!row.eof() || v.size() != columns)
      throw fail(line_no, "expected " + std::to_string(columns) + " numbers (" +
                              (ndim == 1 ? "x m u p" : "x y m ux uy p") + ")");
    if (ndim == 1) {
      s.coordinates.push_back({v[0], 0, 0});
      s.masses.push_back(v[1]);
      s.velocities.push_back({v[2], 0, 0});
      s.pressures.push_back(v[3]);
    } else {
      s.coordinates.push_back({v[0], v[1], 0});
      s.masses.push_back(v[2]);
      s.velocities.push_back({v[3], v[4], 0});
      s.pressures.push_back(v[5]);
    }
    if (!(s.masses.back() > 0)) throw fail(line_no, "mass must be positive");
    s.smoothing_lengths.push_back(0);
    s.ids.push_back(static_cast<long long>(s.ids.size()));
  }
  if (static_cast<long>(s.size()) < npart)
    throw fail(line_no, "truncated: npart = " + std::to_string(npart) + " but only " +
                            std::to_string(s.size()) + " particle rows");
  while (std::getline(in, line)) {
    ++line_no;
    line = line.substr(0, line.find('#'));
    if (line.find_first_not_of(" \t\r") != std::string::npos)
      throw fail(line_no, "more particle rows than npart = " + std::to_string(npart));
  }
  return s;
}

namespace {

/// Whether `path` starts with HDF5's signature (a file without a user block).
bool is_hdf5(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  char head[8] = {};
  in.read(head, sizeof head);
  return in.gcount() == 8 && std::string(head, 8) == "\x89HDF\r\n\x1a\n";
}

}  // namespace

Snapshot particles_from_file(const Scene& scene, const std::filesystem::path& path) {
  const std::string file = path.string();
  if (!std::filesystem::is_regular_file(path)) throw Error(file + ": no such IC file");
  const bool hdf5 = is_hdf5(path);
  Snapshot s = hdf5 ? io::read_snapshot(path) : read_ascii_ic(path);
  const std::string header = hdf5 ? ": attribute 'Header/" : ": ";
  if (s.dimension != scene.dimension)
    throw Error(file + header + (hdf5 ? "Dimension': " : "ndim ") + std::to_string(s.dimension) +
                ", the case's dimension is " + std::to_string(scene.dimension));
  for (int d = 0; d < scene.dimension; ++d) {
    const auto k = static_cast<std::size_t>(d);
    if (hdf5 && std::abs(s.box[k] - scene.box[k]) > 1e-12 * scene.box[k])
      throw Error(file + header + "BoxSize': " + std::to_string(s.box[k]) + " along axis " +
                  std::to_string(d) + ", the case's box is " + std::to_string(scene.box[k]));
    s.box[k] = scene.box[k];
    for (std::size_t i = 0; i < s.size(); ++i)
      if (!(s.coordinates[i][k] >= 0 && s.coordinates[i][k] < scene.box[k]))
        throw Error(file + ": particle " + std::to_string(i) + " lies outside the case's box");
  }
  if (s.pressures.empty()) {
    if (s.internal_energies.empty())
      throw Error(file +
                  ": dataset 'PartType0/InternalEnergies': missing (an IC needs Pressures or "
                  "InternalEnergies)");
    if (s.densities.empty()) return s;  // p at the run's first kernel density
    s.pressures.resize(s.size());
    for (std::size_t i = 0; i < s.size(); ++i)
      s.pressures[i] = (scene.gamma - 1) * s.densities[i] * s.internal_energies[i];
  }
  return s;
}

}  // namespace hydro::ic
