#include "reference/exact_riemann.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "solver/error.hpp"

namespace hydro::reference {
namespace {

using riemann::Exact;
using riemann::State;
using std::string;

/// A problem on [0, 1] with the discontinuity at x0 = 0.5, sampled at time t.
struct Case {
  std::string name;
  State left, right;
  double t;
};

/// Toro 2009, Table 4.1 (tests 1-5, gamma = 1.4, with the output times of his section 4.3.3),
/// plus the three vacuum patterns of Toro 4.6.
const std::vector<Case> kCases{
    {"toro1", {1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}, 0.25},
    {"toro2", {1.0, -2.0, 0.4}, {1.0, 2.0, 0.4}, 0.15},
    {"toro3", {1.0, 0.0, 1000.0}, {1.0, 0.0, 0.01}, 0.012},
    {"toro4", {1.0, 0.0, 0.01}, {1.0, 0.0, 100.0}, 0.035},
    {"toro5", {5.99924, 19.5975, 460.894}, {5.99242, -6.19633, 46.0950}, 0.035},
    {"vacuum-generated", {1.0, -4.0, 0.4}, {1.0, 4.0, 0.4}, 0.05},
    {"vacuum-right", {1.0, 0.5, 1.0}, {0.0, 0.0, 0.0}, 0.05},
    {"vacuum-left", {0.0, 0.0, 0.0}, {1.0, -0.5, 1.0}, 0.05},
};
const IdealGas kAir{1.4};
constexpr double kRel = 1e-10;  // the agreement the issue asks for; both solve to ~1e-15

TEST(ExactRiemannReference, AgreesWithSolverOnStarStates) {
  for (const Case& c : kCases) {
    const ExactRiemann ref(kAir.gamma, c.left, c.right, 0.5);
    const riemann::Star s = riemann::solve<Exact>(kAir, c.left, c.right);
    const double speed = std::abs(c.left.u) + std::abs(c.right.u) + 1;
    EXPECT_NEAR(ref.p_star(), s.p, kRel * s.p) << c.name;
    EXPECT_NEAR(ref.u_star(), s.u, kRel * speed) << c.name;
  }
}

TEST(ExactRiemannReference, AgreesWithSolverOnProfilesAt1000Points) {
  for (const Case& c : kCases) {
    const ExactRiemann ref(kAir.gamma, c.left, c.right, 0.5);
    const riemann::Star s = riemann::solve<Exact>(kAir, c.left, c.right);
    const double rho_scale = std::max(c.left.rho, c.right.rho);
    const double p_scale = std::max(c.left.p, c.right.p);
    const double u_scale = std::abs(c.left.u) + std::abs(c.right.u) + 1;
    int star_samples = 0;
    for (int i = 0; i < 1000; ++i) {
      const double x = (i + 0.5) / 1000.0;
      const State a = ref.at(x, c.t);
      const State b = riemann::sample<Exact>(kAir, c.left, c.right, s, (x - 0.5) / c.t).w;
      EXPECT_NEAR(a.rho, b.rho, kRel * (std::abs(b.rho) + rho_scale)) << c.name << " x " << x;
      EXPECT_NEAR(a.u, b.u, kRel * u_scale) << c.name << " x " << x;
      EXPECT_NEAR(a.p, b.p, kRel * (std::abs(b.p) + p_scale)) << c.name << " x " << x;
      if (b.p == s.p && !s.vacuum) ++star_samples;
    }
    if (!s.vacuum) {
      EXPECT_GT(star_samples, 0) << c.name << ": the star region was not sampled";
    }
  }
}

TEST(ExactRiemannReference, ToroTest5WithRoundedDataIsNotTheTablesValue) {
  // Table 4.1 prints test 5's data rounded to 6 digits; Toro's printed p* = 1691.64 and
  // u* = 8.68975 belong to the unrounded data (see solver/riemann/riemann_test.cpp). With the
  // rounded data the reference gives p* = 1691.647 and u* = 8.68977: the difference is the
  // sensitivity of p* to the data, not an error of either solver.
  const ExactRiemann ref(1.4, {5.99924, 19.5975, 460.894}, {5.99242, -6.19633, 46.0950});
  EXPECT_NEAR(ref.p_star(), 1691.647, 0.5e-3);
  EXPECT_NEAR(ref.u_star(), 8.68977, 0.5e-5);
}

TEST(ExactRiemannReference, InitialStateAtTimeZeroAndErrors) {
  const ExactRiemann ref(1.4, {1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}, 0.5);
  EXPECT_EQ(ref.at(0.2, 0).rho, 1.0);
  EXPECT_EQ(ref.at(0.7, 0).rho, 0.125);
  EXPECT_THROW(ref.at(0.2, -1), Error);
  EXPECT_THROW(ExactRiemann(1.4, {-1.0, 0.0, 1.0}, {1.0, 0.0, 1.0}), Error);
  EXPECT_THROW(ExactRiemann(1.4, {1.0, 0.0, 1.0}, {1.0, 0.0, -1.0}), Error);
  EXPECT_THROW(ExactRiemann(1.0, {1.0, 0.0, 1.0}, {1.0, 0.0, 1.0}), Error);
}

}  // namespace
}  // namespace hydro::reference
