#pragma once
// Noh's implosion (Noh 1987, J. Comput. Phys. 72, 78, section 4): a cold (p = 0) ideal gas of
// density rho0 streams with speed u0 towards the plane (dimension 1), axis (2) or point (3)
// `centre`. A shock leaves the centre at speed D = u0 (gamma - 1) / 2; behind it the gas is at
// rest with rho = rho0 ((gamma+1)/(gamma-1))^j and p = (gamma - 1) rho e, e = u0^2 / 2; ahead
// of it the converging flow piles up, rho = rho0 (1 + u0 t / r)^(j-1), v = -u0 r_hat, p = 0.
#include <variant>

#include "reference/reference.hpp"
#include "solver/ic/scenes/noh.hpp"

namespace hydro::reference {

struct NohParams {
  int dimension = 2;  ///< j: 1 planar, 2 cylindrical, 3 spherical
  double gamma = 5.0 / 3.0;
  double rho0 = 1;  ///< initial density
  double u0 = 1;    ///< inflow speed (> 0), towards the centre
  Point centre{0, 0, 0};

  /// Case keys reference.*: dimension and gamma the scene's; the rest default to a noh
  /// initial condition's.
  template <class K>
  void keys(K& k) {
    const auto& s = k.scene();
    k.set_default(dimension, s.dimension);
    k.set_default(gamma, s.gamma);
    const NohIC* ic = std::get_if<NohIC>(&s.initial);
    if (ic) k.set_default(rho0, ic->rho0), k.set_default(u0, ic->u0);
    if (ic) k.set_default(centre, ic->centre);
    k.real(rho0, {"rho0", "inflow density", range::positive(), !ic, "<initial.rho0>"});
    k.real(u0, {"u0", "inflow speed", range::positive(), !ic, "<initial.u0>"});
    k.point(centre, {"centre", "implosion centre", {}, !ic, "<initial.centre>"});
  }
};

class Noh final : public Reference {
 public:
  static constexpr std::string_view name = "noh";
  using Params = NohParams;
  /// Throws Error for a dimension outside 1..3, gamma <= 1, rho0 or u0 <= 0, or a non-finite
  /// centre.
  explicit Noh(const NohParams& params);

  /// At t = 0 the initial state (at the centre itself: rho0 at rest).
  FlowState at(const Point& x, double t) const override;
  double jump_distance(const Point& x, double t) const override;

  /// Shock radius u0 (gamma - 1) t / 2.
  double shock_radius(double t) const;
  /// The state behind the shock (rest, uniform).
  FlowState post_shock() const;

 private:
  NohParams params_;
};

}  // namespace hydro::reference
