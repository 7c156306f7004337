// Cost of the meshless schemes (Hopkins 2015) on the particle driver:
// - face interactions per second of the gradient loop and of the flux loop (hllc, MFM), 1D,
//   2D, 3D, on a periodic lattice with a sound wave on it (so the Riemann problems are not
//   trivial): items_per_second = ordered pairs (i, j) per second (the flux loop solves each
//   face's Riemann problem once for both particles: faces per second are half of it);
// - 1D Sod (the periodic [0, 2) tube of the tests, 800 particles per unit length, t_end 0.2,
//   cfl 0.3 for all), SPH, MFM and MFV in the same process: us of CPU per particle-step, steps
//   and the ratios to SPH per particle-step and in time to t_end (CPU time: on a shared machine
//   wall time also counts the other processes).
#include <benchmark/benchmark.h>

#include <cmath>
#include <ctime>
#include <numbers>

#include "solver/ic/ic.hpp"
#include "solver/kernels/kernels.hpp"
#include "solver/meshless/meshless.hpp"
#include "solver/meshless/simulation.hpp"
#include "solver/particles/test_scenes.hpp"
#include "solver/sph/sph.hpp"

namespace {

using namespace hydro;

RunConfig lattice(int dim, int resolution) {
  return particles::test_scenes::periodic(dim, 1, resolution, "mfm", "cubic-spline", 0.3);
}

/// A started simulation of a small-amplitude sound wave on a lattice.
template <kernels::Kernel K>
meshless::Simulation<K> wave(int resolution) {
  const RunConfig c = lattice(K::dimension, resolution);
  Snapshot ic = ic::from_scene(c.scene, resolution);
  for (std::size_t i = 0; i < ic.size(); ++i)
    ic.velocities[i][0] = 1e-2 * std::sin(2 * std::numbers::pi * ic.coordinates[i][0]);
  meshless::Simulation<K> sim(c, ic);
  sim.start();
  return sim;
}

/// Resolution per dimension giving ~ 20 000 particles.
constexpr int resolution_of(int dim) {
  return dim == 1 ? 20000 : dim == 2 ? 141 : 27;
}

template <int Dim>
void BM_MeshlessGradientLoop(benchmark::State& state) {
  using K = kernels::CubicSpline<Dim>;
  auto sim = wave<K>(resolution_of(Dim));
  auto p = sim.particles();
  const auto& driver = sim.driver();
  const long long pairs = driver.density_pairs() / 2;  // start() ran two density passes
  for (auto _ : state) {
    driver.gradient(sim.scheme(), p);
    benchmark::DoNotOptimize(p.fields.grad.data());
  }
  state.SetItemsProcessed(state.iterations() * pairs);
  state.counters["particles"] = static_cast<double>(p.size());
}

template <int Dim>
void BM_MeshlessFluxLoop(benchmark::State& state) {
  using K = kernels::CubicSpline<Dim>;
  auto sim = wave<K>(resolution_of(Dim));
  auto p = sim.particles();
  auto driver = sim.driver();
  auto scheme = sim.scheme();
  scheme.half_dt = 0.5 * sim.time_step();
  long long pairs = 0;
  for (auto _ : state) {
    const long long before = driver.force_pairs();
    driver.force(scheme, p);
    pairs += driver.force_pairs() - before;
    benchmark::DoNotOptimize(p.fields.momentum_dot.data());
  }
  state.SetItemsProcessed(pairs);
  state.counters["particles"] = static_cast<double>(p.size());
}

BENCHMARK(BM_MeshlessGradientLoop<1>)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MeshlessGradientLoop<2>)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MeshlessGradientLoop<3>)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MeshlessFluxLoop<1>)->Unit(benchmark::kMillisecond)->MinTime(2);
BENCHMARK(BM_MeshlessFluxLoop<2>)->Unit(benchmark::kMillisecond)->MinTime(2);
BENCHMARK(BM_MeshlessFluxLoop<3>)->Unit(benchmark::kMillisecond)->MinTime(2);

RunConfig sod(std::string method) {
  return particles::test_scenes::sod(800, method, "cubic-spline", 0.3);
}

struct Timed {
  double seconds = 0;
  RunResult result;
};

Timed timed(std::string method) {
  const RunConfig c = sod(method);
  const std::clock_t t0 = std::clock();  // CPU time of the process (the runs use one thread)
  Timed out;
  out.result = method == "sph" ? sph::Family::run(c) : meshless::Family::run(c);
  out.seconds = static_cast<double>(std::clock() - t0) / CLOCKS_PER_SEC;
  return out;
}

/// MFM and MFV against SPH on the same 1D Sod run, all three timed in each iteration.
void BM_Sod1DAgainstSph(benchmark::State& state) {
  double sph_s = 0, mfm_s = 0, mfv_s = 0;
  long long sph_ps = 0, mfm_ps = 0, mfv_ps = 0;
  long sph_steps = 0, mfm_steps = 0, mfv_steps = 0;
  for (auto _ : state) {
    const Timed s = timed("sph"), m = timed("mfm"), v = timed("mfv");
    if (s.result.status != Status::ok || m.result.status != Status::ok ||
        v.result.status != Status::ok) {
      state.SkipWithError("a Sod run did not end ok");
      return;
    }
    sph_s += s.seconds, mfm_s += m.seconds, mfv_s += v.seconds;
    sph_ps += s.result.element_steps, mfm_ps += m.result.element_steps;
    mfv_ps += v.result.element_steps;
    sph_steps = s.result.steps, mfm_steps = m.result.steps, mfv_steps = v.result.steps;
  }
  const auto us = [](double s, long long ps) { return 1e6 * s / static_cast<double>(ps); };
  state.counters["sph_us_per_particle_step"] = us(sph_s, sph_ps);
  state.counters["mfm_us_per_particle_step"] = us(mfm_s, mfm_ps);
  state.counters["mfv_us_per_particle_step"] = us(mfv_s, mfv_ps);
  state.counters["sph_steps"] = static_cast<double>(sph_steps);
  state.counters["mfm_steps"] = static_cast<double>(mfm_steps);
  state.counters["mfv_steps"] = static_cast<double>(mfv_steps);
  state.counters["mfm_over_sph_per_particle_step"] = us(mfm_s, mfm_ps) / us(sph_s, sph_ps);
  state.counters["mfm_over_sph_time_to_t_end"] = mfm_s / sph_s;
  state.counters["mfv_over_sph_per_particle_step"] = us(mfv_s, mfv_ps) / us(sph_s, sph_ps);
  state.counters["mfv_over_sph_time_to_t_end"] = mfv_s / sph_s;
}

BENCHMARK(BM_Sod1DAgainstSph)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
