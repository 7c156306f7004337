#pragma once
// The parameters of the SPH scheme (case keys sph.*).
#include "solver/keys.hpp"
#include "solver/names.hpp"

namespace hydro {

enum class ViscositySwitch { none, morris_monaghan };
inline constexpr NameTable<ViscositySwitch, 2> viscosity_switch_names{
    {{"none", ViscositySwitch::none}, {"morris-monaghan", ViscositySwitch::morris_monaghan}}};

/// Parameters of the SPH scheme (case keys `sph.*`). Artificial viscosity in the
/// signal-velocity form Pi_ij = -alpha_ij v_sig w_ij / (rho_i + rho_j), v_sig = c_i + c_j -
/// beta w_ij, w_ij = min(v_ij . r_ij / r, 0) (Monaghan 1997; Price 2012, sect. 4.2), where
/// alpha = 1, beta = 2 is the common fixed-alpha choice (Price 2012, sect. 4.2).
struct SphOptions {
  double alpha = 1;     ///< AV alpha: fixed, or the ceiling of the time-dependent alpha
  double beta = 2;      ///< AV beta (the quadratic, shock-penetration term)
  bool balsara = true;  ///< Balsara 1995 shear switch (2D and 3D only; 1D has no shear)
  ViscositySwitch alpha_switch = ViscositySwitch::none;
  double alpha_min = 0.1;    ///< Morris & Monaghan 1997: floor of alpha
  double alpha_decay = 0.1;  ///< Morris & Monaghan 1997: tau = h / (alpha_decay c)
  double conduction = 0;     ///< artificial conduction alpha_u (Price 2008); 0 = off

  template <class K>
  void keys(K& k) {
    k.real(alpha, {"alpha", "artificial viscosity alpha (the ceiling of a time-dependent alpha)",
                   range::at_least(0)});
    k.real(beta, {"beta", "the quadratic viscosity term beta (Monaghan 1997)", range::at_least(0)});
    k.boolean(balsara, {"balsara", "Balsara 1995 shear switch (2D and 3D)"});
    k.choice(alpha_switch, viscosity_switch_names,
             {"alpha_switch", "time-dependent alpha", {}, false, {}, "viscosity switch"});
    k.real(alpha_min,
           {"alpha_min", "morris-monaghan floor of alpha, <= sph.alpha", range::at_least(0)});
    k.check(alpha_switch == ViscositySwitch::none || alpha_min <= alpha, "alpha_min",
            "must be <= sph.alpha (the ceiling of the morris-monaghan alpha)");
    k.real(alpha_decay,
           {"alpha_decay", "morris-monaghan decay, tau = h / (alpha_decay c)", range::positive()});
    k.real(conduction, {"conduction", "artificial conduction alpha_u (Price 2008); 0 is off",
                        range::at_least(0)});
  }
};

}  // namespace hydro
