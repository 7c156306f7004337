// Cost of the meshless face closure (MeshlessOptions::face_closure = laplacian): one MFM step
// per iteration with the closure off (eq. 18 areas, argument 0) and on (argument 1), in the
// same process; CPU time per particle-step and the closure's sweeps over the pair lists per
// step (one to assemble, one per conjugate-gradient iteration, one per true residual).
// - 1D: the linear sound wave of soundwave-1d-meshless (amplitude 1e-6, eta 1.155, cfl 0.4,
//   no limiters) on 512 particles, where the wave moves lambda every step;
// - 2D: a uniform gas on 64^2 random particles with a shear flow v_x = 0.1 sin(2 pi y), Wendland
//   C4 (eq. 18 on random particles with the cubic spline is unstable in its first step).
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <string>

#include "solver/ic/ic.hpp"
#include "solver/kernels/kernels.hpp"
#include "solver/meshless/simulation.hpp"
#include "solver/particles/test_scenes.hpp"

namespace {

using namespace hydro;

FaceClosure closure_of(const benchmark::State& state) {
  return state.range(0) == 0 ? FaceClosure::none : FaceClosure::laplacian;
}

/// Steps `sim` once per iteration; counters per particle-step and closure sweeps per step.
template <class Sim>
void step_loop(benchmark::State& state, Sim& sim) {
  sim.start();
  double t = 0;
  long steps = 0;
  const long long sweeps = sim.driver().between_passes_work();
  for (auto _ : state) {
    const double dt = sim.time_step();
    sim.step(t, dt);
    t += dt;
    ++steps;
  }
  state.SetItemsProcessed(steps * static_cast<long long>(sim.size()));
  state.counters["closure_sweeps_per_step"] =
      static_cast<double>(sim.driver().between_passes_work() - sweeps) / static_cast<double>(steps);
}

void BM_FaceClosureSoundWave1D(benchmark::State& state) {
  using K = kernels::CubicSpline<1>;
  constexpr int n = 512;
  RunConfig c = particles::test_scenes::periodic(1, 1, n, "mfm", "cubic-spline", 0.4);
  c.choice.eta = 1.155;
  c.choice.limiter = "none";
  family_options<MeshlessOptions>(c.choice).pairwise_limiter = false;
  family_options<MeshlessOptions>(c.choice).face_closure = closure_of(state);
  Snapshot ic = ic::from_scene(c.scene, n);
  const double amplitude = 1e-6, cs = std::sqrt(c.scene.gamma);
  for (std::size_t i = 0; i < ic.size(); ++i) {
    const double s = amplitude * std::sin(2 * std::numbers::pi * ic.coordinates[i][0]);
    ic.masses[i] *= 1 + s;
    ic.pressures[i] = 1 + c.scene.gamma * s;
    ic.velocities[i][0] = cs * s;
  }
  meshless::Simulation<K> sim(c, ic);
  step_loop(state, sim);
}

void BM_FaceClosureRandomShear2D(benchmark::State& state) {
  using K = kernels::WendlandC4<2>;
  constexpr int n = 64;
  RunConfig c = particles::test_scenes::periodic(2, 1, n, "mfm", "wendland-c4", 0.8);
  c.scene.arrangement = Arrangement::random;
  family_options<MeshlessOptions>(c.choice).face_closure = closure_of(state);
  Snapshot ic = ic::from_scene(c.scene, n);
  for (std::size_t i = 0; i < ic.size(); ++i)
    ic.velocities[i][0] = 0.1 * std::sin(2 * std::numbers::pi * ic.coordinates[i][1]);
  meshless::Simulation<K> sim(c, ic);
  step_loop(state, sim);
}

BENCHMARK(BM_FaceClosureSoundWave1D)
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(600);
BENCHMARK(BM_FaceClosureRandomShear2D)
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(40);

}  // namespace
