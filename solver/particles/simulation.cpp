#include "solver/particles/simulation.hpp"

#include <cmath>
#include <variant>

namespace hydro::particles {

void validate_particle_run(const RunConfig& config, std::string_view method) {
  const Scene& s = config.scene;
  const MethodChoice& m = config.choice;
  const std::string tag(method);
  if (s.dimension < 1 || s.dimension > 3)
    throw Error(tag + ": dimension must be 1, 2 or 3, got " + std::to_string(s.dimension));
  if (!(m.cfl > 0 && m.cfl <= 1))
    throw Error(tag + ": cfl must lie in (0, 1], got " + std::to_string(m.cfl));
  if (m.resolution < 2)
    throw Error(tag + ": resolution must be at least 2 particles, got " +
                std::to_string(m.resolution));
  if (!(m.eta > 0)) throw Error(tag + ": eta must be positive, got " + std::to_string(m.eta));
  if (!(s.gamma > 1)) throw Error(tag + ": gamma must be > 1, got " + std::to_string(s.gamma));
  if (!(s.t_end >= 0) || !std::isfinite(s.t_end))
    throw Error(tag + ": t_end must be finite and non-negative, got " + std::to_string(s.t_end));
  for (int d = 0; d < s.dimension; ++d) {
    if (!(s.box[d] > 0) || !std::isfinite(s.box[d]))
      throw Error(tag + ": box[" + std::to_string(d) + "] must be positive");
    for (int side = 0; side < 2; ++side) {
      const Boundary b = s.boundary[d][side];
      if ((b == Boundary::periodic) != (s.boundary[d][1 - side] == Boundary::periodic))
        throw Error(tag + ": axis " + std::to_string(d) + " is periodic on one side only");
    }
  }
  if (std::holds_alternative<AdvectionIC>(s.initial))
    throw Error(tag + ": initial.type advection is for the advection methods only");
  validate(s);
}

DriverOptions driver_options(const RunConfig& config) {
  DriverOptions o;
  o.eta = config.choice.eta;
  o.threads = std::max(1, config.threads);
  return o;
}

}  // namespace hydro::particles
