#include "solver/particles/ghosts.hpp"

#include <gtest/gtest.h>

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
  if (with_ghosts) make_ghosts(p, real, walls, depth);
  Domain<Dim> domain{walls.box, {}};
  for (int d = 0; d < Dim; ++d) domain.periodic[d] = walls.periodic(d);
  CellGrid<Dim> grid(domain, GridOptions{});
  grid.build(p.x, K::Gamma * eta / n, 1);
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
    const auto map = make_ghosts(p, 1, walls, 0.1);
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
  make_ghosts(p, 1, none, 0.1);
  EXPECT_EQ(p.size(), 1u);  // periodic: no ghosts
  Walls<2> mixed = none;
  mixed.side[0] = {Boundary::periodic, Boundary::reflective};
  EXPECT_THROW(make_ghosts(p, 1, mixed, 0.1), Error);
}

TEST(Ghosts, CornerGhostsMirrorAcrossBothWalls) {
  Particles<2> p;
  p.resize(1);
  p.x[0] = Vec<2>(0.95, 0.02);
  p.v[0] = Vec<2>(1.0, 2.0);
  Walls<2> walls;
  walls.side[0] = {Boundary::reflective, Boundary::reflective};
  walls.side[1] = {Boundary::reflective, Boundary::transmissive};
  const auto map = make_ghosts(p, 1, walls, 0.1);
  ASSERT_EQ(p.size(), 4u);  // across x = 1, across y = 0, and the corner
  EXPECT_EQ(p.x[3], Vec<2>(1.05, -0.02));
  EXPECT_EQ(p.v[3], Vec<2>(-1.0, -2.0));
  EXPECT_EQ(map.origin[2], 0u);
}

}  // namespace
}  // namespace hydro::particles
