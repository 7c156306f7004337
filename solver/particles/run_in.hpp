#pragma once
// A particle family's run in one dimension: its Simulation<K> for the kernel K the run
// names. A family instantiates run_in per dimension in files of its own (sph_1d.cpp, ...,
// one line each), so that the kernels' instantiations of one dimension compile apart from
// the others, and declares them extern where it dispatches (run_in_dimension).
#include "solver/kernels/registry.hpp"
#include "solver/run_config.hpp"

namespace hydro::particles {

template <template <class> class Simulation, int Dim>
RunResult run_in(const RunConfig& config) {
  return kernels::with_kernel<Dim>(config.choice.kernel,
                                   [&]<class K>() { return Simulation<K>(config).run(); });
}

/// run_in<Simulation, D> for the scene's dimension D (1, 2 or 3; Error otherwise).
template <template <class> class Simulation>
RunResult run_in_dimension(const RunConfig& config) {
  return with_dimension(config.scene.dimension,
                        [&]<int D>() { return run_in<Simulation, D>(config); });
}

}  // namespace hydro::particles
