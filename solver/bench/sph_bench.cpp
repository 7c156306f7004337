// Cost of SPH on one core. The density and force passes of the particle driver on a jittered
// periodic lattice (4096 particles; 1D and 2D at the kernel's default eta, 3D at the eta of 50
// neighbours): items per second = pair interactions per second (each ordered pair of a gather
// counts once; the force pass computes each unordered pair's term once and serves both
// gathers with it, so its rate of computed pair terms is half the items rate). And a whole 1D Sod
// run (2880 particles, as PySPH's sod_shocktube): items per second = particle-steps per second, so
// us per particle-step = 1e6 / items_per_second.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "solver/kernels/by_name.hpp"
#include "solver/particles/driver.hpp"
#include "solver/particles/smoothing_length.hpp"
#include "solver/sph/scheme.hpp"
#include "solver/sph/sph.hpp"

namespace {

using namespace hydro;

/// Particles, scheme and driver after one neighbour search and one density pass.
template <class K>
struct Setup {
  static constexpr int Dim = K::dimension;
  using S = sph::Scheme<Dim>;
  S scheme{IdealGas{5.0 / 3.0}, SphOptions{}, 0.3};
  particles::Particles<Dim, sph::Fields<Dim>> p;
  particles::Driver<Dim, K, S> driver;

  static particles::DriverOptions options() {
    particles::DriverOptions o;
    o.eta = Dim == 3 ? kernels::eta_from_neighbours(3, K::Gamma, 50)
                     : kernels::default_eta(K::name, Dim);
    return o;
  }
  static particles::Domain<Dim> domain() {
    particles::Domain<Dim> d;
    d.periodic.fill(true);
    return d;
  }

  static constexpr int side = Dim == 1 ? 4096 : Dim == 2 ? 64 : 16;
  static std::size_t count() { return static_cast<std::size_t>(std::pow(side, Dim)); }
  static particles::Walls<Dim> walls() {
    particles::Walls<Dim> w;
    for (auto& axis : w.side) axis = {Boundary::periodic, Boundary::periodic};
    return w;
  }

  Setup() : driver(domain(), walls(), count(), options()) {
    const std::size_t n = count();
    p.resize(n);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-0.5, 0.5);
    for (std::size_t i = 0; i < n; ++i) {
      std::size_t rest = i;
      for (int d = 0; d < Dim; ++d) {
        const double k = static_cast<double>(rest % static_cast<std::size_t>(side));
        rest /= static_cast<std::size_t>(side);
        p.x[i][d] = (k + 0.5 + 0.2 * u(rng)) / side;
        p.v[i][d] = 0.1 * u(rng);
      }
      p.m[i] = 1.0 / static_cast<double>(n);
      p.id[i] = static_cast<long long>(i);
      p.fields.w[i] = p.v[i];
      p.fields.A[i] = p.fields.A_pred[i] = 1;
      p.fields.alpha[i] = 1;
    }
    driver.neighbours(p);
    driver.density(scheme, p);
  }
};

template <class K>
void density_pass(benchmark::State& state) {
  Setup<K> s;
  const long long before = s.driver.density_pairs();
  for (auto _ : state) s.driver.density(s.scheme, s.p);
  state.SetItemsProcessed(s.driver.density_pairs() - before);
  state.counters["neighbours"] = s.driver.n_neigh();
}

template <class K>
void force_pass(benchmark::State& state) {
  Setup<K> s;
  const long long before = s.driver.force_pairs();
  for (auto _ : state) s.driver.force(s.scheme, s.p);
  state.SetItemsProcessed(s.driver.force_pairs() - before);
  state.counters["neighbours"] = s.driver.n_neigh();
}

using kernels::CubicSpline;
using kernels::WendlandC4;
BENCHMARK(density_pass<CubicSpline<1>>);
BENCHMARK(density_pass<CubicSpline<2>>);
BENCHMARK(density_pass<CubicSpline<3>>);
BENCHMARK(density_pass<WendlandC4<1>>);
BENCHMARK(density_pass<WendlandC4<2>>);
BENCHMARK(density_pass<WendlandC4<3>>);
BENCHMARK(force_pass<CubicSpline<1>>);
BENCHMARK(force_pass<CubicSpline<2>>);
BENCHMARK(force_pass<CubicSpline<3>>);
BENCHMARK(force_pass<WendlandC4<1>>);
BENCHMARK(force_pass<WendlandC4<2>>);
BENCHMARK(force_pass<WendlandC4<3>>);

/// 1D Sod (Sod 1978) to t = 0.2 in the periodic box [0, 2) (diaphragm at 1, mirror interface
/// at 0): 2560 particles left, 320 right, one thread.
void sod_run(benchmark::State& state, const char* kernel) {
  RunConfig c;
  c.scene.dimension = 1;
  c.scene.gamma = 1.4;
  c.scene.t_end = 0.2;
  c.scene.box = {2, 1, 1};
  for (auto& axis : c.scene.boundary) axis = {Boundary::periodic, Boundary::periodic};
  RiemannIC r;
  r.x0 = 1;
  r.left = {1.0, {0, 0, 0}, 1.0};
  r.right = {0.125, {0, 0, 0}, 0.1};
  c.scene.initial = r;
  c.choice.method = "sph";
  c.choice.kernel = kernel;
  c.choice.resolution = 5120;
  c.choice.eta = kernels::default_eta(kernel, 1);
  c.choice.cfl = 0.3;
  long long particle_steps = 0;
  for (auto _ : state) {
    const RunResult res = sph::Family::run(c);
    if (res.status != Status::ok) state.SkipWithError(res.reason.c_str());
    particle_steps += res.element_steps;
  }
  state.SetItemsProcessed(particle_steps);
}
BENCHMARK_CAPTURE(sod_run, cubic_spline, "cubic-spline")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(sod_run, wendland_c4, "wendland-c4")->Unit(benchmark::kMillisecond);

}  // namespace
