#pragma once
// The keys of the cases that check one piece directly instead of running simulations
// (checks.hpp runs them): riemann-solvers, kernel-checks and integrator-order.
#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include "solver/gas/gas_state.hpp"
#include "solver/riemann/riemann.hpp"
#include "solver/sources/config.hpp"

namespace hydro::verification {

/// One Riemann problem of a riemann-solvers case ([[problem]]).
struct RiemannProblem {
  std::string name;
  GasState left, right;  ///< 1D: rho, u, p
  double x0 = 0.5;
  double t = 0.2;

  template <class K>
  void keys(K& k) {
    k.text(name, {"name", "problem name", {}, true});
    k.table(left, {"left", "state {rho, u, p} left of x0", {}, true});
    k.table(right, {"right", "state {rho, u, p} right of x0", {}, true});
    k.real(x0, {"x0", "initial discontinuity", range::in(0, 1)});
    k.real(t, {"t", "time of the sampled profile", range::positive(), true});
  }
  riemann::State left_1d() const { return {left.rho, left.v[0], left.p}; }
  riemann::State right_1d() const { return {right.rho, right.v[0], right.p}; }
};

/// [[expect.star]] of riemann-solvers cases: relative error bounds of p* and u* against
/// reference::ExactRiemann, and of the sampled profile (L1 over the points, relative to the
/// L1 norm of the reference profile).
struct StarBound {
  std::optional<std::string> riemann;
  std::optional<std::string> problem;
  double max_star = 0;
  std::optional<double> max_profile;
  const std::vector<RiemannProblem>* problems = nullptr;

  template <class K>
  void keys(K& k) {
    k.choice(riemann, riemann::solver_names(),
             {"riemann", "selects this solver", {}, false, "<any>", "riemann solver"});
    k.text(problem, {"problem", "selects this problem", {}, false, "<any>"});
    k.check(!problem || std::any_of(problems->begin(), problems->end(),
                                    [&](const RiemannProblem& p) { return p.name == *problem; }),
            "problem", "no [[problem]] has this name");
    k.real(max_star, {"max_star", "largest relative error of p* and u*", range::positive(), true});
    k.real(max_profile, {"max_profile", "largest relative L1 error of rho, u, p profiles",
                         range::positive(), false, "<none>"});
  }
};

struct StarBounds {
  std::vector<StarBound> star;
  const std::vector<RiemannProblem>* problems = nullptr;
  template <class K>
  void keys(K& k) {
    k.tables(star, {"star", "bounds per solver/problem"},
             [&](StarBound& b) { b.problems = problems; });
  }
};

/// A riemann-solvers case: every solver on every problem against reference::ExactRiemann.
struct RiemannSolversSpec {
  double gamma = 5.0 / 3.0;
  std::vector<std::string> solvers{"exact", "hllc", "trrs", "tsrs"};
  int points = 500;  ///< sample points of the profiles
  std::vector<RiemannProblem> problems;
  StarBounds expect;

  template <class K>
  void keys(K& k) {
    k.real(gamma, {"gamma", "adiabatic index", range::above(1)});
    k.choices(solvers, riemann::solver_names(),
              {"solvers", "the solvers", {}, false, {}, "riemann solver"});
    k.integer(points, {"points", "sample points of each profile", range::in(2, 1e7)});
    k.tables(problems, {"problem", "one Riemann problem each", {}, true});
    expect.problems = &problems;
    k.table(expect, {"expect", "the bounds"});
  }
};

/// [expect] of kernel-checks cases: bounds on every kernel and dimension's checks.
struct KernelChecksSpec {
  double norm_error = 1e-10;
  double gamma_error = 1e-8;
  std::optional<double> derivative_error;  ///< default kernels::derivative_tolerance()

  template <class K>
  void keys(K& k) {
    k.real(norm_error, {"max_norm_error", "|int W - 1| (quadrature with relative tolerance 1e-13)",
                        range::positive()});
    k.real(gamma_error,
           {"max_gamma_error", "|Gamma by quadrature / Gamma - 1|", range::positive()});
    k.real(derivative_error, {"max_derivative_error",
                              "analytic vs central-difference derivatives (truncation + "
                              "round-off)",
                              range::positive(), false, "<kernels::derivative_tolerance()>"});
  }
};
struct KernelChecksCase {
  KernelChecksSpec expect;
  template <class K>
  void keys(K& k) {
    k.table(expect, {"expect", "the bounds"});
  }
};

/// [[expect.integrator]] of integrator-order cases: bounds on the fitted order.
struct IntegratorBound {
  std::optional<Integrator> integrator;
  std::optional<double> min, max;

  template <class K>
  void keys(K& k) {
    k.choice(integrator, integrator_names,
             {"integrator", "selects this integrator", {}, false, "<any>"});
    k.real(min, {"min", "lowest acceptable order", {}, false, "<none>"});
    k.real(max, {"max", "highest acceptable order", {}, false, "<none>"});
    k.check(min || max, "min", "an order bound needs min or max");
  }
};
struct IntegratorBounds {
  std::vector<IntegratorBound> integrator;
  template <class K>
  void keys(K& k) {
    k.tables(integrator, {"integrator", "order bounds"});
  }
};

/// An integrator-order case: the orders of RK2 and RK4 on sources::measure_order's problem.
struct IntegratorOrderSpec {
  double t_end = 1;
  std::vector<Integrator> integrators{Integrator::rk2, Integrator::rk4};
  std::vector<double> dts;
  IntegratorBounds expect;

  template <class K>
  void keys(K& k) {
    k.real(t_end, {"t_end", "end time", range::positive(), true});
    k.choices(integrators, integrator_names,
              {"integrators", "integrators measured", {}, false, {}, "integrator"});
    k.list(dts, {"dts", "step sizes of dy/dt = y cos t", range::in_left_open(0, t_end), true});
    k.check(dts.size() >= 3, "dts", "a fit needs at least 3 step sizes");
    k.table(expect, {"expect", "the bounds"});
  }
};

/// The specs of the non-simulation cases (the one of the case's type is read).
struct ChecksSpec {
  RiemannSolversSpec riemann;
  KernelChecksCase kernels;
  IntegratorOrderSpec integrators;
};

}  // namespace hydro::verification
