#include "solver/ic/ic.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <numbers>

#include "solver/error.hpp"
#include "solver/ic/relax.hpp"
#include "solver/kernels/by_name.hpp"
#include "solver/kernels/kernel_checks.hpp"
#include "solver/kernels/kernels.hpp"
#include "solver/particles/cell_grid.hpp"
#include "solver/particles/simulation.hpp"
#include "solver/particles/smoothing_length.hpp"

namespace hydro::ic {
namespace {

using kernels::CubicSpline;

/// SPH densities of a fully periodic snapshot, with h solved at `eta`.
template <kernels::Kernel K>
std::vector<double> sph_densities(const Snapshot& s, double eta, std::vector<double>* h_out) {
  constexpr int Dim = K::dimension;
  particles::Particles<Dim> p;
  particles::load(p, s);
  particles::Domain<Dim> domain;
  for (int d = 0; d < Dim; ++d) {
    domain.box[d] = s.box[d];
    domain.periodic[d] = true;
  }
  particles::CellGrid<Dim> grid(domain, particles::GridOptions{});
  double spacing = 1;
  for (int d = 0; d < Dim; ++d) spacing *= s.box[d];
  spacing = std::pow(spacing / static_cast<double>(s.size()), 1.0 / Dim);
  grid.build(p.x, K::Gamma * eta * spacing);
  particles::solve_smoothing_lengths<K>(grid, p.x, p.h, p.size(), eta);
  if (h_out) *h_out = p.h;
  return particles::density_sum<K>(grid, p.x, p.m, p.h, p.size());
}

/// The eta' with eta'^nu (1 + e(eta')) = eta^nu, by bisection on the lattice sum.
double lattice_root(std::string_view kernel, int nu, double eta) {
  double lo = 0.5 * eta, hi = 2 * eta;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    const double g = std::pow(mid, nu) * (1 + kernels::lattice_density_error(kernel, nu, mid));
    (g < std::pow(eta, nu) ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

template <class T>
class RiemannIcTest : public testing::Test {};
using Kernels =
    testing::Types<CubicSpline<1>, CubicSpline<2>, CubicSpline<3>, kernels::WendlandC2<1>,
                   kernels::WendlandC2<2>, kernels::WendlandC2<3>>;
TYPED_TEST_SUITE(RiemannIcTest, Kernels);

TYPED_TEST(RiemannIcTest, DensityMatchesBothStatesAwayFromTheInterface) {
  using K = TypeParam;
  constexpr int Dim = K::dimension;
  // Density ratio 2^nu: the sparse spacing is twice the dense one, and a box of
  // [2, 1/2, 1/2] holds whole layers of both, so each side is an exact cubic lattice. Its
  // particles solve h on their own lattice: h = eta' spacing with eta' the lattice root
  // eta'^nu (1 + e(eta')) = eta^nu, giving the SPH density rho_state (1 + e(eta')).
  RiemannIC problem;
  problem.x0 = 1;
  problem.left = {1.0, {0, 0, 0}, 1.0};
  problem.right = {1.0 / std::pow(2.0, Dim), {0, 0, 0}, 0.1};
  const std::array<double, 3> box{2, 0.5, 0.5};
  const int resolution = Dim == 3 ? 64 : 128;
  const Snapshot s = riemann(Dim, box, problem, resolution, 1.4);
  // Equal masses.
  for (double m : s.masses) ASSERT_EQ(m, s.masses[0]);
  const double eta = kernels::default_eta(K::name, Dim);
  std::vector<double> h;
  const auto rho = sph_densities<K>(s, eta, &h);
  const double e = kernels::lattice_density_error(K::name, Dim, lattice_root(K::name, Dim, eta));
  std::size_t checked[2] = {0, 0};
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double x = s.coordinates[i][0];
    // Interfaces at x0 and at the periodic wrap x = 0 = 2.
    const double distance = std::min({std::abs(x - 1), x, 2 - x});
    if (distance <= K::Gamma * h[i]) continue;
    const int side = x < 1 ? 0 : 1;
    const double expected = (side == 0 ? problem.left.rho : problem.right.rho) * (1 + e);
    ASSERT_NEAR(rho[i], expected, 1e-8 * expected) << "particle " << i << " at x = " << x;
    ++checked[side];
  }
  EXPECT_GT(checked[0], 0u);
  EXPECT_GT(checked[1], 0u);
}

TEST(RiemannIc, CircularInterfaceGivesEachParticleTheStateOfItsSideAndTheSphereItsMass) {
  // Left inside the circle (sphere) of radius 0.3 about the box centre, right outside, each
  // side its own lattice fitted to the box (masses equal per side, and to a whole number of
  // lattice points per axis): the mass inside is the left density times the sphere's volume
  // up to the lattice points of a shell one left spacing thick.
  for (int dim : {2, 3}) {
    SCOPED_TRACE(dim);
    RiemannIC problem;
    problem.circular = true;
    problem.radius = 0.3;
    problem.left = {1.0, {0, 0, 0}, 1.0};
    problem.right = {0.125, {0, 0, 0}, 0.1};
    const std::array<double, 3> box{1, 1, 1};
    const int resolution = dim == 2 ? 128 : 40;
    const Snapshot s = riemann(dim, box, problem, resolution, 1.4);
    double inside_mass = 0, side_mass[2] = {0, 0};
    for (std::size_t i = 0; i < s.size(); ++i) {
      double r2 = 0;
      for (int d = 0; d < dim; ++d) r2 += std::pow(s.coordinates[i][d] - 0.5, 2);
      const bool inside = r2 < problem.radius * problem.radius;
      const GasState& state = inside ? problem.left : problem.right;
      ASSERT_EQ(s.pressures[i], state.p) << "particle " << i;
      ASSERT_EQ(s.densities[i], state.rho) << "particle " << i;
      double& m = side_mass[inside ? 0 : 1];
      if (m == 0) m = s.masses[i];
      ASSERT_EQ(s.masses[i], m) << "particle " << i;
      if (inside) inside_mass += s.masses[i];
    }
    EXPECT_GT(side_mass[0] * side_mass[1], 0) << "particles on both sides";
    const double r = problem.radius, spacing = 1.0 / resolution;
    const double volume =
        dim == 2 ? std::numbers::pi * r * r : 4 * std::numbers::pi / 3 * r * r * r;
    const double shell =
        (dim == 2 ? 2 * std::numbers::pi * r : 4 * std::numbers::pi * r * r) * spacing;
    EXPECT_NEAR(inside_mass, problem.left.rho * volume, problem.left.rho * shell);
  }
}

TEST(RiemannIc, GlassPerStateIsEachSidesOwnGlassStackedAtTheJumpWithTheCommonMass) {
  // Sod in a 2D tube, the jump off the middle: each side ic::glass of its region (seed,
  // seed + 1) with the count that its mass takes at the denser side's mass (1 / 64)^2, the
  // right one shifted by x0; each particle its side's state, each side's mass rho V exactly.
  RiemannIC sod;
  sod.x0 = 0.4;
  sod.left = {1.0, {0, 0, 0}, 1.0};
  sod.right = {0.125, {0, 0, 0}, 0.1};
  const std::array<double, 3> box{1, 0.5, 1};
  const int resolution = 64;
  const double common = std::pow(1.0 / resolution, 2);
  const Snapshot s = riemann(2, box, sod, resolution, 1.4, 5);
  std::size_t first = 0;
  for (int side = 0; side < 2; ++side) {
    SCOPED_TRACE(side);
    const GasState& state = side == 0 ? sod.left : sod.right;
    const double width = side == 0 ? sod.x0 : box[0] - sod.x0, volume = width * box[1];
    const auto count = static_cast<std::size_t>(std::round(state.rho * volume / common));
    const Snapshot g = glass(2, {width, box[1], 1}, count, state, 1.4, 5 + side);
    ASSERT_EQ(g.size(), count);
    ASSERT_GE(s.size(), first + count);
    double mass = 0;
    for (std::size_t i = 0; i < count; ++i) {
      const std::size_t k = first + i;
      ASSERT_EQ(s.coordinates[k][0], g.coordinates[i][0] + side * sod.x0) << "particle " << k;
      ASSERT_EQ(s.coordinates[k][1], g.coordinates[i][1]) << "particle " << k;
      ASSERT_EQ(s.densities[k], state.rho) << "particle " << k;
      ASSERT_EQ(s.pressures[k], state.p) << "particle " << k;
      mass += s.masses[k];
    }
    // The count rounds to the nearest whole particle: the mass within half a particle's share.
    EXPECT_NEAR(s.masses[first] / common, 1, 0.5 / static_cast<double>(count));
    // Each mass rho V / count rounds twice (product, quotient), their sum count - 1 times.
    const double rounding = static_cast<double>(count + 2) * std::numeric_limits<double>::epsilon();
    EXPECT_NEAR(mass, state.rho * volume, rounding * state.rho * volume);
    first += count;
  }
  EXPECT_EQ(s.size(), first);
  // A glass needs the sharp jump: the smoothed one places its layers by the step's density.
  sod.smoothing = 2;
  EXPECT_THROW(riemann(2, box, sod, resolution, 1.4, 5), Error);
}

TEST(RiemannIc, InterfaceDensityIsMonotoneWithoutABlip) {
  // Sod in 1D: between the two plateaus the SPH density must stay within them and move
  // monotonically (a gap or a pile-up at x0 would make a dip or a spike).
  RiemannIC sod;
  sod.left = {1.0, {0, 0, 0}, 1.0};
  sod.right = {0.125, {0, 0, 0}, 0.1};
  const Snapshot s = riemann(1, {1, 1, 1}, sod, 400, 1.4);
  const double eta = kernels::default_eta("cubic-spline", 1);
  const auto rho = sph_densities<CubicSpline<1>>(s, eta, nullptr);
  const double e = kernels::lattice_density_error("cubic-spline", 1, eta);
  std::vector<std::pair<double, double>> profile;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s.coordinates[i][0] > 0.3 && s.coordinates[i][0] < 0.7)
      profile.push_back({s.coordinates[i][0], rho[i]});
  std::sort(profile.begin(), profile.end());
  for (std::size_t i = 1; i < profile.size(); ++i) {
    ASSERT_LE(profile[i].second, profile[i - 1].second * (1 + 1e-10)) << profile[i].first;
    ASSERT_LE(profile[i].second, 1.0 * (1 + std::abs(e)) * (1 + 1e-10));
    ASSERT_GE(profile[i].second, 0.125 * (1 - std::abs(e)) * (1 - 1e-10));
  }
}

// A smoothed jump (initial.smoothing = 1.5, width w = 1.5 of the denser side's spacings):
// the density between the box face and each layer holds (j + 1/2) layer masses for the j-th
// layer from the face,
// checked against a midpoint quadrature of the logistic density (not the closed form the IC
// inverts); every particle carries the logistic state at its position; far from the plane the
// layers have their side's own spacing again; and each side holds the mass of its region.
TEST(RiemannIc, SmoothedJumpSpacesTheLayersToTheLogisticDensity) {
  RiemannIC sod;
  sod.left = {1.0, {0.3, 0, 0}, 1.0};
  sod.right = {0.125, {-0.2, 0, 0}, 0.1};
  sod.smoothing = 1.5;
  const int n = 400;
  const double dx = 1.0 / n, w = 1.5 * dx;
  const Snapshot s = riemann(1, {1, 1, 1}, sod, n, 1.4);
  const auto share = [&](double x) { return 1 / (1 + std::exp(-(x - 0.5) / w)); };
  const auto rho = [&](double x) { return 1.0 + (0.125 - 1.0) * share(x); };
  const int steps = 200000;
  const auto mass_between = [&](double a, double b) {  // midpoint rule
    double m = 0;
    for (int i = 0; i < steps; ++i) m += rho(a + (i + 0.5) * (b - a) / steps);
    return m * (b - a) / steps;
  };
  // The midpoint rule's error bound (b - a) h^2 max|rho''| / 24, |S''| <= 0.0963 / w^2, plus
  // the round-off of the sum.
  const auto quadrature_error = [&](double a, double b) {
    const double h = (b - a) / steps;
    return (b - a) * h * h * 0.0963 * (1.0 - 0.125) / (w * w) / 24 + 1e-12 * (b - a);
  };
  std::vector<double> x;
  for (const auto& c : s.coordinates) x.push_back(c[0]);
  ASSERT_TRUE(std::is_sorted(x.begin(), x.end()));
  const std::size_t left = std::count_if(x.begin(), x.end(), [](double v) { return v < 0.5; });
  for (std::size_t i = 0; i < x.size(); ++i) {
    ASSERT_EQ(s.masses[i], dx);
    // The j-th layer from the face on its side sits where (j + 1/2) layer masses lie between.
    const bool low = i < left;
    const double k = low ? static_cast<double>(i) : static_cast<double>(x.size() - 1 - i);
    const double a = low ? 0.0 : x[i], b = low ? x[i] : 1.0;
    ASSERT_NEAR(mass_between(a, b), (k + 0.5) * dx, quadrature_error(a, b)) << i;
    const double f = share(x[i]);
    ASSERT_NEAR(s.densities[i], rho(x[i]), 1e-14);
    ASSERT_NEAR(s.pressures[i], 1.0 + (0.1 - 1.0) * f, 1e-14);
    ASSERT_NEAR(s.velocities[i][0], 0.3 + (-0.2 - 0.3) * f, 1e-14);
  }
  // The outer layers where the sharp jump puts them: half their side's spacing from the face.
  EXPECT_NEAR(x[0], 0.5 * dx, 1e-12);
  EXPECT_NEAR(x[1] - x[0], dx, 1e-12);
  EXPECT_NEAR(1 - x.back(), 0.5 * dx / 0.125, 1e-12);
  EXPECT_NEAR(x.back() - x[x.size() - 2], dx / 0.125, 1e-12);
  // Each side's layers hold its region's mass to within a layer (the innermost more than a
  // quarter layer's mass from the plane).
  for (const double inner : {mass_between(x[left - 1], 0.5), mass_between(0.5, x[left])}) {
    EXPECT_GT(inner, 0.25 * dx);
    EXPECT_LT(inner, 1.25 * dx);
  }
  // Sharp (the default): layers x0 -/+ (k + 1/2) of each side's spacing.
  sod.smoothing = 0;
  const Snapshot sharp = riemann(1, {1, 1, 1}, sod, n, 1.4);
  ASSERT_EQ(sharp.size(), 200u + 25u);
  for (std::size_t i = 0; i < sharp.size(); ++i) {
    const double expected = i < 200 ? 0.5 - (199.5 - static_cast<double>(i)) * dx
                                    : 0.5 + (static_cast<double>(i - 200) + 0.5) * 8 * dx;
    ASSERT_NEAR(sharp.coordinates[i][0], expected, 1e-14) << i;
    ASSERT_EQ(sharp.pressures[i], i < 200 ? 1.0 : 0.1);
  }
}

/// Least-squares amplitude a of rho = c0 (1 + a sin(kx) + b cos(kx)).
double fitted_amplitude(const Snapshot& s, const std::vector<double>& rho, double k) {
  Eigen::MatrixXd A(static_cast<long>(s.size()), 3);
  Eigen::VectorXd y(static_cast<long>(s.size()));
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double x = s.coordinates[i][0];
    A.row(long(i)) << 1, std::sin(k * x), std::cos(k * x);
    y[long(i)] = rho[i];
  }
  const Eigen::Vector3d c = A.colPivHouseholderQr().solve(y);
  return c[1] / c[0];
}

/// A scene of `dim` dimensions in `box` with initial condition `initial`, periodic.
Scene scene_of(int dim, const std::array<double, 3>& box, InitialCondition initial,
               double gamma = 5.0 / 3.0) {
  Scene scene;
  scene.dimension = dim;
  scene.box = box;
  scene.gamma = gamma;
  scene.initial = std::move(initial);
  for (auto& axis : scene.boundary) axis = {Boundary::periodic, Boundary::periodic};
  return scene;
}

TEST(SoundWaveIc, DensityPerturbationMatchesTheAmplitudeToSecondOrder) {
  // SPH smooths a Fourier mode by the kernel's transform, 1 - (k sigma)^2 / 2 + O(k^4) with
  // sigma = h / 2 (Dehnen & Aly's definition of h), so the measured amplitude a obeys
  // a / A = 1 - (k h)^2 / 8 + O((k h)^4, A^2): the relative error falls 4x per doubling.
  SoundWaveIC wave;
  wave.amplitude = 1e-3;
  const Scene scene = scene_of(1, {1, 1, 1}, wave);
  const double eta = kernels::default_eta("cubic-spline", 1);
  const double k = 2 * std::numbers::pi;
  double previous = 0;
  for (int n : {50, 100, 200}) {
    const Snapshot s = from_scene(scene, n);
    const auto rho = sph_densities<CubicSpline<1>>(s, eta, nullptr);
    const double a = fitted_amplitude(s, rho, k);
    const double kh = k * eta / n;
    const double error = a / wave.amplitude - 1;
    EXPECT_NEAR(error, -kh * kh / 8, 0.1 * kh * kh / 8) << "n = " << n;
    if (previous != 0) {
      EXPECT_NEAR(previous / error, 4.0, 0.4) << "n = " << n;
    }
    previous = error;
  }
}

TEST(SoundWaveIc, VelocityAndPressureFollowTheWaveAtTheFinalPositions) {
  const double gamma = 5.0 / 3.0, A = 1e-3, c = std::sqrt(gamma);
  for (bool standing : {false, true}) {
    SoundWaveIC wave;
    wave.axis = 1;
    wave.amplitude = A;
    wave.wavelength = 0.25;
    wave.standing = standing;
    const Snapshot s = from_scene(scene_of(2, {0.5, 1, 1}, wave, gamma), 20);
    for (std::size_t i = 0; i < s.size(); ++i) {
      const double d = A * std::sin(2 * std::numbers::pi * s.coordinates[i][1] / 0.25);
      EXPECT_EQ(s.velocities[i][0], 0);
      EXPECT_NEAR(s.velocities[i][1], standing ? 0 : c * d, 1e-15);
      EXPECT_NEAR(s.pressures[i], 1 + gamma * d, 1e-15);
      EXPECT_NEAR(s.densities[i], 1 + d, 1e-15);
    }
  }
}

/// A profile scene, the bound M2 >= max |rho''| and the least density, for the spacing test.
struct ProfileCase {
  std::string name;
  Scene scene;
  double max_curvature;         ///< >= max |rho''| over the box
  double min_density;           ///< <= min rho over the box
  std::vector<double> kinks{};  ///< where rho' jumps (the bound needs rho in C^1)
};

std::vector<ProfileCase> profile_cases() {
  std::vector<ProfileCase> out;
  // Strong sound wave (A = 0.5 < 1 / gamma), a wavelength that does not divide the box.
  SoundWaveIC wave;
  wave.amplitude = 0.5;
  wave.wavelength = 0.7;
  const double k = 2 * std::numbers::pi / 0.7;
  out.push_back({"sound-wave", scene_of(1, {1, 1, 1}, wave), 0.5 * k * k, 0.5});
  wave.axis = 1;
  out.push_back({"sound-wave-y", scene_of(2, {0.5, 1, 1}, wave), 0.5 * k * k, 0.5});
  // McNally et al.: |rho''| = (rho1 - rho2) / 2 / (w L)^2 on every segment, L = box_y.
  KelvinHelmholtzIC kh;
  out.push_back({"kelvin-helmholtz", scene_of(2, {1, 1, 1}, kh),
                 0.5 * (kh.rho2 - kh.rho1) / (kh.width * kh.width), kh.rho1});
  // Exponential atmospheres, H = p0 / (rho0 g) = 0.25: rho'' = rho / H^2 <= rho_max / H^2.
  HydrostaticIC h;
  h.g = 4;
  out.push_back({"hydrostatic", scene_of(2, {0.5, 1, 1}, h), 16, std::exp(-4.0)});
  h.axis = 0;
  h.y0 = 0.4;
  h.mirrored = true;
  out.push_back({"hydrostatic-mirrored", scene_of(1, {1, 1, 1}, h), 16, std::exp(-0.6 * 4), {0.4}});
  return out;
}

TEST(ProfileIc, MassCoordinateToRoundOffAndSpacingFollowsTheDensity) {
  // On a cubic lattice each column along the axis holds n equal masses dm = F(L) / n (per
  // unit cross-section); the map puts particle i at F(x_i) = (i + 1/2) dm (root solved to
  // round-off). Between neighbours, F(x_{i+1}) - F(x_i) = dm = rho(x_mid) dx + rho''(xi)
  // dx^3 / 24 (midpoint rule, any xi in between), so |dx rho(x_mid) / dm - 1| <= M2 dx^2 /
  // 24 / (rho_min - M2 dx^2 / 24): the number density follows rho to second order.
  for (const ProfileCase& pc : profile_cases()) {
    const auto profile = axis_profile(pc.scene);
    ASSERT_TRUE(profile) << pc.name;
    const int a = profile->axis;
    const double L = pc.scene.box[a];
    for (int n : {32, 128}) {
      const Snapshot s = from_scene(pc.scene, n);
      // Columns: particles sharing their coordinates across the axis.
      std::map<std::array<double, 3>, std::vector<double>> columns;
      for (const auto& x : s.coordinates) {
        std::array<double, 3> key = x;
        key[a] = 0;
        columns[key].push_back(x[a]);
      }
      const double total = profile->cumulative(L);
      for (auto& [key, column] : columns) {
        std::sort(column.begin(), column.end());
        const double dm = total / static_cast<double>(column.size());
        for (std::size_t i = 0; i < column.size(); ++i)
          ASSERT_NEAR(profile->cumulative(column[i]), (static_cast<double>(i) + 0.5) * dm,
                      1e-14 * total)
              << pc.name << " n = " << n << " i = " << i;
        for (std::size_t i = 0; i + 1 < column.size(); ++i) {
          const double dx = column[i + 1] - column[i];
          if (std::any_of(pc.kinks.begin(), pc.kinks.end(), [&, &column = column](double k) {
                return column[i] < k && k < column[i + 1];
              }))
            continue;  // rho' jumps inside: an O(dx) error, not O(dx^2)
          const double rho_mid = profile->density(0.5 * (column[i] + column[i + 1]));
          const double q = pc.max_curvature * dx * dx / 24;
          // Round-off: F to 1e-14 total at both ends, relative to dm.
          const double bound = q / (pc.min_density - q) + 4e-14 * total / dm;
          ASSERT_LE(std::abs(dx * rho_mid / dm - 1), bound) << pc.name << " n = " << n;
        }
      }
    }
  }
}

TEST(ProfileIc, TotalMassIsTheIntegralOfTheDensity) {
  for (const ProfileCase& pc : profile_cases())
    for (Arrangement arrangement :
         {Arrangement::cubic, Arrangement::hexagonal, Arrangement::random}) {
      Scene scene = pc.scene;
      scene.arrangement = arrangement;
      const auto profile = axis_profile(scene);
      const int a = profile->axis;
      double area = 1;
      for (int d = 0; d < scene.dimension; ++d)
        if (d != a) area *= scene.box[d];
      const double expected = profile->cumulative(scene.box[a]) * area;
      const Snapshot s = from_scene(scene, 24);
      double mass = 0;
      for (double m : s.masses) {
        ASSERT_EQ(m, s.masses[0]);
        mass += m;
      }
      EXPECT_NEAR(mass, expected, 1e-13 * expected) << pc.name;
      for (const auto& x : s.coordinates)
        for (int d = 0; d < scene.dimension; ++d) {
          ASSERT_GE(x[d], 0) << pc.name;
          ASSERT_LE(x[d], scene.box[d]) << pc.name;
        }
    }
}

TEST(ProfileIc, KelvinHelmholtzShearAndSeedAtTheFinalPositions) {
  // More than 8 widths from the layers the shear is u1 or u2 to (u1 - u2) / 2 exp(-8).
  KelvinHelmholtzIC kh;
  const Snapshot s = from_scene(scene_of(2, {1, 1, 1}, kh), 64);
  std::size_t checked = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double x = s.coordinates[i][0], y = s.coordinates[i][1];
    ASSERT_NEAR(s.velocities[i][1], kh.amplitude * std::sin(2 * std::numbers::pi * x / 0.5), 1e-16);
    if (std::min(std::abs(y - 0.25), std::abs(y - 0.75)) < 8 * kh.width) continue;
    const bool band = y > 0.25 && y < 0.75;
    ASSERT_NEAR(s.velocities[i][0], band ? kh.u2 : kh.u1, 0.5 * std::exp(-8.0)) << y;
    ASSERT_NEAR(s.densities[i], band ? kh.rho2 : kh.rho1, 0.5 * std::exp(-8.0)) << y;
    ++checked;
  }
  EXPECT_GT(checked, s.size() / 10);  // 0.2 of the box lies 8 widths from the layers
}

