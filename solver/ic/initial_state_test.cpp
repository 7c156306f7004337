#include "solver/ic/initial_state.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "solver/error.hpp"

namespace hydro::ic {
namespace {

Scene riemann_scene(int dim) {
  Scene s;
  s.dimension = dim;
  RiemannIC r;
  r.left = {1.0, {0, 0, 0}, 1.0};
  r.right = {0.125, {0, 0, 0}, 0.1};
  s.initial = r;
  return s;
}

TEST(InitialState, PlanarRiemannProblemSplitsAtX0AlongItsAxis) {
  Scene s = riemann_scene(2);
  EXPECT_EQ(gas_state_at(s, {0.49, 0.9, 0}).rho, 1.0);
  EXPECT_EQ(gas_state_at(s, {0.51, 0.1, 0}).rho, 0.125);
  std::get<RiemannIC>(s.initial).axis = 1;
  EXPECT_EQ(gas_state_at(s, {0.9, 0.49, 0}).rho, 1.0);
  EXPECT_EQ(gas_state_at(s, {0.1, 0.51, 0}).rho, 0.125);
}

TEST(InitialState, PiecewiseSlabsTakeTheirStateAndBadSlabsAreErrors) {
  Scene s;
  s.dimension = 2;
  PiecewiseIC w;
  w.axis = 1;
  w.interfaces = {0.1, 0.9};
  w.states = {{1, {0, 0, 0}, 1000}, {1, {0, 0, 0}, 0.01}, {1, {0, 0, 0}, 100}};
  s.initial = w;
  validate(s);
  EXPECT_EQ(gas_state_at(s, {0.5, 0.05, 0}).p, 1000);
  EXPECT_EQ(gas_state_at(s, {0.5, 0.1, 0}).p, 0.01);  // an interface belongs to the high side
  EXPECT_EQ(gas_state_at(s, {0.0, 0.5, 0}).p, 0.01);
  EXPECT_EQ(gas_state_at(s, {0.5, 0.95, 0}).p, 100);
  auto& ic = std::get<PiecewiseIC>(s.initial);
  ic.states.pop_back();
  EXPECT_THROW(validate(s), Error);
  ic.states.push_back({1, {0, 0, 0}, 100});
  ic.interfaces = {0.9, 0.1};
  EXPECT_THROW(validate(s), Error);
  ic.interfaces = {0.1, 1.5};
  EXPECT_THROW(validate(s), Error);
  ic.interfaces = {0.1, 0.9};
  ic.states[1].rho = 0;
  EXPECT_THROW(validate(s), Error);
}

TEST(InitialState, CircularRiemannProblemIsCentredOnTheBox) {
  Scene s = riemann_scene(2);
  s.box = {2.0, 2.0, 1.0};
  auto& r = std::get<RiemannIC>(s.initial);
  r.circular = true;
  r.radius = 0.5;
  EXPECT_EQ(gas_state_at(s, {1.3, 1.3, 0}).rho, 1.0);    // distance 0.42
  EXPECT_EQ(gas_state_at(s, {1.4, 1.4, 0}).rho, 0.125);  // distance 0.57
}

TEST(InitialState, AdvectionProfilesArePeriodicAndTranslate) {
  AdvectionIC a;
  a.profile = AdvectionIC::Profile::gaussian;
  a.width = 0.05;
  a.velocity = 0.7;
  EXPECT_DOUBLE_EQ(a.value_at(0.5, 1.0), 1.0);
  // After t the profile has moved by a t (mod L).
  EXPECT_NEAR(a.value_at(0.5 + 0.7 * 3.0 - 2.0, 1.0, 3.0), 1.0, 1e-12);
  a.profile = AdvectionIC::Profile::sine;
  EXPECT_NEAR(a.value_at(0.75, 1.0), 1.0, 1e-15);  // sin(pi/2) after the shift
  EXPECT_NEAR(a.value_at(0.25, 1.0), 0.0, 1e-15);
  a.profile = AdvectionIC::Profile::square;
  a.base = 0.5;
  a.width = 0.1;
  EXPECT_EQ(a.value_at(0.55, 1.0), 1.5);
  EXPECT_EQ(a.value_at(0.65, 1.0), 0.5);
}

TEST(InitialState, NegativePressureOrDensityNamesTheKey) {
  Scene s = riemann_scene(1);
  std::get<RiemannIC>(s.initial).right.p = -0.1;
  try {
    validate(s);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("initial.right.p"), std::string::npos) << e.what();
  }
  s = riemann_scene(1);
  std::get<RiemannIC>(s.initial).left.rho = 0;
  EXPECT_THROW(validate(s), Error);
  s.initial = UniformIC{{1.0, {0, 0, 0}, -1.0}};
  try {
    validate(s);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("initial.p"), std::string::npos) << e.what();
  }
}

/// The thermal energy above the background summed over the cell centres of an n^dim grid.
double deposited_energy(const Scene& s, int n) {
  const auto& b = std::get<SedovIC>(s.initial);
  const double dx = s.box[0] / n;
  double sum = 0;
  const int ny = s.dimension > 1 ? n : 1;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < n; ++i) {
      const GasState g = gas_state_at(s, {(i + 0.5) * dx, (j + 0.5) * dx, 0}, dx);
      sum += (g.p - b.p0) / (s.gamma - 1);
    }
  return sum * std::pow(dx, s.dimension);
}

