#include "solver/particles/ghosts.hpp"

#include <gtest/gtest.h>

#include <map>
#include <random>

#include "solver/kernels/by_name.hpp"
#include "solver/kernels/kernels.hpp"
#include "solver/particles/cell_grid.hpp"
#include "solver/particles/smoothing_length.hpp"

namespace hydro::particles {
namespace {

using kernels::CubicSpline;
using kernels::WendlandC4;

template <class T>
class GhostTest : public testing::Test {};
using Kernels = testing::Types<CubicSpline<1>, CubicSpline<2>, CubicSpline<3>, WendlandC4<1>,
                               WendlandC4<2>, WendlandC4<3>>;
TYPED_TEST_SUITE(GhostTest, Kernels);

/// Lattice (k + 1/2) / n in the unit box: its mirror images across the faces continue it.
template <int Dim>
Particles<Dim> lattice(int n) {
  Particles<Dim> p;
  std::array<int, Dim> k{};
  while (true) {
    Vec<Dim> x;
    for (int d = 0; d < Dim; ++d) x[d] = (k[d] + 0.5) / n;
    p.resize(p.size() + 1);
    p.x.back() = x;
    p.m.back() = std::pow(1.0 / n, Dim);
    int d = 0;
    while (d < Dim && ++k[d] == n) k[d++] = 0;
    if (d == Dim) break;
  }
  return p;
}

/// SPH densities rho_i = sum_j m_j W(r_ij, h_i) (seed eq. 39) of the real particles, with h
/// solved from the number density among real particles and ghosts.
template <kernels::Kernel K>
std::vector<double> densities(Particles<K::dimension>& p, const Walls<K::dimension>& walls,
                              bool with_ghosts, double eta, int n) {
  constexpr int Dim = K::dimension;
  const std::size_t real = p.size();
  const double depth = 1.5 * K::Gamma * eta / n;  // beyond every support radius here
  if (with_ghosts) make_ghosts(p, real, walls, std::vector<double>(real, depth));
  Domain<Dim> domain{walls.box, {}};
  for (int d = 0; d < Dim; ++d) domain.periodic[d] = walls.periodic(d);
  CellGrid<Dim> grid(domain, GridOptions{});
  grid.build(p.x, K::Gamma * eta / n);
  std::fill(p.h.begin(), p.h.end(), eta / n);
  solve_smoothing_lengths<K>(grid, p.x, p.h, real, eta);
  if (with_ghosts) {
    EXPECT_LT(K::Gamma * *std::max_element(p.h.begin(), p.h.begin() + long(real)), depth);
  }
  auto rho = density_sum<K>(grid, p.x, p.m, p.h, real);
  return rho;
}

TYPED_TEST(GhostTest, ReflectiveWallsKeepAUniformGasUniformUpToTheWall) {
  using K = TypeParam;
  constexpr int Dim = K::dimension;
  const int n = Dim == 1 ? 40 : Dim == 2 ? 20 : 10;
  const double eta = K::default_eta;
  for (bool all_walls : {false, true}) {
    Walls<Dim> walls;
    for (int d = 0; d < Dim; ++d) walls.side[d] = {Boundary::periodic, Boundary::periodic};
    for (int d = 0; d < (all_walls ? Dim : 1); ++d)
      walls.side[d] = {Boundary::reflective, Boundary::reflective};
    auto p = lattice<Dim>(n);
    const auto rho = densities<K>(p, walls, true, eta, n);
    // The interior: the particle nearest the centre. Every other particle, the ones at the
    // walls and corners included, matches it to the solver's tolerance (1e-10 in the number
    // density, about 1e-10 / nu in h, so far below 1e-8).
    const std::size_t centre = std::size_t(std::pow(n, Dim) / 2);
    for (std::size_t i = 0; i < rho.size(); ++i)
      ASSERT_NEAR(rho[i], rho[centre], 1e-8 * rho[centre]) << "particle " << i;
    // Without ghosts the wall particle sees half a kernel: the test can fail.
    if (all_walls) {
      auto bare = lattice<Dim>(n);
      const auto open = densities<K>(bare, walls, false, eta, n);
      EXPECT_LT(open[0], 0.9 * rho[centre]);
    }
  }
}

TEST(Ghosts, MirrorVelocityByKindAndFollowTheirOrigin) {
  Particles<2> p;
  p.resize(1);
  p.x[0] = Vec<2>(0.05, 0.5);
  p.v[0] = Vec<2>(1.0, 2.0);
  p.m[0] = 3;
  for (Boundary kind : {Boundary::reflective, Boundary::transmissive}) {
    Walls<2> walls;
    walls.side[0] = {kind, Boundary::transmissive};
    walls.side[1] = {Boundary::periodic, Boundary::periodic};
    const auto map = make_ghosts(p, 1, walls, std::vector<double>{0.1});
    ASSERT_EQ(p.size(), 2u);  // only the low x face is within depth
    EXPECT_EQ(map.origin[0], 0u);
    EXPECT_EQ(p.x[1], Vec<2>(-0.05, 0.5));
    EXPECT_EQ(p.v[1], Vec<2>(kind == Boundary::reflective ? -1.0 : 1.0, 2.0));
    EXPECT_EQ(p.m[1], 3.0);
    p.x[0] = Vec<2>(0.02, 0.4);
    refresh_ghosts(p, map, walls);
    EXPECT_EQ(p.x[1], Vec<2>(-0.02, 0.4));
    p.x[0] = Vec<2>(0.05, 0.5);
  }
  Walls<2> none;
  none.side[0] = none.side[1] = {Boundary::periodic, Boundary::periodic};
  make_ghosts(p, 1, none, std::vector<double>{0.1});
  EXPECT_EQ(p.size(), 1u);  // periodic: no ghosts
  Walls<2> mixed = none;
  mixed.side[0] = {Boundary::periodic, Boundary::reflective};
  EXPECT_THROW(make_ghosts(p, 1, mixed, std::vector<double>{0.1}), Error);
}

TEST(Ghosts, CornerGhostsMirrorAcrossBothWalls) {
  Particles<2> p;
  p.resize(1);
  p.x[0] = Vec<2>(0.95, 0.02);
  p.v[0] = Vec<2>(1.0, 2.0);
  Walls<2> walls;
  walls.side[0] = {Boundary::reflective, Boundary::reflective};
  walls.side[1] = {Boundary::reflective, Boundary::transmissive};
  const auto map = make_ghosts(p, 1, walls, std::vector<double>{0.1});
  ASSERT_EQ(p.size(), 4u);  // across x = 1, across y = 0, and the corner
  EXPECT_EQ(p.x[3], Vec<2>(1.05, -0.02));
  EXPECT_EQ(p.v[3], Vec<2>(-1.0, -2.0));
  EXPECT_EQ(map.origin[2], 0u);
}

/// Random particles in the unit box whose reaches span a factor 10, the largest ones in a
/// corner (as a blast's hot centre) and a clump inside, with walls on every face.
template <int Dim>
void expect_ghosts_exactly_where_pairs_reach() {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  Particles<Dim> p;
  const std::size_t n = Dim == 2 ? 600 : 2000;
  p.resize(n);
  std::vector<double> reach(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (int d = 0; d < Dim; ++d) p.x[i][d] = u(rng);
    reach[i] = p.x[i].norm() < 0.3 ? 0.4 : 0.04 + 0.04 * u(rng);
    // and a few 0.3 from the high y (and z) faces, reaching past them farther than the
    // faces' D
    Vec<Dim> clump = Vec<Dim>::Constant(0.7);
    clump[0] = 0.5;
    if ((p.x[i] - clump).norm() < 0.1) reach[i] = 0.35;
  }
  // Three small ones that drifted past the high x face (an image lies closer to them than
  // d_i + d_j: the face's layer deepens by their distance).
  for (std::size_t i = 0; i < 3; ++i) {
    p.x[i] = Vec<Dim>::Constant(0.5);
    p.x[i][0] = 1 + 0.01 * static_cast<double>(i + 1);
    reach[i] = 0.04;
  }
  Walls<Dim> walls;
  for (int d = 0; d < Dim; ++d) walls.side[d] = {Boundary::reflective, Boundary::transmissive};
  const auto map = make_ghosts(p, n, walls, std::span<const double>(reach));
  std::map<std::pair<std::size_t, int>, int> made;  // (origin, faces crossed) -> count
  auto code = [](const std::array<std::uint8_t, Dim>& m) {
    int c = 0;
    for (int d = 0; d < Dim; ++d) c = 3 * c + (m[d] & 3);
    return c;
  };
  for (std::size_t k = 0; k < map.origin.size(); ++k) ++made[{map.origin[k], code(map.mirror[k])}];
  // Every image that some real particle i reaches, |x_i - x'_j| < max(reach_i, reach_j),
  // is a ghost, once.
  std::size_t needed = 0;
  for (std::size_t j = 0; j < n; ++j) {
    std::array<std::uint8_t, Dim> m{};
    while (true) {
      int d = 0;
      while (d < Dim && ++m[d] == 3) m[d++] = 0;
      if (d == Dim) break;
      const Vec<Dim> image = mirrored<Dim>(p.x[j], m, walls.box);
      bool reached = false;
      for (std::size_t i = 0; i < n && !reached; ++i)
        reached = (p.x[i] - image).norm() < std::max(reach[i], reach[j]);
      if (!reached) continue;
      ++needed;
      ASSERT_EQ((made[{j, code(m)}]), 1) << "particle " << j << " image " << image.transpose();
    }
  }
  EXPECT_GT(needed, n / 4);  // not vacuous
  // Across a single face: j is mirrored exactly when |s_j| < max(reach_j - min(0, s_min), D),
  // s the signed distance inside, D the face's deepest reach max_i (reach_i - s_i): not by
  // the largest reach anywhere.
  for (int d = 0; d < Dim; ++d)
    for (int side = 0; side < 2; ++side) {
      auto inside = [&](std::size_t i) { return side == 0 ? p.x[i][d] : 1.0 - p.x[i][d]; };
      double deepest = 0, nearest = 0;
      for (std::size_t i = 0; i < n; ++i) {
        deepest = std::max(deepest, reach[i] - inside(i));
        nearest = std::min(nearest, inside(i));
      }
      std::array<std::uint8_t, Dim> m{};
      m[d] = static_cast<std::uint8_t>(side + 1);
      for (std::size_t j = 0; j < n; ++j) {
        const bool expected = std::abs(inside(j)) < std::max(reach[j] - nearest, deepest);
        EXPECT_EQ(made.count({j, code(m)}), expected ? 1u : 0u)
            << "particle " << j << " axis " << d << " side " << side;
      }
    }
}

TEST(Ghosts, EveryImageWithinAPairsReachIsMadeOnceAndOnlyNearTheFace2D) {
  expect_ghosts_exactly_where_pairs_reach<2>();
}

TEST(Ghosts, EveryImageWithinAPairsReachIsMadeOnceAndOnlyNearTheFace3D) {
  expect_ghosts_exactly_where_pairs_reach<3>();
}

}  // namespace
}  // namespace hydro::particles
