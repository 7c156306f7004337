#include "solver/sph/simulation.hpp"

#include "solver/particles/run_in.hpp"

template hydro::RunResult hydro::particles::run_in<hydro::sph::Simulation, 2>(
    const hydro::RunConfig&);