TEST(SedovIc, ParticlesCarryTheBoxsBlastEnergyExactly) {
  for (int dim : {1, 2}) {
    for (Arrangement arrangement :
         {Arrangement::cubic, Arrangement::hexagonal, Arrangement::random}) {
      for (double radius_cells : {0.0, 1.5}) {
        SedovIC b;
        b.radius_cells = radius_cells;  // 0: the fixed radius 0.01, far below 1 / 20
        Scene scene = scene_of(dim, {1, 1, 1}, b, 1.4);
        scene.arrangement = arrangement;
        const Snapshot s = from_scene(scene, 20);
        double excess = 0;
        for (std::size_t i = 0; i < s.size(); ++i)
          excess += s.masses[i] * (s.internal_energies[i] - b.p0 / (0.4 * b.rho0));
        const double expected = b.box_energy(scene, mean_spacing(s));
        // The sum of N terms rounds to N eps relative.
        EXPECT_NEAR(excess, expected, 1e-13 * expected) << dim << " " << radius_cells;
        // Corner centre: the box holds 1/2^dim of E_dep (2E in 1D) up to the Gaussian tail
        // beyond the far faces, erf(1 / (sqrt 2 w)) ~ 1 - 1e-300.
        EXPECT_NEAR(expected, (dim == 1 ? 2.0 : 1.0) / std::pow(2.0, dim), 1e-15);
      }
    }
  }
}

