#include "solver/particles/smoothing_length.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "solver/error.hpp"
#include "solver/kernels/by_name.hpp"
#include "solver/kernels/kernel_checks.hpp"
#include "solver/kernels/test_types.hpp"
#include "solver/particles/particles.hpp"

namespace hydro::particles {
namespace {

using namespace hydro::kernels;

template <class T>
class SmoothingTest : public testing::Test {};
TYPED_TEST_SUITE(SmoothingTest, EveryKernel);

/// A periodic unit cube lattice with `n` points per axis.
template <int Dim>
std::vector<Vec<Dim>> lattice(int n) {
  std::vector<Vec<Dim>> x;
  std::array<int, Dim> k{};
  while (true) {
    Vec<Dim> p;
    for (int d = 0; d < Dim; ++d) p[d] = (k[d] + 0.5) / n;
    x.push_back(p);
    int d = 0;
    while (d < Dim && ++k[d] == n) k[d++] = 0;
    if (d == Dim) break;
  }
  return x;
}

template <int Dim>
Domain<Dim> periodic_unit_box() {
  Domain<Dim> domain{Vec<Dim>::Ones(), {}};
  domain.periodic.fill(true);
  return domain;
}

/// Uniformly random points in the periodic unit box (300, 600, 1500 in 1D, 2D, 3D).
template <int Dim>
std::vector<Vec<Dim>> random_particles(unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Vec<Dim>> x(Dim == 1 ? 300 : Dim == 2 ? 600 : 1500);
  for (auto& p : x)
    for (int d = 0; d < Dim; ++d) p[d] = u(rng);
  return x;
}

/// f(h_i) / eta^nu by brute force with W itself (seed eq. 43), an independent evaluation.
template <Kernel K>
double relative_residual(const Domain<K::dimension>& domain,
                         const std::vector<Vec<K::dimension>>& x, std::size_t i, double h,
                         double eta, int* neighbours) {
  double sum = 0;
  *neighbours = 0;
  for (const auto& xj : x) {
    const double r = domain.separation(x[i], xj).norm();
    sum += W<K>(r, h);
    *neighbours += r < K::Gamma * h;
  }
  return (std::pow(h, K::dimension) * sum - std::pow(eta, K::dimension)) /
         std::pow(eta, K::dimension);
}

/// Whether the cubic-lattice density error stays below 1e-3 over [eta - 0.02, eta + 0.02]
/// (sampled every 0.005): the rule of Kernel::default_eta.
template <class K>
bool lattice_error_small_around(double eta) {
  for (int k = -4; k <= 4; ++k)
    if (!(std::abs(lattice_density_error(K::name, K::dimension, eta + 0.005 * k)) < 1e-3))
      return false;
  return true;
}

TYPED_TEST(SmoothingTest, DefaultEtaIsTheSmallestOfItsRule) {
  using K = TypeParam;
  const double eta = K::default_eta;
  EXPECT_EQ(default_eta(K::name, K::dimension), eta);
  // The smallest eta >= 1.2 on the 0.01 grid that keeps the lattice error small around it.
  double rule = 1.2;
  while (!lattice_error_small_around<K>(rule) && rule < 3) rule += 0.01;
  if (K::name == "cubic-spline" && K::dimension == 3) {
    // The exception: the rule's eta gives more neighbours than the cubic spline's 3D pairing
    // limit (about 60 on a 3D glass, docs/3d-2026-12-22.md), so the default is SWIFT's 48.
    EXPECT_GT(neighbours_from_eta(3, K::Gamma, rule), 60.0);
    EXPECT_NEAR(neighbours_from_eta(3, K::Gamma, eta), 48.0, 0.1);
  } else {
    EXPECT_NEAR(eta, rule, 1e-9);
    EXPECT_TRUE(lattice_error_small_around<K>(eta));
  }
  const double n = neighbours_from_eta(K::dimension, K::Gamma, eta);
  EXPECT_NEAR(eta_from_neighbours(K::dimension, K::Gamma, n), eta, 1e-14 * eta);
  EXPECT_NEAR(resolve_eta(K::name, K::dimension, std::nullopt, n), eta, 1e-14 * eta);
}

TYPED_TEST(SmoothingTest, LatticeGivesTheLatticeRootEverywhere) {
  using K = TypeParam;
  constexpr int Dim = K::dimension;
  const int n = Dim == 1 ? 64 : Dim == 2 ? 24 : 12;
  const double eta = default_eta(K::name, Dim);
  auto x = lattice<Dim>(n);
  const auto domain = periodic_unit_box<Dim>();
  CellGrid<Dim> grid(domain, GridOptions{});
  grid.build(x, K::Gamma * eta / n);
  std::vector<double> h(x.size(), 0.0);  // start from the mean-spacing guess
  solve_smoothing_lengths<K>(grid, x, h, x.size(), eta);
  // The lattice root: eta'^nu (1 + e(eta')) = eta^nu with e the lattice density error, by
  // bisection on the infinite lattice sum (independent of the grid and the Newton solver).
  double lo = 0.5 * eta, hi = 2 * eta;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    const double g = std::pow(mid, Dim) * (1 + lattice_density_error(K::name, Dim, mid));
    (g < std::pow(eta, Dim) ? lo : hi) = mid;
  }
  const double root = 0.5 * (lo + hi) / n;
  const double e = lattice_density_error(K::name, Dim, eta);
  for (std::size_t i = 0; i < x.size(); ++i) {
    ASSERT_NEAR(h[i], root, 1e-8 * root) << "particle " << i;
    // h = eta * spacing up to the lattice error: (1 + e)^(-1/nu), to first order in e
    ASSERT_NEAR(h[i] * n / eta, 1, 2 * std::abs(e) / Dim + 1e-8) << "particle " << i;
  }
}

TYPED_TEST(SmoothingTest, RandomParticlesSatisfyTheEquationToTolerance) {
  using K = TypeParam;
  constexpr int Dim = K::dimension;
  const auto x = random_particles<Dim>(17);
  const std::size_t count = x.size();
  const auto domain = periodic_unit_box<Dim>();
  const double eta = default_eta(K::name, Dim);
  CellGrid<Dim> grid(domain, GridOptions{});
  const double spacing = std::pow(1.0 / static_cast<double>(count), 1.0 / Dim);
  grid.build(x, K::Gamma * eta * spacing);
  std::vector<double> h(x.size(), spacing);  // start from spacing: eta times too small
  SmoothingOptions options;
  const SmoothingStats stats = solve_smoothing_lengths<K>(grid, x, h, x.size(), eta, options);
  for (std::size_t i = 0; i < x.size(); ++i) {
    int neighbours = 0;
    const double res = relative_residual<K>(domain, x, i, h[i], eta, &neighbours);
    // tolerance plus the round-off of a different summation order
    ASSERT_LE(std::abs(res), options.tolerance + 1e-12) << "particle " << i;
    ASSERT_EQ(stats.n_neigh[i], neighbours) << "particle " << i;
  }
  // Identical results for another thread count (each particle gathers on its own).
  std::vector<double> h4(x.size(), spacing);
  solve_smoothing_lengths<K>(grid, x, h4, x.size(), eta, options, 4);
  EXPECT_EQ(h, h4);
}

TYPED_TEST(SmoothingTest, NewtonConvergesQuadratically) {
  // Near the root Newton squares the relative residual (e' ~ C e^2): tightening the tolerance
  // from 1e-4 to 1e-12 triples the correct digits, log2(3) < 2 steps, at most 3 while C <= 100.
  // A slip that leaves Newton converging linearly (a derivative off by a constant factor,
  // e.g. the support ratio Gamma) needs ln(1e8) / ln(1 / r) >= 8 more steps for any rate r <= 0.1.
  using K = TypeParam;
  constexpr int Dim = K::dimension;
  const auto x = random_particles<Dim>(5);
  const std::size_t count = x.size();
  const double eta = default_eta(K::name, Dim);
  CellGrid<Dim> grid(periodic_unit_box<Dim>(), GridOptions{});
  grid.build(x, K::Gamma * eta * std::pow(1.0 / static_cast<double>(count), 1.0 / Dim));
  auto iterations = [&](double tolerance) {
    std::vector<double> h(x.size(), 0.0);  // eta times the mean spacing: near the root
    SmoothingOptions options;
    options.tolerance = tolerance;
    return solve_smoothing_lengths<K>(grid, x, h, x.size(), eta, options).iterations;
  };
  const double extra =
      static_cast<double>(iterations(1e-12) - iterations(1e-4)) / static_cast<double>(count);
  EXPECT_GT(extra, 0);
  EXPECT_LE(extra, 3) << "steps per particle from a residual of 1e-4 to 1e-12";
}

TYPED_TEST(SmoothingTest, StopsAtTheFirstIterateWithinTheRelativeTolerance) {
  // Converged means |f(h)| <= tolerance * eta^nu (SmoothingOptions::tolerance). Started 5 %
  // above the root with the tolerance at the median starting residual, the particles below
  // it keep their start, those above it move: a tolerance scaled by anything but eta^nu
  // (an absolute count, eta^nu / nu) misplaces the particles in between.
  using K = TypeParam;
  constexpr int Dim = K::dimension;
  const auto x = random_particles<Dim>(23);
  const auto domain = periodic_unit_box<Dim>();
  const double eta = default_eta(K::name, Dim);
  const double spacing = std::pow(1.0 / static_cast<double>(x.size()), 1.0 / Dim);
  CellGrid<Dim> grid(domain, GridOptions{});
  grid.build(x, K::Gamma * eta * spacing);
  std::vector<double> h(x.size(), 0.0);
  solve_smoothing_lengths<K>(grid, x, h, x.size(), eta);
  for (double& hi : h) hi *= 1.05;
  std::vector<double> start_residual(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    int neighbours = 0;
    start_residual[i] = std::abs(relative_residual<K>(domain, x, i, h[i], eta, &neighbours));
  }
  std::vector<double> sorted = start_residual;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  SmoothingOptions options;
  options.tolerance = sorted[sorted.size() / 2];
  const std::vector<double> start = h;
  solve_smoothing_lengths<K>(grid, x, h, x.size(), eta, options);
  std::size_t kept = 0, moved = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double margin = 1e-9 * options.tolerance;  // the round-off of the two sums
    if (start_residual[i] < options.tolerance - margin) {
      ASSERT_EQ(h[i], start[i]) << "particle " << i << " started within the tolerance";
      ++kept;
    } else if (start_residual[i] > options.tolerance + margin) {
      ASSERT_NE(h[i], start[i]) << "particle " << i << " started outside the tolerance";
      ++moved;
    }
  }
  EXPECT_GE(kept + moved, x.size() - 1);
}

