// Sweep expansion: Cartesian product, axes a method does not use collapsed, overrides, ids.
#include "verification/sweep.hpp"
#include "verification/case_file.hpp"

#include "solver/kernels/by_name.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

namespace hydro::verification {
namespace {

Case sample_case() {
  Case c = load_case(std::filesystem::path(HYDRO_SOURCE_DIR) / "verification/testdata/valid.toml");
  c.sweep.method = {"grid-godunov", "grid-muscl", "sph", "mfm"};
  c.sweep.riemann = {"exact", "hllc"};
  c.sweep.limiter = {"minmod", "vanleer", "mc"};
  c.sweep.kernel = {"cubic-spline", "wendland-c2"};
  c.sweep.eta = {1.2, 1.5};
  c.sweep.resolution = {16, 32, 64};
  return c;
}

TEST(Sweep, ProductWithCollapsedAxes) {
  const Case c = sample_case();
  const auto points = expand(c);
  // godunov: riemann only (2); muscl: riemann x limiter (6); sph: kernel x eta (4);
  // mfm: kernel x eta x riemann x limiter (24); each x 3 resolutions.
  EXPECT_EQ(points.size(), (2u + 6u + 4u + 24u) * 3u);
  std::set<std::string> ids;
  for (const auto& p : points) ids.insert(p.id);
  EXPECT_EQ(ids.size(), points.size());
  // The order: method outermost, resolution innermost.
  EXPECT_EQ(points[0].choice.method, "grid-godunov");
  EXPECT_EQ(points[0].choice.resolution, 16);
  EXPECT_EQ(points[2].choice.resolution, 64);
  EXPECT_EQ(points.back().choice.method, "mfm");
}

TEST(Sweep, OverridesAndQuick) {
  Case c = sample_case();
  c.quick.resolution = {8, 16, 32};
  SweepOverrides o;
  parse_axis_option(o.axes, "--methods", "grid-godunov");
  parse_axis_option(o.axes, "--riemann", "all");
  o.quick = true;
  const auto points = expand(c, o);
  ASSERT_EQ(points.size(), 4u * 3u);
  EXPECT_EQ(points[0].choice.resolution, 8);
  parse_axis_option(o.axes, "--resolutions", "100,100,200");  // a repeated value runs once
  EXPECT_EQ(expand(c, o).size(), 4u * 2u);
  parse_axis_option(o.axes, "--kernels", "all");
  EXPECT_EQ(o.axes.kernel.size(), kernels::names().size());
  EXPECT_THROW(parse_axis_option(o.axes, "--methods", "grid-roe"), Error);
  EXPECT_THROW(parse_axis_option(o.axes, "--resolutions", "12x"), Error);
}

TEST(Sweep, AGivenCflIsKeptAndNoneGivenIsEachMethodsDefaultForTheDimension) {
  Case c = sample_case();
  c.sweep.method = {"grid-muscl", "sph", "mfm", "mfv"};
  c.sweep.resolution = {16};
  c.sweep.kernel = {"cubic-spline"};
  c.sweep.eta = {};
  c.sweep.riemann = {"hllc"};
  c.sweep.limiter = {"vanleer"};
  EXPECT_TRUE(c.sweep.cfl.empty());  // valid.toml gives none
  auto cfl_of = [&](const std::string& method) {
    std::set<double> cfls;
    for (const auto& p : expand(c))
      if (p.choice.method == method) cfls.insert(p.choice.cfl);
    return cfls;
  };
  for (int dim : {1, 2, 3}) {
    c.scene.dimension = dim;
    SCOPED_TRACE("dimension " + std::to_string(dim));
    for (const std::string m : {"grid-muscl", "sph", "mfm"})
      EXPECT_EQ(cfl_of(m), (std::set<double>{0.8})) << m;
    // MFV's round-off grows at 0.7 on a 3D glass at rest (cases/uniform-3d.toml).
    EXPECT_EQ(cfl_of("mfv"), (std::set<double>{dim == 3 ? 0.5 : 0.8}));
  }
  c.sweep.cfl = {0.3, 0.9};
  EXPECT_EQ(cfl_of("mfv"), (std::set<double>{0.3, 0.9}));
  EXPECT_EQ(cfl_of("mfm"), (std::set<double>{0.3, 0.9}));
}

TEST(Sweep, MethodTablesReplaceTheGeneralAxesForTheirMethod) {
  Case c = sample_case();
  c.sweep.method = {"grid-godunov", "sph"};
  c.sweep.riemann = {"hllc"};
  c.sweep.eta = {};
  c.sweep_of["sph"].resolution = {8, 12};
  c.sweep_of["sph"].kernel = {"wendland-c4"};
  c.quick.resolution = {4, 5, 6};
  c.quick_of["sph"].resolution = {3};
  auto count = [](const std::vector<SweepPoint>& points, std::string m) {
    return std::count_if(points.begin(), points.end(),
                         [m](const SweepPoint& p) { return p.choice.method == m; });
  };
  const auto full = expand(c);
  ASSERT_EQ(full.size(), 3u + 2u);
  EXPECT_EQ(full[3].choice.resolution, 8);
  EXPECT_EQ(full[4].choice.resolution, 12);
  EXPECT_EQ(full[4].choice.kernel, "wendland-c4");
  EXPECT_EQ(full[4].choice.eta, kernels::default_eta("wendland-c4", 1));
  // --quick: [quick] for the grid, [quick.sph] for SPH.
  SweepOverrides o;
  o.quick = true;
  const auto quick = expand(c, o);
  EXPECT_EQ(count(quick, "grid-godunov"), 3);
  ASSERT_EQ(count(quick, "sph"), 1);
  EXPECT_EQ(quick.back().choice.resolution, 3);
  // Without [quick.sph], SPH keeps its [sweep.sph] resolutions under --quick.
  c.quick_of.clear();
  EXPECT_EQ(count(expand(c, o), "sph"), 2);
  // The command line replaces every method's axes.
  parse_axis_option(o.axes, "--resolutions", "20");
  for (const auto& p : expand(c, o)) EXPECT_EQ(p.choice.resolution, 20);
}

// In 1D N_neigh = 2 Gamma eta (the segment of half-width H = Gamma h holds 2 H / dx particles,
// h = eta dx): each kernel gets its own eta for the same neighbour number.
TEST(Sweep, NeighboursGiveEachKernelTheEtaOfThatNumber) {
  Case c = sample_case();
  c.sweep.method = {"grid-godunov", "sph"};
  c.sweep.eta = {};
  c.sweep.neighbours = {4, 6.5};
  c.sweep.resolution = {16};
  const auto points = expand(c);
  ASSERT_EQ(points.size(), 2u + 2u * 2u);               // Godunov: two Riemann solvers
  EXPECT_EQ(points[0].choice.eta, MethodChoice{}.eta);  // the grid has no eta
  for (std::size_t i = 2; i < points.size(); ++i) {
    const MethodChoice& ch = points[i].choice;
    const double n = i % 2 ? 6.5 : 4.0;
    EXPECT_NEAR(ch.eta, n / (2 * kernels::gamma_of(ch.kernel, 1)), 1e-14 * ch.eta) << ch.kernel;
    EXPECT_NEAR(kernels::neighbours_of(ch.kernel, 1, ch.eta), n, 1e-13 * n);
  }
  EXPECT_NE(points[2].choice.eta, points[4].choice.eta);  // cubic spline and Wendland C2
}

// In 2D the disc of radius Gamma eta dx holds pi (Gamma eta)^2 particles.
TEST(Sweep, NeighboursIn2DFollowTheDiscArea) {
  Case c = sample_case();
  c.scene.dimension = 2;
  c.sweep.method = {"sph"};
  c.sweep.kernel = {"wendland-c4"};
  c.sweep.eta = {};
  c.sweep.neighbours = {50};
  c.sweep.resolution = {16};
  const auto points = expand(c);
  ASSERT_EQ(points.size(), 1u);
  EXPECT_NEAR(points[0].choice.eta,
              std::sqrt(50 / std::numbers::pi) / kernels::gamma_of("wendland-c4", 2), 1e-14);
}

// eta and neighbours are one axis: an override giving either replaces the other.
TEST(Sweep, EtaAndNeighboursOverrideEachOther) {
  Case c = sample_case();
  c.sweep.method = {"sph"};
  c.sweep.kernel = {"cubic-spline"};
  c.sweep.resolution = {16};
  c.quick.neighbours = {5};
  SweepOverrides quick;
  quick.quick = true;
  auto points = expand(c, quick);
  ASSERT_EQ(points.size(), 1u);
  EXPECT_NEAR(kernels::neighbours_of("cubic-spline", 1, points[0].choice.eta), 5, 1e-13);
  parse_axis_option(quick.axes, "--eta", "1.3");
  points = expand(c, quick);
  ASSERT_EQ(points.size(), 1u);
  EXPECT_EQ(points[0].choice.eta, 1.3);
  c.sweep_of["sph"].neighbours = {7, 8};
  SweepOverrides none;
  EXPECT_EQ(expand(c, none).size(), 2u);  // [sweep.sph] replaces sweep.eta
  EXPECT_THROW(parse_axis_option(none.axes, "--neighbours", "1"), Error);
  EXPECT_THROW(parse_axis_option(none.axes, "--neighbours", "0.5"), Error);
}

TEST(Sweep, IdsAreStableAndFollowTheConfiguration) {
  const Case c = sample_case();
  MethodChoice a;
  a.method = "grid-godunov";
  MethodChoice b = a;
  b.kernel = "wendland-c6";  // unused by grid-godunov: same run
  EXPECT_EQ(run_id(c, a), run_id(c, b));
  b.riemann = "trrs";
  EXPECT_NE(run_id(c, a), run_id(c, b));
  const Case d =
      load_case(std::filesystem::path(HYDRO_SOURCE_DIR) / "verification/testdata/valid.toml",
                {"initial.left.p=2"});
  EXPECT_NE(run_id(c, a), run_id(d, a));
  EXPECT_EQ(run_id(c, a), run_id(sample_case(), a));
  EXPECT_EQ(run_id(c, a).size(), 16u);
}

}  // namespace
}  // namespace hydro::verification