TEST(SedovIc, LatticeMidpointSumNeedsNoRescalingAtAWidthOfOneAndAHalfSpacings) {
  // The midpoint sum of a Gaussian of width w on spacing s is its integral to a relative 2
  // exp(-2 pi^2 w^2 / s^2) per axis (Poisson summation), 1e-19 at w = 1.5 s: the rescaling is
  // 1 to round-off, so every particle's pressure is the SedovIC formula itself.
  SedovIC b;
  b.radius_cells = 1.5;
  const Scene scene = scene_of(2, {1, 1, 1}, b, 1.4);
  const Snapshot s = from_scene(scene, 32);
  const double w = 1.5 / 32;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double r2 =
        s.coordinates[i][0] * s.coordinates[i][0] + s.coordinates[i][1] * s.coordinates[i][1];
    const double p = b.p0 + 0.4 * std::exp(-r2 / (2 * w * w)) / (2 * std::numbers::pi * w * w);
    ASSERT_NEAR(s.pressures[i], p, 1e-12 * p) << i;
  }
}

TEST(NohIc, VelocitiesPointToTheCentreWithSpeedU0) {
  NohIC noh;
  noh.u0 = 0.7;
  for (int dim : {1, 2, 3}) {
    // An odd count puts a lattice point on the centre, computed as the lattice computes it.
    const int n = 9;
    const double dx = 2.0 / n;
    noh.centre = {4.5 * dx, 4.5 * dx, 4.5 * dx};
    for (Arrangement arrangement : {Arrangement::cubic, Arrangement::random}) {
      Scene scene = scene_of(dim, {2, 2, 2}, noh);
      scene.arrangement = arrangement;
      const Snapshot s = from_scene(scene, n);
      bool centre_found = false;
      for (std::size_t i = 0; i < s.size(); ++i) {
        double r2 = 0, v2 = 0, radial = 0;
        for (int d = 0; d < dim; ++d) {
          const double x = s.coordinates[i][d] - noh.centre[d];
          r2 += x * x;
          v2 += s.velocities[i][d] * s.velocities[i][d];
          radial += s.velocities[i][d] * x;
        }
        if (r2 == 0) {
          centre_found = true;
          EXPECT_EQ(v2, 0);
          continue;
        }
        ASSERT_NEAR(std::sqrt(v2), noh.u0, 1e-15);
        ASSERT_NEAR(radial, -noh.u0 * std::sqrt(r2), 1e-14);  // v = -u0 r_hat
        ASSERT_EQ(s.pressures[i], noh.p0);
        ASSERT_EQ(s.densities[i], noh.rho0);
      }
      if (arrangement == Arrangement::cubic) {
        EXPECT_TRUE(centre_found) << dim;
      }
    }
  }
}

