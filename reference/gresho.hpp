#pragma once
// The Gresho-Chan vortex (Gresho & Chan 1990; the form of Liska & Wendroff 2003, section
// 4.4, and Springel 2010, section 8.3): a steady 2D rotation in the x-y plane about `centre`
// whose centrifugal force balances the pressure gradient, dp/dr = rho v_phi^2 / r:
//   v_phi = 5 r (r < 0.2), 2 - 5 r (0.2 <= r < 0.4), 0 beyond;
//   p = p0 + rho0 * 12.5 r^2                           (r < 0.2)
//       p0 + rho0 * (4 + 12.5 r^2 - 20 r + 4 ln(5 r))  (0.2 <= r < 0.4)
//       p0 + rho0 * (-2 + 4 ln 2)                      (r >= 0.4),
// rho = rho0 (the standard problem: rho0 = 1, p0 = 5), optionally carried by a uniform
// velocity. In a periodic box the centre moves with it and wraps around.
#include <variant>

#include "reference/reference.hpp"
#include "solver/ic/scenes/gresho.hpp"
#include "solver/scene.hpp"

namespace hydro::reference {

struct GreshoParams {
  double rho0 = 1;
  double p0 = 5;                          ///< pressure at the centre
  Point centre{0.5, 0.5, 0};              ///< at t = 0
  std::array<double, 2> advection{0, 0};  ///< uniform velocity added in x, y
  bool periodic = true;                   ///< wrap the centre in box (x, y)
  std::array<double, 2> box{1, 1};        ///< box lengths; periodic needs both >= 0.8

  /// Case keys reference.*: box and periodicity the scene's; the rest default to a gresho
  /// initial condition's.
  template <class K>
  void keys(K& k) {
    const auto& s = k.scene();
    k.check(s.dimension == 2, "type", "gresho needs dimension = 2");
    k.set_default(box, std::array<double, 2>{s.box[0], s.box[1]});
    k.set_default(periodic,
                  s.boundary[0][0] == Boundary::periodic && s.boundary[1][0] == Boundary::periodic);
    const GreshoIC* ic = std::get_if<GreshoIC>(&s.initial);
    if (ic) k.set_default(rho0, ic->rho0), k.set_default(p0, ic->p0);
    if (ic) k.set_default(centre, ic->centre);
    k.real(rho0, {"rho0", "density (periodic, box from scene)", range::positive(), !ic,
                  "<initial.rho0>"});
    k.real(p0, {"p0", "central pressure", range::positive(), !ic, "<initial.p0>"});
    k.point(centre, {"centre", "vortex centre at t = 0", {}, !ic, "<initial.centre>"});
  }
};

class Gresho final : public Reference {
 public:
  static constexpr std::string_view name = "gresho";
  using Params = GreshoParams;
  /// Throws Error for rho0 <= 0, p - p0 making the pressure non-positive somewhere (p0 <= 0),
  /// non-finite centre or advection, or a periodic box smaller than the vortex (0.8).
  explicit Gresho(const GreshoParams& params);

  FlowState at(const Point& x, double t) const override;
  /// Continuous everywhere: infinity.
  double jump_distance(const Point& x, double t) const override;

  /// The profiles in the vortex's frame: azimuthal velocity and pressure at radius r >= 0.
  static double v_phi(double r);
  double pressure(double r) const;

 private:
  GreshoParams params_;
};

}  // namespace hydro::reference
