#pragma once
// A linear sound wave (Landau & Lifshitz section 64) along `axis` at t = 0, d = A sin(k x):
// rho = rho0 (1 + d), v = c d (travelling) or 0 (standing), p = p0 (1 + gamma d).
#include <cmath>
#include <numbers>
#include <string_view>

#include "solver/gas/gas_state.hpp"
#include "solver/ic/profile.hpp"
#include "solver/setting.hpp"

namespace hydro {

struct SoundWaveIC {
  static constexpr std::string_view name = "sound-wave";
  int axis = 0;
  double rho0 = 1;
  double p0 = 1;
  double amplitude = 1e-4;
  double wavelength = 1;
  bool standing = false;

  template <class K>
  void keys(K& k) {
    const auto& s = k.scene();
    k.integer(axis, {"axis", "direction of propagation", range::in(0, s.dimension - 1)});
    k.real(rho0, {"rho0", "background density", range::positive()});
    k.real(p0, {"p0", "background pressure", range::positive()});
    k.real(amplitude,
           {"amplitude", "relative amplitude A (the linear reference needs |A| <= 1e-2)"});
    k.check(std::abs(amplitude) < 1 / s.gamma, "amplitude", "must satisfy |A| < 1 / gamma");
    k.set_default(wavelength, s.box[static_cast<std::size_t>(axis)]);
    k.real(wavelength, {"wavelength", "wavelength", range::positive(), false, "<box along axis>"});
    k.boolean(standing, {"standing", "standing instead of travelling"});
  }

  GasState state_at(const Setting& s, const Point& x, double) const {
    const double d = amplitude * std::sin(2 * std::numbers::pi * x[axis] / wavelength);
    GasState state{rho0 * (1 + d), {0, 0, 0}, p0 * (1 + s.gamma * d)};
    if (!standing) state.v[axis] = std::sqrt(s.gamma * p0 / rho0) * d;
    return state;
  }

  ic::MassProfile mass_profile(const Setting&) const {
    const double k = 2 * std::numbers::pi / wavelength, rho = rho0, A = amplitude;
    return {axis, [=](double x) { return rho * (x + A / k * (1 - std::cos(k * x))); }};
  }
};

}  // namespace hydro
