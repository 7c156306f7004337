// Cell updates per second of the grid schemes (Google Benchmark). One update is one cell
// advanced by one full time step (in 2D: all four sweeps of the Strang sequence).
#include <benchmark/benchmark.h>

#include "solver/grid/grid.hpp"

namespace {

hydro::RunConfig sod(std::string method, int dimension, int resolution) {
  hydro::RunConfig c;
  c.scene.dimension = dimension;
  c.scene.gamma = 1.4;
  c.scene.t_end = 0.2;
  for (auto& axis : c.scene.boundary)
    axis = {hydro::Boundary::transmissive, hydro::Boundary::transmissive};
  hydro::RiemannIC ic;
  ic.left = {1.0, {0, 0, 0}, 1.0};
  ic.right = {0.125, {0, 0, 0}, 0.1};
  ic.circular = dimension > 1;
  c.scene.initial = ic;
  c.choice.method = method;
  c.choice.riemann = "hllc";
  c.choice.limiter = "vanleer";
  c.choice.resolution = resolution;
  c.choice.cfl = 0.8;
  return c;
}

/// A whole run (set-up, time loop, snapshot), as the seed's C code was timed.
void run_rate(benchmark::State& state, std::string method, int dimension) {
  const hydro::RunConfig c = sod(method, dimension, static_cast<int>(state.range(0)));
  long long updates = 0;
  for (auto _ : state) {
    const hydro::RunResult r = hydro::grid::Family::run(c);
    benchmark::DoNotOptimize(r.final.densities.data());
    updates += r.element_steps;
  }
  state.counters["cell_updates_per_s"] =
      benchmark::Counter(static_cast<double>(updates), benchmark::Counter::kIsRate);
}

void BM_MusclHllc1D(benchmark::State& s) {
  run_rate(s, "grid-muscl", 1);
}
void BM_MusclHllc2D(benchmark::State& s) {
  run_rate(s, "grid-muscl", 2);
}
void BM_GodunovHllc1D(benchmark::State& s) {
  run_rate(s, "grid-godunov", 1);
}
void BM_WafHllc1D(benchmark::State& s) {
  run_rate(s, "grid-waf", 1);
}

BENCHMARK(BM_MusclHllc1D)->Arg(800)->Arg(3200)->Arg(12800)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MusclHllc2D)->Arg(100)->Arg(200)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GodunovHllc1D)->Arg(800)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WafHllc1D)->Arg(800)->Unit(benchmark::kMillisecond);

}  // namespace
