// The Riemann solvers' input checks: what is wrong with a rejected state.
#include "solver/riemann/detail.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "solver/error.hpp"

namespace hydro::riemann {
namespace detail {
namespace {
/// Throws the Error naming what is wrong with w, if anything.
void reject_state(const State& w, const char* side) {
  if (acceptable(w)) return;
  std::ostringstream why;
  if (!std::isfinite(w.rho) || !std::isfinite(w.u) || !std::isfinite(w.p))
    why << "is not finite";
  else if (w.rho < 0)
    why << "has negative density " << w.rho;
  else if (w.p < 0)
    why << "has negative pressure " << w.p;
  else if (w.rho == 0 && w.p != 0)
    why << "has zero density (vacuum) but pressure " << w.p;
  else if (w.rho > 0 && w.p == 0)
    why << "has zero pressure (no sound speed); use a small positive pressure";
  std::ostringstream out;
  out.precision(17);
  out << "riemann: " << side << " state (rho " << w.rho << ", u " << w.u << ", p " << w.p << ") "
      << why.str();
  throw Error(out.str());
}
}  // namespace

void reject_states(const IdealGas& gas, const State& left, const State& right) {
  if (!(gas.gamma > 1) || !std::isfinite(gas.gamma))
    throw Error("riemann: gamma must be a finite number > 1, got " + std::to_string(gas.gamma));
  reject_state(left, "left");
  reject_state(right, "right");
  throw std::logic_error("riemann: reject_states called on acceptable states");
}
}  // namespace detail

}  // namespace hydro::riemann
