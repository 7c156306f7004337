#include "solver/reconstruction/limiters.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace hydro::reconstruction {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// f.template operator()<L>() for every TVD limiter of the list.
template <class F>
void for_each_tvd(F&& f) {
  for_each_choice(AllLimiters{}, [&]<class L>() {
    if constexpr (L::tvd) f.template operator()<L>();
  });
}

TEST(Limiters, EveryLimiterIsOneForSmoothData) {
  // phi(1) = 1 is what makes each limited scheme second order on smooth data.
  for_each_choice(AllLimiters{}, []<class L>() { EXPECT_DOUBLE_EQ(L::phi(1.0), 1.0) << L::name; });
}

TEST(Limiters, TvdLimitersLieInSwebysRegionAndAreSymmetric) {
  for_each_tvd([]<class L>() {
    for (double r = -3; r <= 6; r += 0.125) {
      const double f = L::phi(r);
      if (r <= 0) {
        EXPECT_EQ(f, 0.0) << L::name << " r=" << r;
        continue;
      }
      // Sweby's second-order TVD region: min(1, r) <= phi <= min(2r, 2) (minmod and superbee
      // bound it).
      EXPECT_GE(f, std::min(1.0, r) - 1e-15) << L::name << " r=" << r;
      EXPECT_LE(f, std::min(2 * r, 2.0) + 1e-15) << L::name << " r=" << r;
      // Symmetry phi(r) / r = phi(1 / r): the slope does not depend on the sweep direction.
      EXPECT_NEAR(f / r, L::phi(1 / r), 1e-14) << L::name << " r=" << r;
    }
    EXPECT_TRUE(std::isfinite(L::phi(kInf))) << L::name;
  });
}

TEST(Limiters, PublishedValues) {
  EXPECT_DOUBLE_EQ(Minmod::phi(0.3), 0.3);
  EXPECT_DOUBLE_EQ(Superbee::phi(0.5), 1.0);
  EXPECT_DOUBLE_EQ(Superbee::phi(1.5), 1.5);
  EXPECT_DOUBLE_EQ(VanLeer::phi(3.0), 1.5);
  EXPECT_DOUBLE_EQ(Mc::phi(0.2), 0.4);
  EXPECT_DOUBLE_EQ(Mc::phi(2.0), 1.5);
  EXPECT_DOUBLE_EQ(Mc::phi(5.0), 2.0);
}

TEST(Limiters, SlopeFormsAreTheClassicalSlopes) {
  const double dm = 1.0, dp = 3.0;
  EXPECT_DOUBLE_EQ(limited_slope<NoLimiter>(dm, dp), 2.0);
  EXPECT_DOUBLE_EQ(limited_slope<Minmod>(dm, dp), 1.0);
  // superbee: max(minmod(dp, 2 dm), minmod(2 dp, dm)) = max(2, 1).
  EXPECT_DOUBLE_EQ(limited_slope<Superbee>(dm, dp), 2.0);
  // van Leer: harmonic mean 2 dm dp / (dm + dp).
  EXPECT_DOUBLE_EQ(limited_slope<VanLeer>(dm, dp), 1.5);
  // MC: minmod((dm + dp) / 2, 2 dm, 2 dp).
  EXPECT_DOUBLE_EQ(limited_slope<Mc>(dm, dp), 2.0);
  for_each_tvd([&]<class L>() {
    EXPECT_EQ(limited_slope<L>(-1.0, 2.0), 0.0) << L::name;
    EXPECT_EQ(limited_slope<L>(1.0, 0.0), 0.0) << L::name;
    // Symmetric in the two jumps.
    EXPECT_DOUBLE_EQ(limited_slope<L>(dp, dm), limited_slope<L>(dm, dp)) << L::name;
  });
}

TEST(Limiters, SlopeFormsEqualPhiTimesTheJump) {
  // limited_slope is written without the ratio r; it must still be phi(r) d_plus, the one
  // limiter definition the WAF flux limiter uses too, to round-off (a few ulps of the slope).
  const double jumps[] = {-7.5, -1.0, -0.3, -1e-9, 1e-9, 0.25, 1.0, 1.5, 2.0, 3.0, 40.0};
  for_each_tvd([&]<class L>() {
    for (double dm : jumps)
      for (double dp : jumps) {
        const double expect = dm * dp > 0 ? L::phi(dm / dp) * dp : 0.0;
        EXPECT_NEAR(limited_slope<L>(dm, dp), expect, 4 * 2.2e-16 * std::abs(expect))
            << L::name << " dm " << dm << " dp " << dp;
      }
  });
}

TEST(Limiters, WafLimiterSpansUpwindToLaxWendroff) {
  for (double c : {-0.9, -0.3, 0.0, 0.4, 1.0}) {
    EXPECT_DOUBLE_EQ(waf_limiter<NoLimiter>(0.7, c), std::abs(c));
    for_each_tvd([&]<class L>() {
      EXPECT_DOUBLE_EQ(waf_limiter<L>(-1.0, c), 1.0) << L::name;
      EXPECT_DOUBLE_EQ(waf_limiter<L>(1.0, c), std::abs(c)) << L::name;
    });
  }
  // Toro's superbee WAF function for r >= 2: 2|c| - 1.
  EXPECT_DOUBLE_EQ(waf_limiter<Superbee>(3.0, 0.8), 2 * 0.8 - 1);
}

TEST(Limiters, JumpRatioHandlesZeroJumps) {
  EXPECT_DOUBLE_EQ(jump_ratio(1.0, 4.0), 0.25);
  EXPECT_EQ(jump_ratio(0.0, 0.0), 1.0);
  EXPECT_EQ(jump_ratio(2.0, 0.0), kInf);
  EXPECT_EQ(jump_ratio(-2.0, 0.0), -kInf);
}

TEST(Limiters, NamesDispatch) {
  EXPECT_EQ(with_limiter("mc", []<class L>() { return L::phi(5.0); }), 2.0);
  EXPECT_THROW(with_limiter("koren", []<class L>() { return 0; }), Error);
}

}  // namespace
}  // namespace hydro::reconstruction
