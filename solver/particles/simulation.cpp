#include "solver/particles/simulation.hpp"

#include <cmath>
#include <variant>

namespace hydro::particles {

void validate_particle_run(const RunConfig& config) {
  validate(config);
  const Scene& s = config.scene;
  const MethodChoice& m = config.choice;
  if (!(m.eta > 0)) throw Error(m.method + ": eta must be positive, got " + std::to_string(m.eta));
  for (int d = 0; d < s.dimension; ++d)
    if ((s.boundary[d][0] == Boundary::periodic) != (s.boundary[d][1] == Boundary::periodic))
      throw Error(m.method + ": axis " + std::to_string(d) + " is periodic on one side only");
}

DriverOptions driver_options(const RunConfig& config) {
  DriverOptions o;
  o.eta = config.choice.eta;
  o.threads = std::max(1, config.threads);
  return o;
}

}  // namespace hydro::particles
