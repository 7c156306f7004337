// Particle machinery at N = 1e3 .. 1e6 in 2D (~20 neighbours) and 3D (~50 neighbours), cubic
// spline, random uniform particles in a periodic unit box. Per-particle cost: the counter
// time_per_particle; memory: bytes_per_particle (what the benchmarked structure holds).
// Run: build/release/solver/hydro_bench --benchmark_filter=Particles
#include <benchmark/benchmark.h>

#include <random>

#include "solver/kernels/by_name.hpp"
#include "solver/kernels/kernels.hpp"
#include "solver/particles/cell_grid.hpp"
#include "solver/particles/neighbour_lists.hpp"
#include "solver/particles/particles.hpp"
#include "solver/particles/smoothing_length.hpp"

namespace {

using namespace hydro;
using namespace hydro::particles;

template <int Dim>
using Kern = kernels::CubicSpline<Dim>;

template <int Dim>
double bench_eta() {
  return kernels::eta_from_neighbours(Dim, Kern<Dim>::Gamma, Dim == 2 ? 20.0 : 50.0);
}

/// Random particles in cell order with their converged smoothing lengths.
template <int Dim>
struct Setup {
  Domain<Dim> domain;
  std::vector<Vec<Dim>> x;
  std::vector<double> h;
  double H = 0;  ///< support radius at the mean spacing
  explicit Setup(std::size_t n) {
    domain.periodic.fill(true);
    std::mt19937_64 rng(1);
    std::uniform_real_distribution<double> u(0, 1);
    x.resize(n);
    for (auto& p : x)
      for (int d = 0; d < Dim; ++d) p[d] = u(rng);
    const double spacing = std::pow(1.0 / static_cast<double>(n), 1.0 / Dim);
    H = Kern<Dim>::Gamma * bench_eta<Dim>() * spacing;
    CellGrid<Dim> grid(domain, GridOptions{});
    reorder(grid.build(x, H), x);
    grid.build(x, H);
    h.assign(n, bench_eta<Dim>() * spacing);
    solve_smoothing_lengths<Kern<Dim>>(grid, x, h, n, bench_eta<Dim>());
  }
};

void per_particle(benchmark::State& state, std::size_t n, double bytes) {
  // printed in seconds with an SI prefix, e.g. 31.2ns
  state.counters["time_per_particle"] =
      benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate |
                                                     benchmark::Counter::kInvert);
  state.counters["bytes_per_particle"] = bytes / static_cast<double>(n);
}

/// Cell build with the counting sort, the permutation of positions and h, and the rebuild.
/// range(1) = 0: particles moved a little since the last sort (a re-sort during a run);
/// 1: particles in random order (the first sort).
template <int Dim>
void Particles_CellBuildAndSort(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  Setup<Dim> s(n);
  std::mt19937_64 rng(2);
  if (state.range(1) == 1) {
    std::shuffle(s.x.begin(), s.x.end(), rng);
  } else {
    std::uniform_real_distribution<double> u(-0.3 * s.H, 0.3 * s.H);
    for (auto& p : s.x) {
      for (int d = 0; d < Dim; ++d) p[d] += u(rng);
      p = s.domain.wrap(p);
    }
  }
  CellGrid<Dim> grid(s.domain, GridOptions{});
  std::vector<Vec<Dim>> x;
  std::vector<double> h;
  auto once = [&] {
    x = s.x;  // reuses the capacity: the loop measures the grid, not page faults
    h = s.h;
    reorder(grid.build(x, s.H), x, h);
    grid.build(x, s.H);
    benchmark::DoNotOptimize(x.data());
  };
  once();  // first touch of every buffer outside the timing (1e6 runs a single iteration)
  for (auto _ : state) once();
  per_particle(state, n, static_cast<double>(grid.bytes()));
}

/// One density-like pass, walking the cells on the fly: sum_j W(r_ij, h_i).
template <int Dim>
void Particles_NeighbourWalk(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  Setup<Dim> s(n);
  CellGrid<Dim> grid(s.domain, GridOptions{});
  grid.build(s.x, s.H);
  std::vector<double> rho(n);
  std::size_t pairs = 0;
  for (auto _ : state) {
    pairs = 0;
    for (std::size_t i = 0; i < n; ++i) {
      double sum = 0;
      grid.for_each_neighbour(s.x, s.x[i], Kern<Dim>::Gamma * s.h[i],
                              [&](std::size_t, const Vec<Dim>&, double r2) {
                                sum += kernels::W<Kern<Dim>>(std::sqrt(r2), s.h[i]);
                                ++pairs;
                              });
      rho[i] = sum;
    }
    benchmark::DoNotOptimize(rho.data());
  }
  state.counters["neighbours"] = static_cast<double>(pairs) / static_cast<double>(n);
  per_particle(state, n, static_cast<double>(grid.bytes()));
}

