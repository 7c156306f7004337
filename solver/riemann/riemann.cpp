// Run-time dispatch of the four Riemann solvers and their input checks.
#include "solver/riemann/riemann.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "solver/error.hpp"
#include "solver/riemann/detail.hpp"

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

namespace {
/// The star pressure and velocity of a problem without vacuum, on states already checked.
Contact contact_without_vacuum(Solver solver, const IdealGas& gas, const State& left,
                               const State& right, const detail::SoundSpeeds& a) {
  switch (solver) {
    case Solver::exact:
      return detail::exact_contact(gas, left, right, a);
    case Solver::hllc:
      return detail::hllc_contact(gas, left, right, a);
    case Solver::trrs:
      return detail::trrs_contact(gas, left, right, a);
    case Solver::tsrs:
      return detail::tsrs_contact(gas, left, right, a);
  }
  throw Error("riemann: unknown solver");
}

/// solve() on states already checked: the exact vacuum solution, HLLC's own star, or the
/// other solvers' p* and u* completed by the exact wave curves.
Star solve_checked(Solver solver, const IdealGas& gas, const State& left, const State& right) {
  const detail::SoundSpeeds a = detail::sound_speeds(gas, left, right);
  if (detail::has_vacuum(gas, left, right, a)) return detail::vacuum_star(gas, left, right);
  if (solver == Solver::hllc) return detail::hllc_star(gas, left, right, a);
  const Contact c = contact_without_vacuum(solver, gas, left, right, a);
  Star s = detail::star_on_wave_curves(gas, left, right, c.p, c.u);
  s.iterations = c.iterations;
  return s;
}
}  // namespace

Star solve(Solver solver, const IdealGas& gas, const State& left, const State& right) {
  detail::check_states(gas, left, right);
  return solve_checked(solver, gas, left, right);
}

Contact contact(Solver solver, const IdealGas& gas, const State& left, const State& right) {
  detail::check_states(gas, left, right);
  return contact_unchecked(solver, gas, left, right);
}

Contact contact_unchecked(Solver solver, const IdealGas& gas, const State& left,
                          const State& right) {
  const detail::SoundSpeeds a = detail::sound_speeds(gas, left, right);
  if (detail::has_vacuum(gas, left, right, a)) {
    const Star s = detail::vacuum_star(gas, left, right);
    return {s.p, s.u};
  }
  return contact_without_vacuum(solver, gas, left, right, a);
}

Sample sample(Solver solver, const IdealGas& gas, const State& left, const State& right,
              const Star& star, double xi) {
  if (solver == Solver::hllc) return detail::sample_hllc(gas, left, right, star, xi);
  return detail::sample_wave_curves(gas, left, right, star, xi);
}

Flux flux(Solver solver, const IdealGas& gas, const State& left, const State& right) {
  detail::check_states(gas, left, right);
  return flux_unchecked(solver, gas, left, right);
}

Flux flux_unchecked(Solver solver, const IdealGas& gas, const State& left, const State& right) {
  // HLLC's flux needs only its wave speeds; the others sample their solution at xi = 0.
  if (solver == Solver::hllc) return detail::flux_hllc(gas, left, right);
  const Star star = solve_checked(solver, gas, left, right);
  const Sample w = detail::sample_wave_curves(gas, left, right, star, 0);
  return detail::physical_flux(gas, w.w, w.left_of_contact);
}

}  // namespace hydro::riemann
