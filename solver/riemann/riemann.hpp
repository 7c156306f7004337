#pragma once
// The Riemann problem of the 1D Euler equations for an ideal gas (Toro 2009, chapters 4, 9,
// 10): one interface for the four solvers, chosen by name at run time. States are
// face-normal: rho, normal velocity u, p. In 2D/3D the transverse velocity is advected
// passively: it takes the value of the side of the contact the sample lies on.
#include <string_view>

#include "solver/gas/ideal_gas.hpp"
#include "solver/names.hpp"

namespace hydro::riemann {

enum class Solver { exact, hllc, trrs, tsrs };
inline constexpr NameTable<Solver, 4> solver_names{{{"exact", Solver::exact},
                                                    {"hllc", Solver::hllc},
                                                    {"trrs", Solver::trrs},
                                                    {"tsrs", Solver::tsrs}}};

/// A face-normal state: density, velocity along the normal, pressure.
struct State {
  double rho = 0;
  double u = 0;
  double p = 0;
};

enum class Wave { shock, rarefaction, vacuum };

/// The star region and the waves around it. For the approximate solvers (trrs, tsrs, hllc)
/// p and u are their estimates; the densities and waves follow from the exact wave curves
/// (hllc: from its wave-speed estimates).
struct Star {
  double p = 0;
  double u = 0;
  double rho_left = 0;   ///< density left of the contact
  double rho_right = 0;  ///< density right of the contact
  Wave left = Wave::rarefaction;
  Wave right = Wave::rarefaction;
  /// Wave speeds: a shock has head == tail == its speed; a rarefaction fans head..tail.
  double left_head = 0, left_tail = 0, right_head = 0, right_tail = 0;
  bool vacuum = false;  ///< vacuum between the waves (or on one side initially)
  int iterations = 0;   ///< Newton iterations of the exact solver (0 for the others)
};

/// The pressure and velocity of the star region alone: what a face riding on the contact
/// needs (MFM). The p and u of solve(), without the densities and waves it adds.
struct Contact {
  double p = 0;
  double u = 0;
  int iterations = 0;  ///< Newton iterations of the exact solver (0 for the others)
};

/// The state at xi = x / t and which side of the contact it lies on.
struct Sample {
  State w;
  bool left_of_contact = true;
};

/// Solves for the star state. Throws Error for an invalid state (negative density or
/// pressure) and NumericalFailure if the exact iteration does not converge.
Star solve(Solver solver, const IdealGas& gas, const State& left, const State& right);

/// solve()'s p and u alone, with the same checks and failures: the approximate solvers skip
/// their densities and wave speeds, the exact one the pow calls of its rarefactions.
Contact contact(Solver solver, const IdealGas& gas, const State& left, const State& right);

/// contact() without its input checks, for callers whose states are checked already (the
/// meshless faces): the same preconditions as flux_unchecked().
Contact contact_unchecked(Solver solver, const IdealGas& gas, const State& left,
                          const State& right);

/// Samples the self-similar solution at xi = x / t.
Sample sample(Solver solver, const IdealGas& gas, const State& left, const State& right,
              const Star& star, double xi);

/// The Godunov flux at xi = 0 in the frame of the face, as (mass, normal momentum, energy)
/// per unit area, plus the side of the contact for the transverse velocity.
struct Flux {
  double mass = 0;
  double momentum = 0;
  double energy = 0;
  bool left_of_contact = true;
};
Flux flux(Solver solver, const IdealGas& gas, const State& left, const State& right);

/// flux() without its input checks, for callers that have checked their states already (the
/// grid checks every cell and every reconstructed face value, the meshless faces keep theirs
/// physical): both states must be states flux() accepts (finite; rho > 0 and p > 0, or
/// rho == p == 0) and gamma > 1. The same solvers as flux(); only the checks are skipped.
Flux flux_unchecked(Solver solver, const IdealGas& gas, const State& left, const State& right);

/// The multi-dimensional flux through a face of unit normal n from the flux f of the
/// face-normal problem: the transverse velocity is taken from the upwind side of the contact.
template <int Dim>
Conserved<Dim> with_transverse(const Flux& f, const Primitive<Dim>& left,
                               const Primitive<Dim>& right, const Vec<Dim>& n) {
  const Primitive<Dim>& w = f.left_of_contact ? left : right;
  const Vec<Dim> transverse = w.v - w.v.dot(n) * n;
  // Transverse momentum is carried by the mass flux; its kinetic energy by the same flux.
  return {f.mass, f.momentum * n + f.mass * transverse,
          f.energy + 0.5 * f.mass * transverse.squaredNorm()};
}

}  // namespace hydro::riemann
