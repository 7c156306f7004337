#include "solver/meshless/simulation.hpp"

#include "solver/particles/run_in.hpp"

template hydro::RunResult hydro::particles::run_in<hydro::meshless::Simulation, 1>(
    const hydro::RunConfig&);
