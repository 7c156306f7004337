#include "solver/meshless/meshless.hpp"

#include <string>

#include "solver/error.hpp"
#include "solver/meshless/simulation.hpp"
#include "solver/particles/run_in.hpp"
#include "solver/particles/simulation.hpp"

namespace hydro {
// Instantiated per dimension in meshless_1d.cpp, _2d, _3d.
extern template RunResult particles::run_in<meshless::Simulation, 1>(const RunConfig&);
extern template RunResult particles::run_in<meshless::Simulation, 2>(const RunConfig&);
extern template RunResult particles::run_in<meshless::Simulation, 3>(const RunConfig&);
}  // namespace hydro

namespace hydro::meshless {
namespace {

void validate_family_run(const RunConfig& config) {
  check_family_method<Family>(config.choice);
  particles::validate_particle_run(config);
  keys::validate(family_options<MeshlessOptions>(config.choice), "meshless", config.scene);
}

}  // namespace

void describe(const RunConfig& config, RunResult& result) {
  const MethodChoice& m = config.choice;
  const MeshlessOptions o = family_options<MeshlessOptions>(m);
  const bool mfm = m.method == "mfm";
  result.formulation =
      std::string(mfm ? "meshless finite mass (MFM)" : "meshless finite volume (MFV)") +
      " (Hopkins 2015): number-density volumes, least-squares gradients, eq. 18 face areas" +
      (o.face_closure == FaceClosure::laplacian
           ? " closed by a graph-Laplacian correction (sum_j A_ij = 0)"
           : "") +
      (o.dual_energy > 0
           ? "; dual energy (pressure from the entropy where the thermal energy is below "
             "meshless.dual_energy of E)"
           : "") +
      "; " + m.riemann + " Riemann solver, " + m.limiter + " limiter" +
      (o.pairwise_limiter ? " + Hopkins pairwise limiter" : "") +
      "; MUSCL-Hancock step, global dt = 2 cfl V^(1/dim) / v_sig (V^(1/dim) = spacing)";
  result.parameters.insert(
      result.parameters.begin(),
      {{"cfl", m.cfl},
       {"eta", m.eta},
       {"pairwise_limiter", o.pairwise_limiter ? 1.0 : 0.0},
       {"condition_limit", o.condition_limit},
       {"degenerate_limit", o.degenerate_limit},
       {"face_closure_laplacian", o.face_closure == FaceClosure::laplacian ? 1.0 : 0.0},
       {"dual_energy", o.dual_energy}});
}

RunResult Family::run(const RunConfig& config) {
  validate_family_run(config);
  RunResult result = particles::run_in_dimension<Simulation>(config);
  describe(config, result);
  return result;
}

}  // namespace hydro::meshless