/// Building neighbour lists (count pass + fill pass + sort per particle).
template <int Dim>
void Particles_ListBuild(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  Setup<Dim> s(n);
  CellGrid<Dim> grid(s.domain, GridOptions{});
  grid.build(s.x, s.H);
  std::vector<double> radius(n);
  for (std::size_t i = 0; i < n; ++i) radius[i] = Kern<Dim>::Gamma * s.h[i];
  std::size_t bytes = 0;
  for (auto _ : state) {
    const NeighbourLists lists = build_lists<Dim>(grid, s.x, radius);
    bytes = lists.bytes();
    benchmark::DoNotOptimize(lists.index.data());
  }
  per_particle(state, n, static_cast<double>(bytes));
}

/// The same density-like pass over prebuilt lists (distances recomputed from positions).
template <int Dim>
void Particles_ListLoop(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  Setup<Dim> s(n);
  CellGrid<Dim> grid(s.domain, GridOptions{});
  grid.build(s.x, s.H);
  std::vector<double> radius(n);
  for (std::size_t i = 0; i < n; ++i) radius[i] = Kern<Dim>::Gamma * s.h[i];
  const NeighbourLists lists = build_lists<Dim>(grid, s.x, radius);
  std::vector<double> rho(n);
  for (auto _ : state) {
    for (std::size_t i = 0; i < n; ++i) {
      double sum = 0;
      for (std::uint32_t j : lists.of(i)) {
        const double r = s.domain.separation(s.x[i], s.x[j]).norm();
        sum += kernels::W<Kern<Dim>>(r, s.h[i]);
      }
      rho[i] = sum;
    }
    benchmark::DoNotOptimize(rho.data());
  }
  per_particle(state, n, static_cast<double>(lists.bytes()));
}

/// The smoothing-length solve from h perturbed by up to 10 % (a step's worth of change);
/// range(1) OpenMP threads.
template <int Dim>
void Particles_SmoothingSolve(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  Setup<Dim> s(n);
  CellGrid<Dim> grid(s.domain, GridOptions{});
  grid.build(s.x, s.H);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.9, 1.1);
  std::vector<double> start = s.h;
  for (auto& h : start) h *= u(rng);
  long iterations = 0;
  for (auto _ : state) {
    std::vector<double> h = start;
    const SmoothingStats stats =
        solve_smoothing_lengths<Kern<Dim>>(grid, s.x, h, n, bench_eta<Dim>(), {}, threads);
    iterations = stats.iterations;
    benchmark::DoNotOptimize(h.data());
  }
  state.counters["iterations_per_particle"] =
      static_cast<double>(iterations) / static_cast<double>(n);
  per_particle(state, n, static_cast<double>(grid.bytes() + n * (sizeof(Vec<Dim>) + 8)));
}

void sizes(benchmark::internal::Benchmark* b) {
  for (long n : {1'000L, 10'000L, 100'000L, 1'000'000L}) b->Arg(n);
  b->Unit(benchmark::kMillisecond)->MinTime(0.3);
}
void sizes_threads(benchmark::internal::Benchmark* b) {
  for (long n : {1'000L, 10'000L, 100'000L, 1'000'000L}) b->Args({n, 1});
  b->Args({1'000'000L, 2});
  b->Unit(benchmark::kMillisecond)->MinTime(0.3);
}

void sizes_order(benchmark::internal::Benchmark* b) {
  for (long first : {0L, 1L})
    for (long n : {1'000L, 10'000L, 100'000L, 1'000'000L}) b->Args({n, first});
  b->Unit(benchmark::kMillisecond)->MinTime(0.3);
}

BENCHMARK(Particles_CellBuildAndSort<2>)->Apply(sizes_order);
BENCHMARK(Particles_CellBuildAndSort<3>)->Apply(sizes_order);
BENCHMARK(Particles_NeighbourWalk<2>)->Apply(sizes);
BENCHMARK(Particles_NeighbourWalk<3>)->Apply(sizes);
BENCHMARK(Particles_ListBuild<2>)->Apply(sizes);
BENCHMARK(Particles_ListBuild<3>)->Apply(sizes);
BENCHMARK(Particles_ListLoop<2>)->Apply(sizes);
BENCHMARK(Particles_ListLoop<3>)->Apply(sizes);
BENCHMARK(Particles_SmoothingSolve<2>)->Apply(sizes_threads);
BENCHMARK(Particles_SmoothingSolve<3>)->Apply(sizes_threads);

}  // namespace