TYPED_TEST(SmoothingTest, DensityJumpOf1000ConvergesEverywhere) {
  using K = TypeParam;
  if constexpr (K::dimension == 1) {
    // Equal masses: 2000 particles at spacing 1e-4 on [0, 0.2), 8 at spacing 0.1 on [0.2, 1).
    std::vector<Vec<1>> x;
    for (int i = 0; i < 2000; ++i) x.push_back(Vec<1>((i + 0.5) * 1e-4));
    for (int i = 0; i < 8; ++i) x.push_back(Vec<1>(0.2 + (i + 0.5) * 0.1));
    Domain<1> domain{Vec<1>(1.0), {true}};
    const double eta = default_eta(K::name, 1);
    CellGrid<1> grid(domain, GridOptions{});
    grid.build(x, K::Gamma * eta * 1e-4);
    std::vector<double> h(x.size(), 0.0);
    const SmoothingOptions options;
    solve_smoothing_lengths<K>(grid, x, h, x.size(), eta, options);
    for (std::size_t i = 0; i < x.size(); ++i) {
      int neighbours = 0;
      ASSERT_LE(std::abs(relative_residual<K>(domain, x, i, h[i], eta, &neighbours)),
                options.tolerance + 1e-12)
          << "particle " << i << " at " << x[i][0];
    }
  }
}

