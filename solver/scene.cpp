#include "solver/scene.hpp"

namespace hydro {

void validate(const Scene& scene) {
  keys::validate(scene, "", scene);
}

}  // namespace hydro
