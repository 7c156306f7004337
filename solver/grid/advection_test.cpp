// The advection schemes: measured orders on a smooth periodic profile, and boundedness of a
// square wave under TVD limiters.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "solver/grid/grid.hpp"
#include "solver/grid/grid_test_util.hpp"
#include "solver/ic/initial_state.hpp"

namespace hydro::grid {
namespace {

RunConfig advection_config(std::string method, std::string limiter, AdvectionIC::Profile profile,
                           int resolution, double t_end) {
  RunConfig c;
  c.scene.dimension = 1;
  c.scene.t_end = t_end;
  c.scene.boundary[0] = {Boundary::periodic, Boundary::periodic};
  AdvectionIC ic;
  ic.profile = profile;
  ic.velocity = 1.0;
  ic.width = 0.15;
  c.scene.initial = ic;
  c.choice.method = method;
  c.choice.limiter = limiter;
  c.choice.resolution = resolution;
  c.choice.cfl = 0.8;
  return c;
}

double l1_error(const RunConfig& c, const RunResult& r) {
  const auto& ic = std::get<AdvectionIC>(c.scene.initial);
  double sum = 0;
  for (std::size_t i = 0; i < r.final.size(); ++i)
    sum +=
        std::abs(r.final.densities[i] - ic.value_at(r.final.coordinates[i][0], 1.0, r.final.time));
  return sum / static_cast<double>(r.final.size());
}

double measured_order(std::string method) {
  const std::vector<int> n{64, 128, 256, 512};
  std::vector<double> err;
  for (int cells : n) {
    // One full period: the exact solution is the initial profile.
    const RunConfig c = advection_config(method, "none", AdvectionIC::Profile::sine, cells, 1.0);
    const RunResult r = Family::run(c);
    EXPECT_EQ(r.status, Status::ok) << r.reason;
    EXPECT_DOUBLE_EQ(r.final.time, 1.0);
    err.push_back(l1_error(c, r));
  }
  for (std::size_t i = 0; i + 1 < err.size(); ++i) EXPECT_LT(err[i + 1], err[i]);
  const double p = testing::order(n, err);
  std::printf("measured L1 order of %s: %.3f\n", method.data(), p);
  return p;
}

TEST(Advection, PiecewiseConstantIsFirstOrder) {
  EXPECT_GE(measured_order("advection-pwconst"), 0.9);
}

TEST(Advection, PiecewiseLinearIsSecondOrder) {
  EXPECT_GE(measured_order("advection-pwlin"), 1.9);
}

TEST(Advection, WafIsSecondOrder) {
  EXPECT_GE(measured_order("advection-waf"), 1.9);
}

TEST(Advection, SquareWaveStaysWithinItsInitialBoundsWithTvdLimiters) {
  for (std::string m : {"advection-pwlin", "advection-waf"}) {
    for (std::string l : {"minmod", "superbee", "vanleer", "mc"}) {
      const RunConfig c = advection_config(m, l, AdvectionIC::Profile::square, 200, 2.0);
      const RunResult r = Family::run(c);
      ASSERT_EQ(r.status, Status::ok) << r.reason;
      const auto [lo, hi] = std::minmax_element(r.final.densities.begin(), r.final.densities.end());
      // A TVD scheme creates no new extrema (Harten 1983): only round-off may cross the bounds.
      EXPECT_GE(*lo, -1e-14) << m << " " << l;
      EXPECT_LE(*hi, 1 + 1e-14) << m << " " << l;
      // ... and the wave has not been smeared away (the upwind scheme would keep < 0.9 here).
      EXPECT_GT(*hi, 0.99) << m << " " << l;
    }
  }
}

TEST(Advection, UnlimitedSchemesOvershootASquareWave) {
  // The counterpart of the test above: without a limiter, Godunov's theorem says a
  // second-order linear scheme must create new extrema at a discontinuity.
  const RunConfig c =
      advection_config("advection-waf", "none", AdvectionIC::Profile::square, 200, 1.0);
  const RunResult r = Family::run(c);
  ASSERT_EQ(r.status, Status::ok) << r.reason;
  EXPECT_GT(*std::max_element(r.final.densities.begin(), r.final.densities.end()), 1.01);
}

}  // namespace
}  // namespace hydro::grid
