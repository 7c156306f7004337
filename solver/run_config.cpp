#include "solver/run_config.hpp"

#include <string>

#include "solver/error.hpp"
#include "solver/methods.hpp"

namespace hydro {

void validate(const RunConfig& config) {
  validate(config.scene);
  const MethodChoice& m = config.choice;
  if (!(m.cfl > 0 && m.cfl <= 1))
    throw Error(m.method + ": cfl must lie in (0, 1], got " + std::to_string(m.cfl));
  if (m.resolution < 2)
    throw Error(m.method + ": resolution must be at least 2, got " + std::to_string(m.resolution));
  const bool scalar = equations_of(config.scene.initial) == Equations::advection;
  if ((method_info(m.method).equations == Equations::advection) != scalar)
    throw Error(m.method + ": needs " +
                (scalar ? "a gas initial.type" : "an advection initial.type"));
}

}  // namespace hydro
