#pragma once
// Two closed-form solutions of the Euler equations with a constant external acceleration
// (seed section 10.1), for the `constant` source type.
//
// ConstantAcceleration: a gas of uniform pressure p0 and uniform velocity v0 under the
// acceleration a. Every element accelerates alike, so v = v0 + a t stays uniform, the
// pressure stays p0, and the density is carried unchanged by the displacement
// d(t) = v0 t + a t^2 / 2: rho(x, t) = rho0 (1 + A sin(k (x - d(t))_axis)). This is exact for
// any |A| < 1 (an entropy wave: div v = 0 and grad p = 0); A = 0 is the uniform gas whose
// velocity grows linearly, the same in a periodic box.
//
// HydrostaticAtmosphere: an isothermal atmosphere in the field g pointing to -axis:
// rho = rho0 exp(-(y - y0) / H), p = p0 exp(-(y - y0) / H), H = p0 / (rho0 g), v = 0. It is an
// exact steady solution for any gamma (dp/dy = -rho g; p / rho is uniform, so it is isothermal
// whatever gamma the energy equation uses) and convectively stable for gamma > 1, since the
// entropy function p / rho^gamma grows with height as exp((gamma - 1) (y - y0) / H).
#include <cmath>
#include <variant>

#include "reference/reference.hpp"
#include "solver/scene.hpp"

namespace hydro::reference {

struct ConstantAccelerationParams {
  double rho0 = 1;
  std::array<double, 3> v0{0, 0, 0};
  double p0 = 1;
  std::array<double, 3> acceleration{0, 0, 0};
  int axis = 0;           ///< direction of the density wave
  double amplitude = 0;   ///< A, |A| < 1
  double wavelength = 1;  ///< L of the density wave, k = 2 pi / L

  /// Case keys reference.*: the acceleration the scene's constant source (none: zero, the
  /// uniform state itself); rho0, v0, p0 default to a uniform initial condition's.
  template <class K>
  void keys(K& k) {
    const auto& s = k.scene();
    k.check(s.sources.type == SourceType::constant || s.sources.type == SourceType::none, "type",
            "constant-acceleration needs sources.type = constant or none");
    k.set_default(acceleration, s.sources.acceleration);
    const UniformIC* ic = std::get_if<UniformIC>(&s.initial);
    if (ic) k.set_default(rho0, ic->state.rho), k.set_default(v0, ic->state.v);
    if (ic) k.set_default(p0, ic->state.p);
    k.real(rho0, {"rho0", "density at t = 0", range::positive(), !ic, "<initial.rho (uniform)>"});
    k.point(v0, {"v0", "velocity at t = 0", {}, !ic, "<initial.u, v, w (uniform)>"});
    k.real(p0, {"p0", "pressure", range::positive(), !ic, "<initial.p (uniform)>"});
    k.integer(axis, {"axis", "axis of the entropy wave", range::in(0, s.dimension - 1)});
    k.real(amplitude, {"amplitude", "entropy wave amplitude", range::in_open(-1, 1)});
    k.real(wavelength, {"wavelength", "entropy wave length", range::positive()});
  }
};

class ConstantAcceleration final : public Reference {
 public:
  static constexpr std::string_view name = "constant-acceleration";
  using Params = ConstantAccelerationParams;
  /// Throws Error for rho0 or p0 <= 0, non-finite v0 or acceleration, a bad axis, |A| >= 1 or
  /// wavelength <= 0.
  explicit ConstantAcceleration(const ConstantAccelerationParams& params);

  FlowState at(const Point& x, double t) const override;
  /// Smooth: infinity.
  double jump_distance(const Point& x, double t) const override;

  /// How far every fluid element has moved: v0 t + a t^2 / 2.
  std::array<double, 3> displacement(double t) const;

 private:
  ConstantAccelerationParams params_;
};

struct HydrostaticParams {
  int axis = 1;     ///< the vertical; gravity points to -axis
  double g = 1;     ///< magnitude of the acceleration, > 0
  double rho0 = 1;  ///< density at height y0
  double p0 = 1;    ///< pressure at height y0
  double y0 = 0;

  /// Case keys reference.*, defaulting to a hydrostatic initial condition's (else to the
  /// defaults above). The scene must apply the gravity the atmosphere balances: g to -axis
  /// (constant), or in 1D a radial field of magnitude g towards y0 (compared for x >= y0,
  /// where it is -g).
  template <class K>
  void keys(K& k) {
    const auto& s = k.scene();
    if (const HydrostaticIC* ic = std::get_if<HydrostaticIC>(&s.initial)) {
      k.set_default(axis, ic->axis), k.set_default(g, ic->g), k.set_default(rho0, ic->rho0);
      k.set_default(p0, ic->p0), k.set_default(y0, ic->y0);
    }
    k.integer(axis, {"axis", "the vertical", range::in(0, s.dimension - 1), false,
                     "<initial.axis, else 1>"});
    k.real(g, {"g", "gravity", range::positive(), false, "<initial.g, else 1.0>"});
    k.real(rho0, {"rho0", "rho at y0", range::positive(), false, "<initial.rho0, else 1.0>"});
    k.real(p0, {"p0", "p at y0", range::positive(), false, "<initial.p0, else 1.0>"});
    k.real(y0, {"y0", "reference height", {}, false, "<initial.y0, else 0.0>"});
    const bool constant =
        s.sources.type == SourceType::constant &&
        std::abs(s.sources.acceleration[static_cast<std::size_t>(axis)] + g) <= 1e-12 * g;
    const bool radial = s.sources.type == SourceType::radial && s.dimension == 1 &&
                        std::abs(s.sources.radial + g) <= 1e-12 * g &&
                        std::abs(y0 - 0.5 * s.box[0]) <= 1e-12 * s.box[0];
    k.check(constant || radial, "type",
            "hydrostatic needs sources.acceleration = -g along the axis, or in 1D "
            "sources.radial = -g about y0 = the box centre");
  }
};

class HydrostaticAtmosphere final : public Reference {
 public:
  static constexpr std::string_view name = "hydrostatic";
  using Params = HydrostaticParams;
  /// Throws Error for a bad axis, g, rho0 or p0 <= 0, or a non-finite y0.
  explicit HydrostaticAtmosphere(const HydrostaticParams& params);

  FlowState at(const Point& x, double t) const override;
  /// Smooth: infinity.
  double jump_distance(const Point& x, double t) const override;

  /// The scale height H = p0 / (rho0 g).
  double scale_height() const { return params_.p0 / (params_.rho0 * params_.g); }
  /// The acceleration the scene must apply: -g along axis.
  std::array<double, 3> acceleration() const;

 private:
  HydrostaticParams params_;
};

}  // namespace hydro::reference
