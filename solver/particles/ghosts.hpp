#pragma once
// Walls through ghost particles: a particle near a reflective or transmissive face (within
// reach of a pair across it: make_ghosts) is mirrored across it (position x -> 2 x_wall - x; the
// normal velocity reversed for reflective, copied for transmissive; every other field copied).
// Ghosts of ghosts fill the corners where two walls meet. Periodic axes need no ghosts (minimum
// image), so a fully periodic box creates none.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "solver/error.hpp"
#include "solver/particles/particles.hpp"
#include "solver/scene.hpp"

namespace hydro::particles {

/// Which faces of the box [0, box) have walls, and what kind; periodic sides are both
/// periodic or neither (checked by make_ghosts).
template <int Dim>
struct Walls {
  Vec<Dim> box = Vec<Dim>::Ones();
  std::array<std::array<Boundary, 2>, Dim> side{};

  /// The walls of a Scene's box and boundary table.
  static Walls from_scene(const Scene& scene) {
    Walls w;
    for (int d = 0; d < Dim; ++d) {
      w.box[d] = scene.box[d];
      w.side[d] = scene.boundary[d];
    }
    return w;
  }
  bool periodic(int d) const { return side[d][0] == Boundary::periodic; }
};

/// Where each ghost (particles real_count, real_count + 1, ...) comes from.
template <int Dim>
struct GhostMap {
  std::size_t real_count = 0;
  std::vector<std::size_t> origin;  ///< the real particle mirrored
  /// Per ghost and axis: 0 not mirrored, 1 across the low face, 2 across the high face; bit 2
  /// set when the normal velocity is reversed (reflective).
  std::vector<std::array<std::uint8_t, Dim>> mirror;
};

/// Mirrors x across the faces recorded in `m`.
template <int Dim>
Vec<Dim> mirrored(Vec<Dim> x, const std::array<std::uint8_t, Dim>& m, const Vec<Dim>& box) {
  for (int d = 0; d < Dim; ++d)
    if ((m[d] & 3) != 0) x[d] = ((m[d] & 3) == 1 ? 0.0 : 2 * box[d]) - x[d];
  return x;
}

/// Mirrors a ghost's scheme fields across axis d (reversing their normal velocity if
/// `reflect`), for field blocks with vector or gradient fields (`mirror(g, d, reflect)`);
/// a no-op for the others (their fields are mirror-invariant or unused on ghosts).
template <FieldBlock F>
void mirror_fields(F& fields, std::size_t g, int d, bool reflect) {
  if constexpr (requires { fields.mirror(g, d, reflect); }) fields.mirror(g, d, reflect);
}

/// Drops any previous ghosts (particles at and beyond `real_count`) and appends the ghosts
/// that a pair within max(reach_i, reach_j) can need, reach_i given for every real particle
/// (a ghost has its origin's). With s the signed distance to the face (positive inside the
/// box), the image of j lies at least |s_i + s_j| from a real particle i, so j is mirrored
/// across a face only when |s_j| < max(reach_j - min(0, s_min), D), D = max_i (reach_i - s_i)
/// and s_min = min_i s_i over the real particles (a particle that drifted past a face counts
/// as nearer): a thin layer where the supports near the face are small, however large they
/// are elsewhere. A particle beyond a face by more than that keeps no ghost. Ghosts of ghosts
/// (an earlier axis's) fill the corners by the same rule. Throws Error when a periodic side
/// faces a wall.
template <int Dim, FieldBlock F>
GhostMap<Dim> make_ghosts(Particles<Dim, F>& p, std::size_t real_count, const Walls<Dim>& walls,
                          std::span<const double> reach) {
  GhostMap<Dim> map;
  map.real_count = real_count;
  p.resize(real_count);
  if (reach.size() != real_count) throw Error("ghosts: one reach per real particle is needed");
  // Rounding margin on the distance bound |s_i + s_j| (positions of order the box).
  const double margin = 1e-9 * (1 + walls.box.maxCoeff());
  for (int d = 0; d < Dim; ++d) {
    if ((walls.side[d][0] == Boundary::periodic) != (walls.side[d][1] == Boundary::periodic))
      throw Error("boundary of axis " + std::to_string(d) +
                  ": periodic on one side needs periodic on the other");
    if (walls.periodic(d)) continue;
    const std::size_t existing = p.size();
    for (int s = 0; s < 2; ++s) {
      const double face = s == 0 ? 0.0 : walls.box[d];
      const bool reflect = walls.side[d][s] == Boundary::reflective;
      auto inside = [&](std::size_t i) { return s == 0 ? p.x[i][d] : walls.box[d] - p.x[i][d]; };
      double deepest = 0, nearest = 0;  // D and min(0, s_min) of the face
      for (std::size_t i = 0; i < real_count; ++i) {
        deepest = std::max(deepest, reach[i] - inside(i));
        nearest = std::min(nearest, inside(i));
      }
      for (std::size_t i = 0; i < existing; ++i) {
        const std::size_t from = i < real_count ? i : map.origin[i - real_count];
        const double needed = std::max(reach[from] - nearest, deepest);
        if (std::abs(inside(i)) >= needed + margin) continue;
        const std::size_t g = p.size();
        p.resize(g + 1);
        p.copy(g, i);
        std::array<std::uint8_t, Dim> m{};
        if (i >= real_count) m = map.mirror[i - real_count];
        m[d] = static_cast<std::uint8_t>((s == 0 ? 1 : 2) | (reflect ? 4 : 0));
        p.x[g][d] = 2 * face - p.x[i][d];
        if (reflect) p.v[g][d] = -p.v[i][d];
        mirror_fields(p.fields, g, d, reflect);
        map.origin.push_back(from);
        map.mirror.push_back(m);
      }
    }
  }
  return map;
}

/// Recomputes every ghost from its real particle (after a drift or an update of fields),
/// keeping the ghost set itself.
template <int Dim, FieldBlock F>
void refresh_ghosts(Particles<Dim, F>& p, const GhostMap<Dim>& map, const Walls<Dim>& walls) {
  for (std::size_t k = 0; k < map.origin.size(); ++k) {
    const std::size_t g = map.real_count + k;
    p.copy(g, map.origin[k]);
    p.x[g] = mirrored<Dim>(p.x[g], map.mirror[k], walls.box);
    for (int d = 0; d < Dim; ++d) {
      if ((map.mirror[k][d] & 3) == 0) continue;
      const bool reflect = (map.mirror[k][d] & 4) != 0;
      if (reflect) p.v[g][d] = -p.v[g][d];
      mirror_fields(p.fields, g, d, reflect);
    }
  }
}

}  // namespace hydro::particles