TEST(GreshoIc, VelocityAndPressureAtTheParticlesAreTheFormula) {
  // Liska & Wendroff 2003, sect. 4.4, written out again here (rho0 = 1).
  const GreshoIC g;
  for (Arrangement arrangement : {Arrangement::cubic, Arrangement::hexagonal}) {
    Scene scene = scene_of(2, {1, 1, 1}, g, 1.4);
    scene.arrangement = arrangement;
    const Snapshot s = from_scene(scene, 40);
    for (std::size_t i = 0; i < s.size(); ++i) {
      const double x = s.coordinates[i][0] - 0.5, y = s.coordinates[i][1] - 0.5;
      const double r = std::hypot(x, y);
      const double v_phi = r < 0.2 ? 5 * r : r < 0.4 ? 2 - 5 * r : 0;
      const double p = r < 0.2   ? 5 + 12.5 * r * r
                       : r < 0.4 ? 9 + 12.5 * r * r - 20 * r + 4 * std::log(5 * r)
                                 : 3 + 4 * std::log(2.0);
      const auto& v = s.velocities[i];
      ASSERT_NEAR(v[0] * x + v[1] * y, 0, 1e-15);            // no radial velocity
      ASSERT_NEAR((v[1] * x - v[0] * y) / r, v_phi, 1e-14);  // v . phi_hat
      ASSERT_NEAR(s.pressures[i], p, 1e-14);
    }
  }
}

