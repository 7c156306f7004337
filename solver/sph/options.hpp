#pragma once
// The parameters of the SPH scheme (case keys sph.*).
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
};

}  // namespace hydro