// The midpoint rule on a Gaussian of width sigma has a relative error of 2 exp(-2 pi^2
// sigma^2 / dx^2) per axis (Poisson summation): 4e-17 at sigma = 1.5 dx, so only round-off
// remains.
TEST(InitialState, SedovDepositsItsEnergyExactlyOnTheCellCentres) {
  Scene s;
  s.dimension = 2;
  s.gamma = 1.4;
  SedovIC b;
  b.energy = 0.7;
  b.radius = 1.5 / 64;
  b.centre = {0.5, 0.5, 0};
  s.initial = b;
  EXPECT_NEAR(deposited_energy(s, 64), 0.7, 1e-12);
  // 1D: the blast holds 2E (E per side, Kamm & Timmes); in the corner with a wall through the
  // centre, the box holds the one side, E.
  s.dimension = 1;
  std::get<SedovIC>(s.initial).centre = {0, 0, 0};
  EXPECT_NEAR(deposited_energy(s, 64), 0.7, 1e-12);
  // Sized in cells, the deposition is as exact at every resolution.
  std::get<SedovIC>(s.initial).radius_cells = 1.5;
  EXPECT_NEAR(deposited_energy(s, 32), 0.7, 1e-12);
  EXPECT_NEAR(deposited_energy(s, 200), 0.7, 1e-12);
  EXPECT_THROW(gas_state_at(s, {0, 0, 0}), Error);  // no spacing given
}

TEST(InitialState, NohStreamsAtU0TowardsTheCentre) {
  Scene s;
  s.dimension = 2;
  NohIC n;
  n.u0 = 2;
  s.initial = n;
  const GasState g = gas_state_at(s, {0.3, 0.4, 0});
  EXPECT_NEAR(g.v[0], -2 * 0.6, 1e-15);
  EXPECT_NEAR(g.v[1], -2 * 0.8, 1e-15);
  EXPECT_EQ(gas_state_at(s, {0, 0, 0}).v[0], 0.0);
}

// Centrifugal balance dp/dr = rho v_phi^2 / r (Gresho & Chan 1990); a central difference of
// step h is exact to h^2 max|p'''| / 6 ~ 1e-9 here.
TEST(InitialState, GreshoPressureBalancesTheRotation) {
  Scene s;
  s.dimension = 2;
  s.initial = GreshoIC{};
  const double h = 1e-5;
  for (double r : {0.1, 0.3, 0.5}) {
    const double dp =
        (gas_state_at(s, {0.5 + r + h, 0.5, 0}).p - gas_state_at(s, {0.5 + r - h, 0.5, 0}).p) /
        (2 * h);
    const GasState g = gas_state_at(s, {0.5 + r, 0.5, 0});
    EXPECT_NEAR(dp, g.rho * g.v[1] * g.v[1] / r, 1e-6) << "r = " << r;
    EXPECT_EQ(g.v[0], 0.0);
  }
}

// The linear wave's perturbations: p' = c^2 rho' and v = c rho' / rho0 (Landau & Lifshitz 64).
TEST(InitialState, SoundWavePerturbationsAreThoseOfATravellingWave) {
  Scene s;
  s.dimension = 2;
  s.gamma = 1.4;
  SoundWaveIC w;
  w.axis = 1;
  w.rho0 = 2;
  w.p0 = 3;
  w.amplitude = 1e-3;
  s.initial = w;
  const double c2 = 1.4 * 3 / 2;
  const GasState g = gas_state_at(s, {0.1, 0.2, 0});
  EXPECT_NEAR(g.p - 3, c2 * (g.rho - 2), 1e-14);
  EXPECT_NEAR(g.v[1], std::sqrt(c2) * (g.rho - 2) / 2, 1e-14);
  EXPECT_EQ(g.v[0], 0.0);
}

TEST(InitialState, KelvinHelmholtzLayersAreContinuousWithTheirBandValuesFarAway) {
  Scene s;
  s.dimension = 2;
  s.initial = KelvinHelmholtzIC{};
  for (double y : {0.25, 0.5, 0.75}) {
    const GasState lo = gas_state_at(s, {0.1, y - 1e-12, 0});
    const GasState hi = gas_state_at(s, {0.1, y + 1e-12, 0});
    EXPECT_NEAR(lo.rho, hi.rho, 1e-9) << y;
    EXPECT_NEAR(lo.v[0], hi.v[0], 1e-9) << y;
  }
  // 10 layer widths from the interfaces, exp(-10) of the half jump remains (eq. 1).
  EXPECT_NEAR(gas_state_at(s, {0.1, 0.5, 0}).rho, 2.0 - 0.5 * std::exp(-10.0), 1e-15);
  EXPECT_NEAR(gas_state_at(s, {0.1, 0.0, 0}).v[0], 0.5 - 0.5 * std::exp(-10.0), 1e-15);
  EXPECT_NEAR(gas_state_at(s, {0.125, 0.3, 0}).v[1], 0.01, 1e-15);
}

TEST(InitialState, NewScenesRejectBadParameters) {
  Scene s;
  s.dimension = 1;
  s.initial = GreshoIC{};
  EXPECT_THROW(validate(s), Error);
  s.initial = KelvinHelmholtzIC{};
  EXPECT_THROW(validate(s), Error);
  SedovIC b;
  b.radius = 0;
  s.initial = b;
  EXPECT_THROW(validate(s), Error);
  NohIC n;
  n.u0 = -1;
  s.initial = n;
  EXPECT_THROW(validate(s), Error);
  SoundWaveIC w;
  w.axis = 1;
  s.initial = w;
  EXPECT_THROW(validate(s), Error);
}

}  // namespace
}  // namespace hydro::ic