TEST(ArrangementIc, RandomIsDeterministicPerSeedAndFillsTheBox) {
  Scene scene = scene_of(2, {1, 0.5, 1}, UniformIC{{2.0, {0.3, 0, 0}, 1.0}});
  scene.arrangement = Arrangement::random;
  scene.seed = 3;
  const Snapshot a = from_scene(scene, 20), b = from_scene(scene, 20);
  EXPECT_EQ(a.coordinates, b.coordinates);
  ASSERT_EQ(a.size(), 20u * 10u);  // the cubic lattice's count
  for (const auto& x : a.coordinates) {
    EXPECT_GE(x[0], 0);
    EXPECT_LT(x[0], 1);
    EXPECT_GE(x[1], 0);
    EXPECT_LT(x[1], 0.5);
  }
  EXPECT_EQ(a.velocities[0][0], 0.3);
  scene.seed = 4;
  EXPECT_NE(from_scene(scene, 20).coordinates, a.coordinates);
  scene.arrangement = Arrangement::hexagonal;
  EXPECT_EQ(from_scene(scene, 10).size(), 10u * 6u);  // round(0.5 / (0.1 sqrt 3 / 2)) = 6 rows
}

// The glass arrangement is ic::glass of the random arrangement's count and seed: same count,
// every particle in the box, and far from random: no pair closer than half the mean spacing
// (a random start of 200 points has pairs ~ 1/200 of a spacing apart; relax_test.cpp bounds
// the glass's density error).
TEST(ArrangementIc, GlassIsTheRelaxedRandomStartInAPeriodicBox) {
  Scene scene = scene_of(2, {1, 0.5, 1}, UniformIC{{2.0, {0, 0, 0}, 1.0}});
  for (auto& axis : scene.boundary) axis = {Boundary::periodic, Boundary::periodic};
  scene.arrangement = Arrangement::glass;
  const Snapshot g = from_scene(scene, 20);
  ASSERT_EQ(g.size(), 20u * 10u);
  const double spacing = mean_spacing(g);
  double closest = 1e300;
  for (std::size_t i = 0; i < g.size(); ++i) {
    EXPECT_GE(g.coordinates[i][1], 0);
    EXPECT_LT(g.coordinates[i][1], 0.5);
    for (std::size_t j = 0; j < i; ++j) {
      double dx = std::abs(g.coordinates[i][0] - g.coordinates[j][0]);
      double dy = std::abs(g.coordinates[i][1] - g.coordinates[j][1]);
      dx = std::min(dx, 1 - dx);
      dy = std::min(dy, 0.5 - dy);
      closest = std::min(closest, std::hypot(dx, dy));
    }
  }
  EXPECT_GT(closest, 0.5 * spacing);
  scene.boundary[0] = {Boundary::reflective, Boundary::reflective};
  EXPECT_THROW(from_scene(scene, 20), Error);
}

