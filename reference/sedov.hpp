#pragma once
// The Sedov-Taylor point explosion in a uniform cold gas (density rho0, zero pressure) in
// planar (dimension 1), cylindrical (2) and spherical (3) geometry, for any gamma > 1 of the
// standard case and the singular case gamma = 7 in spherical geometry, computed as Kamm &
// Timmes 2007 ("On efficient generation of numerically robust Sedov solutions",
// LA-UR-07-2849) describe for omega = 0: the closed-form similarity solution of Kamm 2000
// (LA-UR-00-6055, eqs. 29-47; Book 1994 eqs. 23-25 at gamma = 2), the energy integrals J1,
// J2 by GSL quadrature, and the shock radius r_s = (E t^2 / (alpha rho0))^(1/(j+2)).
//
// Energy convention (Kamm & Timmes): E is the blast energy per unit area on ONE side of the
// plane x = centre in 1D (a symmetric planar blast holds 2E), per unit length of the axis in
// 2D, and the total in 3D.
#include <variant>

#include "reference/reference.hpp"
#include "solver/ic/scenes/sedov.hpp"

namespace hydro::reference {

struct SedovParams {
  int dimension = 3;      ///< 1 planar, 2 cylindrical, 3 spherical
  double gamma = 1.4;     ///< > 1; spherical: <= 7 (above is the vacuum case, not provided)
  double energy = 1;      ///< E (see the convention above)
  double rho0 = 1;        ///< background density
  Point centre{0, 0, 0};  ///< the explosion's point (line in 2D, plane in 1D)

  /// Case keys reference.*: dimension and gamma the scene's; the rest default to a sedov
  /// initial condition's.
  template <class K>
  void keys(K& k) {
    const auto& s = k.scene();
    k.set_default(dimension, s.dimension);
    k.set_default(gamma, s.gamma);
    const SedovIC* ic = std::get_if<SedovIC>(&s.initial);
    if (ic) k.set_default(energy, ic->energy), k.set_default(rho0, ic->rho0);
    if (ic) k.set_default(centre, ic->centre);
    k.real(energy, {"energy", "E", range::positive(), !ic, "<initial.energy>"});
    k.real(rho0, {"rho0", "background density", range::positive(), !ic, "<initial.rho0>"});
    k.point(centre, {"centre", "blast centre", {}, !ic, "<initial.centre>"});
  }
};

/// The similarity functions at lambda = r / r_s (Kamm 2000 eqs. 38-41): V, and f, g, h with
/// u = u_2 f, rho = rho_2 g, p = p_2 h in terms of the post-shock values.
struct SedovSimilarity {
  double v = 0, f = 0, g = 0, h = 0;
};

class Sedov final : public Reference {
 public:
  static constexpr std::string_view name = "sedov";
  using Params = SedovParams;
  /// Throws Error for a bad dimension, gamma <= 1, spherical gamma > 7, energy or rho0 <= 0, a
  /// non-finite centre, or (NumericalFailure) a quadrature that does not converge.
  explicit Sedov(const SedovParams& params);

  FlowState at(const Point& x, double t) const override;
  double jump_distance(const Point& x, double t) const override;

  /// The energy integrals of Kamm & Timmes (their Table 4 columns J1, J2) and alpha =
  /// E / (rho0 r_s^(j+2) / t^2): 0.5 J1 + J2/(g-1) planar, (j-1) pi (J1 + 2 J2/(g-1)) otherwise.
  double j1() const { return j1_; }
  double j2() const { return j2_; }
  double alpha() const { return alpha_; }
  /// r_s(t) = (E t^2 / (alpha rho0))^(1/(j+2)).
  double shock_radius(double t) const;
  /// dr_s/dt = 2 r_s / ((j+2) t) (infinite at t = 0).
  double shock_speed(double t) const;
  /// The similarity solution at lambda in [0, 1]; Error outside.
  SedovSimilarity similarity(double lambda) const;

 private:
  SedovParams params_;
  bool singular_ = false;  ///< gamma = 7, spherical: v_2 = v* (Kamm 2000 section 2.3.2)
  double j1_ = 0, j2_ = 0, alpha_ = 0;
};

}  // namespace hydro::reference
