#include "solver/run_config.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "solver/error.hpp"
#include "solver/ic/ic.hpp"
#include "solver/kernels/by_name.hpp"
#include "solver/methods.hpp"

namespace hydro {

void validate(const RunConfig& config) {
  validate(config.scene);
  const MethodChoice& m = config.choice;
  if (!(m.cfl > 0 && m.cfl <= 1))
    throw Error(m.method + ": cfl must lie in (0, 1], got " + std::to_string(m.cfl));
  if (m.resolution < 2)
    throw Error(m.method + ": resolution must be at least 2, got " + std::to_string(m.resolution));
  if (config.scene.particles && !method_info(m.method).particles)
    throw Error(
        m.method + ": does not start from particles, and this scene's are given (" +
        (std::holds_alternative<FileIC>(config.scene.initial) ? "initial.type = file" : "--ic") +
        ")");
  const bool scalar = equations_of(config.scene.initial) == Equations::advection;
  if ((method_info(m.method).equations == Equations::advection) != scalar)
    throw Error(m.method + ": needs " +
                (scalar ? "a gas initial.type" : "an advection initial.type"));
}

Snapshot initial_particles(const RunConfig& config) {
  Snapshot s = config.scene.particles ? *config.scene.particles
                                      : ic::from_scene(config.scene, config.choice.resolution);
  if (config.scene.heat == Heat::energy) s.pressures.clear();  // particles::InitialHeat takes u
  return s;
}

double estimated_elements(const RunConfig& config) {
  const Scene& scene = config.scene;
  if (scene.particles) return static_cast<double>(scene.particles->size());
  double n = 1;
  for (int d = 0; d < scene.dimension; ++d) {
    const auto k = static_cast<std::size_t>(d);
    n *= std::max(1.0, std::round(config.choice.resolution * scene.box[k] / scene.box[0]));
  }
  return n;
}

namespace {

/// Half the machine's physical memory, MB: the default of limits.memory_mb.
double default_memory_mb() {
  const double pages = static_cast<double>(sysconf(_SC_PHYS_PAGES));
  const double page = static_cast<double>(sysconf(_SC_PAGESIZE));
  return pages > 0 && page > 0 ? 0.5 * pages * page / 1e6 : 4096;
}

}  // namespace

void check_memory(const RunConfig& config, const std::array<double, 3>& bytes_per_element) {
  const MethodChoice& m = config.choice;
  const int dim = config.scene.dimension;
  const double elements = estimated_elements(config);
  std::ostringstream what;
  what.precision(3);
  if (elements > 2147483647.0) {
    what << m.method << ": resolution " << m.resolution << " in " << dim << "D gives about "
         << elements << " elements, more than 2^31";
    throw Error(what.str());
  }
  double bytes = elements * bytes_per_element[static_cast<std::size_t>(dim - 1)];
  if (method_info(m.method).axes.kernel)  // neighbour data grow like eta^D
    bytes *= std::max(1.0, std::pow(m.eta / kernels::default_eta(m.kernel, dim), dim));
  const double limit = config.limits.memory_mb > 0 ? config.limits.memory_mb : default_memory_mb();
  if (bytes / 1e6 > limit) {
    what << m.method << ": about " << elements << " elements need about " << bytes / 1e6
         << " MB (estimate), more than limits.memory_mb = " << limit;
    throw Error(what.str());
  }
}

}  // namespace hydro