TEST(ArrangementIc, UnsupportedCombinationsAreErrorsNamingTheKey) {
  RiemannIC sod;
  sod.left = {1, {0, 0, 0}, 1};
  sod.right = {0.125, {0, 0, 0}, 0.1};
  Scene scene = scene_of(1, {1, 1, 1}, sod);
  scene.arrangement = Arrangement::hexagonal;
  try {
    from_scene(scene, 20);
    ADD_FAILURE() << "riemann with a hexagonal arrangement must be an Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("initial.arrangement"), std::string::npos) << e.what();
  }
  scene.initial = AdvectionIC{};
  EXPECT_THROW(from_scene(scene, 20), Error);
}

TEST(LatticeIc, MassesGiveTheDensityAndCountsFitTheBox) {
  const GasState state{2.0, {0.1, 0, 0}, 3.0};
  for (int dim : {1, 2, 3}) {
    const std::array<double, 3> box{1.0, 0.5, 0.25};
    for (const Snapshot& s :
         {cubic_lattice(dim, box, 16, state, 1.4), hexagonal_lattice(dim, box, 16, state, 1.4)}) {
      double mass = 0, volume = 1;
      for (double m : s.masses) mass += m;
      for (int d = 0; d < dim; ++d) volume *= box[d];
      EXPECT_NEAR(mass / volume, state.rho, 1e-12 * state.rho) << dim;
      for (const auto& x : s.coordinates)
        for (int d = 0; d < dim; ++d) {
          EXPECT_GT(x[d], 0);
          EXPECT_LT(x[d], box[d]);
        }
      EXPECT_EQ(s.velocities[0][0], 0.1);
      EXPECT_NEAR(s.internal_energies[0], 3.0 / (0.4 * 2.0), 1e-15);
    }
  }
  // Hexagonal 2D: rows a = 1/10 apart along x, 12 rows (round(1 / (a sqrt(3) / 2)), even),
  // so the nearest neighbour is the diagonal one at sqrt((a/2)^2 + (1/12)^2).
  const Snapshot hex = hexagonal_lattice(2, {1, 1, 1}, 10, state, 1.4);
  ASSERT_EQ(hex.size(), 120u);
  double nearest = 1;
  for (std::size_t j = 1; j < hex.size(); ++j)
    nearest = std::min(nearest, std::hypot(hex.coordinates[j][0] - hex.coordinates[0][0],
                                           hex.coordinates[j][1] - hex.coordinates[0][1]));
  EXPECT_NEAR(nearest, std::hypot(0.05, 1.0 / 12), 1e-14);
  const Snapshot r1 = random_uniform(2, {1, 1, 1}, 100, state, 1.4, 5);
  const Snapshot r2 = random_uniform(2, {1, 1, 1}, 100, state, 1.4, 5);
  EXPECT_EQ(r1.coordinates, r2.coordinates);
}

