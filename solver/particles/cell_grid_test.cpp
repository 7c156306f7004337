#include "solver/particles/cell_grid.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "solver/particles/neighbour_lists.hpp"
#include "solver/particles/particles.hpp"

namespace hydro::particles {
namespace {

template <int Dim>
std::vector<std::vector<std::uint32_t>> brute_force(const Domain<Dim>& domain,
                                                    const std::vector<Vec<Dim>>& x,
                                                    const std::vector<double>& radius) {
  std::vector<std::vector<std::uint32_t>> out(x.size());
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = 0; j < x.size(); ++j)
      if (domain.separation(x[i], x[j]).squaredNorm() < radius[i] * radius[i])
        out[i].push_back(static_cast<std::uint32_t>(j));
  return out;
}

/// The grid's neighbour sets equal brute force exactly, for every particle.
template <int Dim>
void expect_exact(const Domain<Dim>& domain, std::vector<Vec<Dim>> x, std::vector<double> radius,
                  double cell) {
  CellGrid<Dim> grid(domain, GridOptions{});
  // As given, then permuted into cell order (the locality sort) and binned again.
  for (bool sorted : {false, true}) {
    const auto order = grid.build(x, cell);
    if (sorted) {
      reorder(order, x, radius);
      grid.build(x, cell);
    }
    const auto expected = brute_force(domain, x, radius);
    const NeighbourLists lists = build_lists<Dim>(grid, x, radius);
    std::size_t pairs = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      const auto got = lists.of(i);
      ASSERT_EQ(std::vector<std::uint32_t>(got.begin(), got.end()), expected[i])
          << "particle " << i << " at " << x[i].transpose();
      pairs += got.size();
    }
    EXPECT_GT(pairs, x.size());  // the test is not vacuous: there are pairs beyond self
    // With the particles from `real` on taken as ghosts: the real rows unchanged, a ghost's
    // row only its real neighbours.
    const std::size_t real = x.size() / 3;
    const NeighbourLists split = build_lists<Dim>(grid, x, radius, real);
    for (std::size_t i = 0; i < x.size(); ++i) {
      std::vector<std::uint32_t> want = expected[i];
      if (i >= real) std::erase_if(want, [&](std::uint32_t j) { return j >= real; });
      const auto got = split.of(i);
      ASSERT_EQ(std::vector<std::uint32_t>(got.begin(), got.end()), want) << "particle " << i;
    }
    // The memory it reports (benchmarks' per-particle figures) holds at least its index and
    // its copy of the positions.
    EXPECT_GE(grid.bytes(), x.size() * (sizeof(std::uint32_t) + sizeof(Vec<Dim>)));
  }
}

template <class T>
class CellGridTest : public testing::Test {};
template <int D>
struct Dimension {
  static constexpr int value = D;
};
using Dimensions = testing::Types<Dimension<1>, Dimension<2>, Dimension<3>>;
TYPED_TEST_SUITE(CellGridTest, Dimensions);

template <int Dim>
std::vector<Vec<Dim>> random_positions(std::size_t n, const Vec<Dim>& box, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Vec<Dim>> x(n);
  for (auto& p : x)
    for (int d = 0; d < Dim; ++d) p[d] = u(rng) * box[d];
  return x;
}

TYPED_TEST(CellGridTest, RandomParticlesWithStronglyVaryingRadiiMatchBruteForce) {
  constexpr int Dim = TypeParam::value;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-2.0, 1.0);
  Vec<Dim> box;
  for (int d = 0; d < Dim; ++d) box[d] = 1.0 + 0.3 * d;
  const std::size_t n = Dim == 3 ? 3000 : 800;
  const auto x = random_positions<Dim>(n, box, 11);
  const double mean = std::pow(box.prod() / static_cast<double>(n), 1.0 / Dim);
  std::vector<double> radius(n);
  for (auto& r : radius) r = 1.5 * mean * std::exp(u(rng));  // radii over a factor e^3 = 20
  const double largest = *std::max_element(radius.begin(), radius.end());
  for (bool periodic : {false, true}) {
    Domain<Dim> domain{box, {}};
    domain.periodic.fill(periodic);
    SCOPED_TRACE(periodic ? "periodic" : "open");
    // Cells sized by the largest radius, and cells smaller than most radii (queries then
    // widen their stencil; the driver sizes cells by the median support).
    expect_exact<Dim>(domain, x, radius, largest);
    expect_exact<Dim>(domain, x, radius, 0.3 * largest);
  }
}

