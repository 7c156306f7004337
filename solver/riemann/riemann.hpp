#pragma once
// The Riemann problem of the 1D Euler equations for an ideal gas (Toro 2009, chapters 4, 9,
// 10): the solvers as types of one list, so that a scheme takes its solver as a template
// parameter and picks it once per run, and the operations every solver supports, with the
// input checks and the vacuum solution written once. States are face-normal (state.hpp).
//
// A solver type has a static `name` and, for a problem without vacuum on checked states,
// `contact` (p*, u*) and `star` (the star region); `sample` and `flux` complete it. A solver
// that gives only p* and u* derives from detail::OnWaveCurves, which takes the rest from the
// exact wave curves. A new solver: its header and one entry in AllSolvers.
#include <string_view>
#include <utility>

#include "solver/choices.hpp"
#include "solver/riemann/detail.hpp"
#include "solver/riemann/exact.hpp"
#include "solver/riemann/hllc.hpp"
#include "solver/riemann/state.hpp"
#include "solver/riemann/trrs.hpp"
#include "solver/riemann/tsrs.hpp"

namespace hydro::riemann {

/// Every Riemann solver, in the order `--riemann all` uses.
using AllSolvers = TypeList<Exact, Hllc, Trrs, Tsrs>;

/// The names of all solvers, in list order.
constexpr auto solver_names() {
  return names_of(AllSolvers{});
}

/// Calls f.template operator()<R>() for the solver R named `name`; Error for an unknown one.
template <class F>
decltype(auto) with_solver(std::string_view name, F&& f) {
  return with_choice(AllSolvers{}, name, "riemann solver", std::forward<F>(f));
}

/// The star state of solver R. Throws Error for an invalid state (negative density or
/// pressure; gamma <= 1) and NumericalFailure if the exact iteration does not converge.
template <class R>
Star solve(const IdealGas& gas, const State& left, const State& right) {
  detail::check_states(gas, left, right);
  return detail::solve_checked<R>(gas, left, right);
}

/// solve()'s p and u alone, without its input checks, for callers whose states are checked
/// already (the meshless faces): the approximate solvers skip their densities and wave
/// speeds, the exact one the pow calls of its rarefactions.
template <class R>
Contact contact_unchecked(const IdealGas& gas, const State& left, const State& right) {
  const detail::SoundSpeeds a = detail::sound_speeds(gas, left, right);
  if (detail::has_vacuum(gas, left, right, a)) {
    const Star s = detail::vacuum_star(gas, left, right);
    return {s.p, s.u};
  }
  return R::contact(gas, left, right, a);
}

/// contact_unchecked() with solve()'s input checks and failures.
template <class R>
Contact contact(const IdealGas& gas, const State& left, const State& right) {
  detail::check_states(gas, left, right);
  return contact_unchecked<R>(gas, left, right);
}

/// Samples solver R's self-similar solution around `star` at xi = x / t.
template <class R>
Sample sample(const IdealGas& gas, const State& left, const State& right, const Star& star,
              double xi) {
  return R::sample(gas, left, right, star, xi);
}

/// The Godunov flux at xi = 0 without the input checks, for callers that have checked their
/// states already (the grid checks every cell and every reconstructed face value, the
/// meshless faces keep theirs physical): both states must be states solve() accepts (finite;
/// rho > 0 and p > 0, or rho == p == 0) and gamma > 1.
template <class R>
Flux flux_unchecked(const IdealGas& gas, const State& left, const State& right) {
  return R::flux(gas, left, right);
}

/// flux_unchecked() with solve()'s input checks.
template <class R>
Flux flux(const IdealGas& gas, const State& left, const State& right) {
  detail::check_states(gas, left, right);
  return R::flux(gas, left, right);
}

}  // namespace hydro::riemann
