#include "solver/sph/sph.hpp"

#include <cmath>
#include <string>

#include "solver/error.hpp"
#include "solver/kernels/registry.hpp"
#include "solver/particles/run_in.hpp"
#include "solver/particles/simulation.hpp"
#include "solver/sph/simulation.hpp"

namespace hydro {
// Instantiated per dimension in sph_1d.cpp, _2d, _3d.
extern template RunResult particles::run_in<sph::Simulation, 1>(const RunConfig&);
extern template RunResult particles::run_in<sph::Simulation, 2>(const RunConfig&);
extern template RunResult particles::run_in<sph::Simulation, 3>(const RunConfig&);
}  // namespace hydro

namespace hydro::sph {
namespace {

void validate_family_run(const RunConfig& config) {
  check_family_method<Family>(config.choice);
  particles::validate_particle_run(config);
  keys::validate(family_options<SphOptions>(config.choice), "sph", config.scene);
}

}  // namespace

void describe(const RunConfig& config, RunResult& result) {
  const SphOptions o = family_options<SphOptions>(config.choice);
  const bool mm = o.alpha_switch == ViscositySwitch::morris_monaghan;
  result.formulation =
      "density-entropy SPH (Springel & Hernquist 2002), grad-h terms, number-density h; AV "
      "signal velocity (Monaghan 1997)" +
      std::string(mm ? ", Morris-Monaghan alpha" : ", fixed alpha") +
      (o.balsara && config.scene.dimension > 1 ? ", Balsara switch" : "") +
      (o.conduction > 0 ? ", artificial conduction (Price 2008)" : "") +
      "; KDK leapfrog, global dt = cfl h / v_sig";
  result.parameters = {{"alpha", o.alpha},
                       {"beta", o.beta},
                       {"balsara", o.balsara && config.scene.dimension > 1 ? 1.0 : 0.0},
                       {"conduction", o.conduction},
                       {"cfl", config.choice.cfl},
                       {"eta", config.choice.eta}};
  if (mm) {
    result.parameters.emplace_back("alpha_min", o.alpha_min);
    result.parameters.emplace_back("alpha_decay", o.alpha_decay);
  }
}

RunResult Family::run(const RunConfig& config) {
  validate_family_run(config);
  RunResult result = particles::run_in_dimension<Simulation>(config);
  describe(config, result);
  return result;
}

}  // namespace hydro::sph
