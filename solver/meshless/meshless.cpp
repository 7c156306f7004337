#include "solver/meshless/meshless.hpp"

#include <string>

#include "solver/error.hpp"
#include "solver/meshless/dispatch.hpp"
#include "solver/particles/simulation.hpp"

namespace hydro::meshless {
namespace {

void validate(const RunConfig& config) {
  const MethodChoice& m = config.choice;
  const std::string name(name_of(method_names, m.method));
  if (m.method != Method::mfv && m.method != Method::mfm)
    throw Error("meshless: method '" + name + "' is not mfv or mfm");
  particles::validate_particle_run(config, name);
  const MeshlessOptions& o = m.meshless;
  if (!(o.condition_limit >= 1)) throw Error(name + ": meshless.condition_limit must be >= 1");
  if (!(o.degenerate_limit >= o.condition_limit))
    throw Error(name + ": meshless.degenerate_limit must be >= meshless.condition_limit");
  if (!(o.dual_energy >= 0 && o.dual_energy < 1))
    throw Error(name + ": meshless.dual_energy must be in [0, 1)");
}

}  // namespace

void describe(const RunConfig& config, RunResult& result) {
  const MethodChoice& m = config.choice;
  const bool mfm = m.method == Method::mfm;
  result.formulation =
      std::string(mfm ? "meshless finite mass (MFM)" : "meshless finite volume (MFV)") +
      " (Hopkins 2015): number-density volumes, least-squares gradients, eq. 18 face areas" +
      (m.meshless.face_closure == FaceClosure::laplacian
           ? " closed by a graph-Laplacian correction (sum_j A_ij = 0)"
           : "") +
      (m.meshless.dual_energy > 0
           ? "; dual energy (pressure from the entropy where the thermal energy is below "
             "meshless.dual_energy of E)"
           : "") +
      "; " + m.riemann + " Riemann solver, " + m.limiter + " limiter" +
      (m.meshless.pairwise_limiter ? " + Hopkins pairwise limiter" : "") +
      "; MUSCL-Hancock step, global dt = 2 cfl V^(1/dim) / v_sig (V^(1/dim) = spacing)";
  result.parameters.insert(
      result.parameters.begin(),
      {{"cfl", m.cfl},
       {"eta", m.eta},
       {"pairwise_limiter", m.meshless.pairwise_limiter ? 1.0 : 0.0},
       {"condition_limit", m.meshless.condition_limit},
       {"degenerate_limit", m.meshless.degenerate_limit},
       {"face_closure_laplacian", m.meshless.face_closure == FaceClosure::laplacian ? 1.0 : 0.0},
       {"dual_energy", m.meshless.dual_energy}});
}

RunResult run(const RunConfig& config) {
  validate(config);
  RunResult result =
      particles::run_in_dimension(config, detail::run_1d, detail::run_2d, detail::run_3d);
  describe(config, result);
  return result;
}

}  // namespace hydro::meshless