TEST(Smoothing, TooFewParticlesIsANumericalFailure) {
  std::vector<Vec<2>> x = {Vec<2>(0.1, 0.1), Vec<2>(0.6, 0.3), Vec<2>(0.4, 0.8)};
  Domain<2> domain{Vec<2>::Ones(), {true, true}};
  CellGrid<2> grid(domain, GridOptions{});
  grid.build(x, 0.1);
  std::vector<double> h(3, 0.1);
  EXPECT_THROW(solve_smoothing_lengths<CubicSpline<2>>(grid, x, h, 3, 1.4), NumericalFailure);
  // Open box: three particles give at most 3 C w(0) / Gamma^2 = 1.73 < 1.4^2 (no root).
  Domain<2> open{Vec<2>::Ones(), {false, false}};
  CellGrid<2> open_grid(open, GridOptions{});
  open_grid.build(x, 0.1);
  EXPECT_THROW(solve_smoothing_lengths<CubicSpline<2>>(open_grid, x, h, 3, 1.4), NumericalFailure);
}

TEST(Smoothing, EtaOrNeighboursButNotBoth) {
  EXPECT_THROW(resolve_eta("cubic-spline", 3, 1.2, 50.0), Error);
  EXPECT_THROW(resolve_eta("no-such-kernel", 3, std::nullopt, std::nullopt), Error);
  // SWIFT's eta 1.2348 for the cubic spline in 3D is its documented 48 neighbours.
  EXPECT_NEAR(neighbours_from_eta(3, CubicSpline<3>::Gamma, 1.2348), 48.0, 0.1);
}

}  // namespace
}  // namespace hydro::particles