TYPED_TEST(CellGridTest, MixedPeriodicAxesMatchBruteForce) {
  constexpr int Dim = TypeParam::value;
  if constexpr (Dim > 1) {
    const Vec<Dim> box = Vec<Dim>::Ones();
    const auto x = random_positions<Dim>(600, box, 3);
    const std::vector<double> radius(x.size(), 0.2);
    Domain<Dim> domain{box, {}};
    domain.periodic[0] = true;
    expect_exact<Dim>(domain, x, radius, 0.2);
  }
}

TYPED_TEST(CellGridTest, ParticlesExactlyOnCellFacesMatchBruteForce) {
  constexpr int Dim = TypeParam::value;
  // A lattice of spacing 1/9 in a unit box with radius 1/9: the finest grid has 9 cells of
  // width 1/9 (periodic) or 1/9 of the bounding box (open), so every particle sits on a face,
  // and many pair distances equal the radius exactly (excluded: r < H strictly).
  const int per_axis = 9;
  std::vector<Vec<Dim>> x;
  std::array<int, Dim> k{};
  while (true) {
    Vec<Dim> p;
    for (int d = 0; d < Dim; ++d) p[d] = k[d] / double(per_axis);
    x.push_back(p);
    int d = 0;
    while (d < Dim && ++k[d] == per_axis) k[d++] = 0;
    if (d == Dim) break;
  }
  for (bool periodic : {false, true}) {
    Domain<Dim> domain{Vec<Dim>::Ones(), {}};
    domain.periodic.fill(periodic);
    for (double radius : {1.0 / per_axis, 2.0 / per_axis, 1.5 / per_axis}) {
      SCOPED_TRACE(radius);
      expect_exact<Dim>(domain, x, std::vector<double>(x.size(), radius), 1.0 / per_axis);
    }
  }
}

TYPED_TEST(CellGridTest, QueriesStayExactAfterSmallMovesWithoutResort) {
  constexpr int Dim = TypeParam::value;
  const Vec<Dim> box = Vec<Dim>::Ones();
  auto x = random_positions<Dim>(700, box, 5);
  Domain<Dim> domain{box, {}};
  domain.periodic.fill(true);
  CellGrid<Dim> grid(domain, GridOptions{});
  grid.build(x, 0.2);
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-0.02, 0.02);
  for (auto& p : x) {
    for (int d = 0; d < Dim; ++d) p[d] += u(rng);
    p = domain.wrap(p);
  }
  ASSERT_FALSE(grid.update(x, 0.2));  // moves below a quarter cell: no resort due
  EXPECT_GT(grid.moved(), 0.0);
  const std::vector<double> radius(x.size(), 0.2);
  const auto expected = brute_force(domain, x, radius);
  const NeighbourLists lists = build_lists<Dim>(grid, x, radius);
  for (std::size_t i = 0; i < x.size(); ++i) {
    const auto got = lists.of(i);
    ASSERT_EQ(std::vector<std::uint32_t>(got.begin(), got.end()), expected[i]) << i;
  }
  for (auto& p : x) p[0] = domain.wrap(p + Vec<Dim>::Constant(0.1))[0];
  EXPECT_TRUE(grid.update(x, 0.2));  // moved half a cell: resort due
}

}  // namespace
}  // namespace hydro::particles