TEST(FromScene, UsesTheScenesInitialCondition) {
  Scene scene;
  scene.dimension = 1;
  scene.initial = UniformIC{{1.5, {0, 0, 0}, 1}};
  EXPECT_EQ(from_scene(scene, 20).size(), 20u);
  scene.initial = AdvectionIC{};
  EXPECT_THROW(from_scene(scene, 20), Error);
}

std::filesystem::path write_text(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::path(testing::TempDir()) / name;
  std::ofstream(path) << text;
  return path;
}

std::string error_of(const std::filesystem::path& path) {
  try {
    read_ascii_ic(path);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(AsciiIc, ReadsTheSeedFormatIn1DAnd2D) {
  const Snapshot one = read_ascii_ic(write_text("ic1.dat",
                                                "# seed IC\nndim = 1\nnpart = 2\n"
                                                "0.25 0.5 1.0 2.0\n0.75 0.5 -1.0 3.0\n"));
  ASSERT_EQ(one.size(), 2u);
  EXPECT_EQ(one.dimension, 1);
  EXPECT_EQ(one.coordinates[1][0], 0.75);
  EXPECT_EQ(one.masses[0], 0.5);
  EXPECT_EQ(one.velocities[1][0], -1.0);
  EXPECT_EQ(one.pressures[1], 3.0);
  const Snapshot two = read_ascii_ic(
      write_text("ic2.dat", "ndim = 2\nnpart = 1\n0.1 0.2 0.3 0.4 0.5 0.6 # comment\n"));
  EXPECT_EQ(two.coordinates[0], (std::array<double, 3>{0.1, 0.2, 0}));
  EXPECT_EQ(two.velocities[0], (std::array<double, 3>{0.4, 0.5, 0}));
  EXPECT_EQ(two.pressures[0], 0.6);
}

TEST(AsciiIc, TruncatedOrBadFileIsAnErrorNamingFileAndLine) {
  const auto truncated = write_text("trunc.dat", "ndim = 1\nnpart = 3\n0.1 1 0 1\n0.2 1 0 1\n");
  EXPECT_NE(error_of(truncated).find(truncated.string() + ":4:"), std::string::npos)
      << error_of(truncated);
  EXPECT_NE(error_of(truncated).find("truncated"), std::string::npos);
  const auto bad_row = write_text("bad.dat", "ndim = 2\nnpart = 2\n0.1 0.2 1 0 0 3\n0.2 x\n");
  EXPECT_NE(error_of(bad_row).find(bad_row.string() + ":4:"), std::string::npos)
      << error_of(bad_row);
  const auto no_header = write_text("nohead.dat", "0.1 1 0 1\n");
  EXPECT_NE(error_of(no_header).find(no_header.string() + ":1:"), std::string::npos)
      << error_of(no_header);
  const auto extra = write_text("extra.dat", "ndim = 1\nnpart = 1\n0.1 1 0 1\n0.2 1 0 1\n");
  EXPECT_NE(error_of(extra).find(extra.string() + ":4:"), std::string::npos);
  EXPECT_NE(error_of("/nonexistent/ic.dat").find("/nonexistent/ic.dat"), std::string::npos);
}

// An IC written by an independent writer (h5py, SWIFT's singular dataset names, no
// pressures) and the same particles in the seed's ASCII format give the same particles, the
// HDF5 one with p = (gamma - 1) rho u.
TEST(ParticlesFromFile, SwiftHdf5ByH5pyAndSeedAsciiGiveTheSameParticles) {
  const auto dir = std::filesystem::path(testing::TempDir()) / "hydro_ic_file_test";
  std::filesystem::create_directories(dir);
  const auto hdf5 = dir / "ic.hdf5", ascii = dir / "ic.txt", script = dir / "write.py";
  std::ofstream(script) << R"(import sys, h5py, numpy as np
with h5py.File(sys.argv[1], "w") as f:
    h = f.create_group("Header")
    h.attrs["BoxSize"] = 1.0
    h.attrs["Dimension"] = 1
    h.attrs["NumPart_Total"] = np.array([4, 0, 0, 0, 0, 0], dtype=np.uint32)
    h.attrs["Flag_Entropy_ICs"] = 0
    p = f.create_group("PartType0")
    x = np.zeros((4, 3)); x[:, 0] = [0.125, 0.375, 0.625, 0.875]
    v = np.zeros((4, 3)); v[:, 0] = [0.5, -0.25, 0.0, 1.0]
    p["Coordinates"] = x
    p["Velocities"] = v
    p["Masses"] = np.full(4, 0.25)
    p["Density"] = np.array([1.0, 2.0, 1.0, 0.5])
    p["InternalEnergy"] = np.array([1.5, 3.0, 0.75, 6.0])
    p["ParticleIDs"] = np.arange(10, 14, dtype=np.int64)
)";
  const std::string command = "/usr/bin/python3 " + script.string() + " " + hdf5.string();
  ASSERT_EQ(std::system(command.c_str()), 0) << command << " (python3-h5py: ci/bootstrap)";
  Scene scene;
  scene.dimension = 1;
  scene.gamma = 5.0 / 3.0;
  scene.box = {1, 1, 1};
  const Snapshot h = particles_from_file(scene, hdf5);
  ASSERT_EQ(h.size(), 4u);
  const double p[4] = {1.0, 4.0, 0.5, 2.0};  // (5/3 - 1) rho u
  for (std::size_t i = 0; i < 4; ++i) EXPECT_NEAR(h.pressures[i], p[i], 1e-15 * p[i]) << i;
  EXPECT_EQ(h.ids, (std::vector<long long>{10, 11, 12, 13}));
  std::ofstream(ascii) << "ndim = 1\nnpart = 4\n0.125 0.25 0.5 1\n0.375 0.25 -0.25 4\n"
                          "0.625 0.25 0 0.5\n0.875 0.25 1 2\n";
  const Snapshot a = particles_from_file(scene, ascii);
  EXPECT_EQ(a.coordinates, h.coordinates);
  EXPECT_EQ(a.velocities, h.velocities);
  EXPECT_EQ(a.masses, h.masses);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_NEAR(a.pressures[i], h.pressures[i], 1e-15 * p[i]);
  // The scene decides: another dimension or box is an Error naming the file.
  scene.box = {0.5, 1, 1};
  EXPECT_THROW(particles_from_file(scene, hdf5), Error);
  scene.box = {1, 1, 1};
  scene.dimension = 2;
  EXPECT_THROW(particles_from_file(scene, ascii), Error);
}

}  // namespace
}  // namespace hydro::ic
