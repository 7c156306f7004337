// Cost of one Riemann solve (through a function pointer, as a run picks its solver once): the exact
// solver (Newton from Toro's adaptive guess) and HLLC, on Sod (Toro test 1) and on the strong blast
// of Toro test 3.
#include <benchmark/benchmark.h>

#include "solver/riemann/riemann.hpp"

namespace {

using hydro::riemann::State;

const State kSodLeft{1.0, 0.0, 1.0}, kSodRight{0.125, 0.0, 0.1};
const State kBlastLeft{1.0, 0.0, 1000.0}, kBlastRight{1.0, 0.0, 0.01};

void solve(benchmark::State& bench,
           hydro::riemann::Star (*solver)(const hydro::IdealGas&, const State&, const State&),
           const State& left, const State& right) {
  const hydro::IdealGas gas{1.4};
  for (auto _ : bench) {
    State l = left, r = right;
    benchmark::DoNotOptimize(l);
    benchmark::DoNotOptimize(r);
    benchmark::DoNotOptimize(solver(gas, l, r));
  }
}

void flux(benchmark::State& bench,
          hydro::riemann::Flux (*solver)(const hydro::IdealGas&, const State&, const State&),
          const State& left, const State& right) {
  const hydro::IdealGas gas{1.4};
  for (auto _ : bench) {
    State l = left, r = right;
    benchmark::DoNotOptimize(l);
    benchmark::DoNotOptimize(r);
    benchmark::DoNotOptimize(solver(gas, l, r));
  }
}

BENCHMARK_CAPTURE(solve, exact_sod, &hydro::riemann::solve<hydro::riemann::Exact>, kSodLeft,
                  kSodRight);
BENCHMARK_CAPTURE(solve, exact_toro3, &hydro::riemann::solve<hydro::riemann::Exact>, kBlastLeft,
                  kBlastRight);
BENCHMARK_CAPTURE(solve, hllc_sod, &hydro::riemann::solve<hydro::riemann::Hllc>, kSodLeft,
                  kSodRight);
BENCHMARK_CAPTURE(solve, hllc_toro3, &hydro::riemann::solve<hydro::riemann::Hllc>, kBlastLeft,
                  kBlastRight);
BENCHMARK_CAPTURE(flux, exact_sod, &hydro::riemann::flux<hydro::riemann::Exact>, kSodLeft,
                  kSodRight);
BENCHMARK_CAPTURE(flux, exact_toro3, &hydro::riemann::flux<hydro::riemann::Exact>, kBlastLeft,
                  kBlastRight);
BENCHMARK_CAPTURE(flux, hllc_sod, &hydro::riemann::flux<hydro::riemann::Hllc>, kSodLeft, kSodRight);
BENCHMARK_CAPTURE(flux, hllc_toro3, &hydro::riemann::flux<hydro::riemann::Hllc>, kBlastLeft,
                  kBlastRight);

}  // namespace
