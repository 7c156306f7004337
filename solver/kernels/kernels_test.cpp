// Every kernel of Dehnen & Aly 2012 Table 1 in dimensions 1, 2, 3 (seed section 5): constants,
// normalisation, Gamma, derivatives (eqs. 31, 33, 34), shape and the lattice density sum.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <utility>

#include "solver/kernels/by_name.hpp"
#include "solver/kernels/kernel_checks.hpp"
#include "solver/kernels/kernels.hpp"
#include "solver/kernels/registry.hpp"
#include "solver/kernels/test_types.hpp"

namespace hydro::kernels {
namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();

struct PairName {
  template <class K>
  static std::string GetName(int) {
    std::string name(K::name);
    std::replace(name.begin(), name.end(), '-', '_');
    return name + "_" + std::to_string(K::dimension) + "D";
  }
};

template <class K>
class KernelTest : public ::testing::Test {};
TYPED_TEST_SUITE(KernelTest, EveryKernel, PairName);

/// Gamma = H/h as printed in Table 1 of the seed (6 decimals), dimensions 1, 2, 3.
const std::map<std::string_view, std::array<double, 3>> table_1_gamma{
    {"cubic-spline", {1.732051, 1.778002, 1.825742}},
    {"quartic-spline", {1.936492, 1.977173, 2.018932}},
    {"quintic-spline", {2.121321, 2.158131, 2.195775}},
    {"wendland-c2", {1.620185, 1.897367, 1.936492}},
    {"wendland-c4", {1.936492, 2.171239, 2.207940}},
    {"wendland-c6", {2.207940, 2.415230, 2.449490}},
};

/// Table 1 entries that differ from sqrt(nu / (4 <q^2>)), the exact value of Dehnen & Aly's
/// own definition h = 2 sigma, by more than half a unit of their last digit (exact values in
/// parentheses): quintic 1D 2.121321 (2.1213203), quintic 2D 2.158131 (2.1581298), Wendland C4
/// 2D 2.171239 (2.1712406), Wendland C6 2D 2.415230 (2.4152295).
bool table_misprint(std::string_view kernel, int dim) {
  return (kernel == "quintic-spline" && dim <= 2) ||
         (dim == 2 && (kernel == "wendland-c4" || kernel == "wendland-c6"));
}

TEST(KernelConstants, GammaMatchesTable1WithinItsRounding) {
  ASSERT_EQ(table_1_gamma.size(), 6u);
  for (const auto& [kernel, printed_by_dim] : table_1_gamma)
    for (int dim = 1; dim <= 3; ++dim) {
      const double gamma = gamma_of(kernel, dim);
      const double printed = printed_by_dim[static_cast<std::size_t>(dim - 1)];
      const double half_unit = 5e-7;  // half a unit in the 6th decimal
      if (table_misprint(kernel, dim)) {
        // The misprint is asserted, so a change to either side shows up here.
        EXPECT_GT(std::abs(gamma - printed), half_unit) << kernel << " " << dim << "D";
        EXPECT_LT(std::abs(gamma - printed), 4 * half_unit) << kernel << " " << dim << "D";
      } else {
        EXPECT_LE(std::abs(gamma - printed), half_unit) << kernel << " " << dim << "D";
      }
    }
}

TEST(KernelConstants, CompileTimeRootAgreesWithStdSqrt) {
  // Gamma = sqrt(p/q) is computed by Newton's method at compile time; within 1 ulp of std::sqrt.
  const std::array<std::pair<double, double>, 8> ratios{
      {{3, 1}, {98, 31}, {38150, 9759}, {12906, 2771}, {21, 8}, {33, 7}, {6, 1}, {1, 7}}};
  for (const auto& [p, q] : ratios) {
    const double exact = std::sqrt(p / q);
    EXPECT_NEAR(detail::sqrt_ratio(p, q), exact, eps * exact) << p << "/" << q;
  }
  static_assert(detail::sqrt_ratio(4, 1) == 2.0);
}

TYPED_TEST(KernelTest, NormalisedToOne) {
  using K = TypeParam;
  for (double h : {0.3, 1.0, 2.5})
    EXPECT_LT(std::abs(normalisation_integral(K::name, K::dimension, h) - 1), 1e-10) << "h=" << h;
}

TYPED_TEST(KernelTest, GammaFollowsFromTheSecondMoment) {
  using K = TypeParam;
  EXPECT_LT(std::abs(gamma_by_quadrature(K::name, K::dimension) - K::Gamma) / K::Gamma, 1e-8);
}

TYPED_TEST(KernelTest, DerivativesMatchCentralDifferences) {
  using K = TypeParam;
  const DerivativeErrors e = derivative_errors(K::name, K::dimension);
  const double tolerance = derivative_tolerance();
  EXPECT_LT(e.dW_dr, tolerance);
  EXPECT_LT(e.dW_dh, tolerance);
  EXPECT_LT(e.grad_W, tolerance);
  // The identity of eq. 34 is exact algebra: only round-off of a few operations remains.
  EXPECT_LT(e.dW_dh_identity, 1e3 * eps);
}

TYPED_TEST(KernelTest, GradientPointsFromJToIAndVanishesAtZero) {
  using K = TypeParam;
  constexpr int nu = K::dimension;
  EXPECT_EQ(grad_W<K>(Vec<nu>::Zero(), 1.0).norm(), 0.0);
  // dx = x_i - x_j along +x: W decreases with r, so the gradient points along -dx (eq. 33).
  const Vec<nu> dx = 0.3 * K::Gamma * Vec<nu>::Unit(0);
  const Vec<nu> g = grad_W<K>(dx, 1.0);
  EXPECT_LT(g[0], 0.0);
  EXPECT_DOUBLE_EQ(g[0], dW_dr<K>(dx.norm(), 1.0));
}

TYPED_TEST(KernelTest, PositiveNonIncreasingAndZeroOutside) {
  using K = TypeParam;
  constexpr int n = 20000;
  double previous = K::w(0);
  EXPECT_GT(previous, 0.0);
  for (int i = 1; i <= n; ++i) {
    const double q = static_cast<double>(i) / n;
    const double w = K::w(q);
    EXPECT_GE(w, 0.0) << "q=" << q;
    EXPECT_LE(w, previous + 4 * eps * K::w(0)) << "q=" << q;
    EXPECT_LE(K::dw_dq(q), 8 * eps) << "q=" << q;
    previous = w;
  }
  for (double q : {1.0, 1.0 + 1e-12, 1.5, 10.0}) {
    EXPECT_EQ(K::w(q), 0.0) << "q=" << q;
    EXPECT_EQ(K::dw_dq(q), 0.0) << "q=" << q;
  }
  // r = q H with q just above 1 (q = 1 exactly is r / H up to one rounding of r and H).
  for (double q : {1.0 + 1e-12, 1.5, 10.0}) {
    EXPECT_EQ(W<K>(q * K::Gamma * 0.7, 0.7), 0.0) << "q=" << q;
    EXPECT_EQ(dW_dr<K>(q * K::Gamma * 0.7, 0.7), 0.0) << "q=" << q;
    EXPECT_EQ(dW_dh<K>(q * K::Gamma * 0.7, 0.7), 0.0) << "q=" << q;
  }
  EXPECT_NEAR(K::dw_dq(0), 0.0, 8 * eps);  // the flat centre Table 1's kernels share
}

TYPED_TEST(KernelTest, ValueAndSlopeContinuousAtKnotsAndSupport) {
  using K = TypeParam;
  // Bounds of |w'| and |w''| by sampling (w'' from differences of the exact w').
  double max_w1 = 0, max_w2 = 0;
  constexpr int n = 20000;
  for (int i = 0; i <= n; ++i) {
    const double q = static_cast<double>(i) / n, s = 1e-6;
    max_w1 = std::max(max_w1, std::abs(K::dw_dq(q)));
    max_w2 = std::max(max_w2, std::abs(K::dw_dq(q + s) - K::dw_dq(q - s)) / (2 * s));
  }
  std::vector<double> points(K::knots.begin(), K::knots.end());
  points.push_back(1.0);
  const double d = 1e-8;
  for (double a : points) {
    // A continuous w changes by at most 2 d max|w'| across [a - d, a + d]; w' by 2 d max|w''|.
    EXPECT_LE(std::abs(K::w(a + d) - K::w(a - d)), 2 * d * max_w1 * 1.01 + 4 * eps) << a;
    EXPECT_LE(std::abs(K::dw_dq(a + d) - K::dw_dq(a - d)), 2 * d * max_w2 * 1.5 + 1e-12) << a;
  }
}

TYPED_TEST(KernelTest, ContinuousToTheStatedOrderAtTheSupport) {
  using K = TypeParam;
  // w = 0 beyond q = 1, so w in C^m at q = 1 means w(1 - d) = O(d^(m+1)), w'(1 - d) = O(d^m):
  // shrinking d tenfold shrinks w at least 10^(m+1) times (to O(d) relative corrections).
  constexpr int m = K::smoothness;
  const double q1 = 1 - 1e-4, q2 = 1 - 1e-5;
  const double d1 = 1 - q1, d2 = 1 - q2;  // exact: Sterbenz
  EXPECT_LE(K::w(q2) / K::w(q1), std::pow(d2 / d1, m + 1) * 1.01);
  EXPECT_LE(K::dw_dq(q2) / K::dw_dq(q1), std::pow(d2 / d1, m) * 1.01);
  EXPECT_GT(K::w(q2), 0.0);
}

TYPED_TEST(KernelTest, LatticeDensitySumConvergesWithEta) {
  using K = TypeParam;
  const std::array<double, 6> etas{1.0, 1.2, 1.5, 2.0, 2.5, 3.0};
  std::array<double, 6> errors{};
  for (std::size_t i = 0; i < etas.size(); ++i) {
    errors[i] = std::abs(lattice_density_error(K::name, K::dimension, etas[i]));
    ASSERT_TRUE(std::isfinite(errors[i]));
    if constexpr (K::dimension == 1) {
      // The lattice sum is the trapezoid rule: |error| <= spacing^2 / 8 TV(W'), ~ 1/eta^2.
      EXPECT_LE(errors[i], lattice_error_bound_1d(K::name, etas[i])) << "eta=" << etas[i];
    }
  }
  EXPECT_LT(errors.back(), errors.front());
}

TEST(KernelChecks, AllPairsInRegistryOrder) {
  const std::vector<KernelCheck> rows = check_all_kernels();
  ASSERT_EQ(rows.size(), 3 * kernel_names().size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i].kernel, kernel_names()[i / 3]);
    EXPECT_EQ(rows[i].dimension, static_cast<int>(i % 3) + 1);
  }
  for (const KernelCheck& row : rows) {
    EXPECT_LT(row.norm_error, 1e-10) << row.kernel << row.dimension;
    EXPECT_LT(row.gamma_error, 1e-8) << row.kernel << row.dimension;
    EXPECT_LT(row.derivative_error, derivative_tolerance()) << row.kernel << row.dimension;
  }
}

}  // namespace
}  // namespace hydro::kernels
