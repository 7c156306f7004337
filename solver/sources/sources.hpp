#pragma once
// External accelerations as source terms of the Euler equations (seed section 10, eq. 45:
// S = (0, rho a, rho a.v)), their time integrators (seed section 10.2: RK2, RK4 for
// dU/dt = S(t, U)) and the operator splitting that couples them to a hydro step (seed eqs. 53
// and 61). Nothing here knows about grids or particles: a scheme calls apply() on each of its
// elements (a cell's U per volume, or a particle's mass, momentum and energy: S is linear in
// U, so both work) and wraps its hydro step in strang_split().
#include <array>
#include <span>
#include <vector>

#include "solver/gas/ideal_gas.hpp"
#include "solver/scene.hpp"

namespace hydro::sources {

/// The acceleration field of a scene (seed section 10.1).
struct Field {
  SourceType type = SourceType::none;
  std::array<double, 3> acceleration{0, 0, 0};  ///< constant
  double radial = 0;                            ///< magnitude, positive away from `centre`
  std::array<double, 3> centre{0, 0, 0};        ///< the box centre
  Integrator integrator = Integrator::rk2;

  bool active() const { return type != SourceType::none; }
};

/// The field of `scene`'s sources, radial ones centred on the middle of its box.
Field make_field(const Scene& scene);

/// The acceleration at position x: the constant vector, or `radial` times the unit vector from
/// the box centre (zero at the centre itself).
template <int Dim>
Vec<Dim> acceleration(const Field& field, const Vec<Dim>& x);

/// The source rate S(U) = (0, rho a, a . (rho v)) of seed eq. 45 for an acceleration a that
/// does not depend on velocity.
template <int Dim>
Conserved<Dim> rate(const Vec<Dim>& a, const Conserved<Dim>& u) {
  return {0.0, u.rho * a, a.dot(u.momentum)};
}

/// One step of `integrator` for dU/dt = S(t, U) from (t, u) over dt, exactly as seed section
/// 10.2 writes RK2 (K1 = dt S(t, U), K2 = dt S(t + dt, U + K1), U + (K1 + K2) / 2) and the
/// classical RK4. State needs +, and double * State.
template <class State, class Rate>
State integrate(Integrator integrator, const Rate& s, double t, double dt, const State& u) {
  if (integrator == Integrator::rk2) {
    const State k1 = dt * s(t, u);
    const State k2 = dt * s(t + dt, u + k1);
    return u + 0.5 * (k1 + k2);
  }
  const State k1 = dt * s(t, u);
  const State k2 = dt * s(t + 0.5 * dt, u + 0.5 * k1);
  const State k3 = dt * s(t + 0.5 * dt, u + 0.5 * k2);
  const State k4 = dt * s(t + dt, u + k3);
  return u + (1.0 / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

/// Applies the sources to one element at position x (held fixed during the source step, as
/// the splitting prescribes) from t over dt with the field's integrator.
template <int Dim>
void apply(const Field& field, double t, double dt, const Vec<Dim>& x, Conserved<Dim>& u);

/// Second-order operator splitting U^{n+1} = S(dt/2) H(dt) S(dt/2) U^n (seed eqs. 53, 61).
/// `source(t, dt)` applies the sources to all elements, `hydro(t, dt)` does the homogeneous
/// step. Without sources (field inactive) only the hydro step runs.
template <class SourceStep, class HydroStep>
void strang_split(const Field& field, double t, double dt, SourceStep&& source, HydroStep&& hydro) {
  if (!field.active()) {
    hydro(t, dt);
    return;
  }
  source(t, 0.5 * dt);
  hydro(t, dt);
  source(t + 0.5 * dt, 0.5 * dt);
}

/// The error of one integration of the closed-form test problem at one step size.
struct OrderSample {
  double dt = 0;
  double error = 0;
};

/// Integrates the state-dependent test problem dy/dt = y cos t, y(0) = 1, exact solution
/// y = exp(sin t), to t_end with each step size of `dts` (rounded so that a whole number of
/// steps ends at t_end) and returns |y - exp(sin t_end)| per step size. The harness's
/// `rk-order` case fits the order from these.
std::vector<OrderSample> measure_order(Integrator integrator, std::span<const double> dts,
                                       double t_end = 2.0);

/// The least-squares slope of log(error) against log(dt): the measured order.
double fitted_order(std::span<const OrderSample> samples);

}  // namespace hydro::sources
