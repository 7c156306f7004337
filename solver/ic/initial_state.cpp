#include "solver/ic/initial_state.hpp"

#include "solver/error.hpp"

namespace hydro::ic {

GasState gas_state_at(const Scene& scene, const Point& x, double spacing) {
  return std::visit(
      [&]<class T>(const T& ic) -> GasState {
        if constexpr (requires { ic.state_at(scene, x, spacing); })
          return ic.state_at(scene, x, spacing);
        else
          throw Error(std::string("initial condition: ") + std::string(T::name) +
                      " has no gas state");
      },
      scene.initial);
}

}  // namespace hydro::ic
