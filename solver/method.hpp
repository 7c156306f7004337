#pragma once
// One sweep point: the method and its parameters, and the safety limits of a run.
#include <string>
#include "solver/meshless/options.hpp"
#include "solver/names.hpp"
#include "solver/sph/options.hpp"

namespace hydro {

enum class Method {
  sph,
  mfv,
  mfm,
  grid_godunov,
  grid_waf,
  grid_muscl,
  advection_pwconst,
  advection_pwlin,
  advection_waf
};
inline constexpr NameTable<Method, 9> method_names{
    {{"sph", Method::sph},
     {"mfv", Method::mfv},
     {"mfm", Method::mfm},
     {"grid-godunov", Method::grid_godunov},
     {"grid-waf", Method::grid_waf},
     {"grid-muscl", Method::grid_muscl},
     {"advection-pwconst", Method::advection_pwconst},
     {"advection-pwlin", Method::advection_pwlin},
     {"advection-waf", Method::advection_waf}}};

/// One sweep point: the method and its parameters.
struct MethodChoice {
  Method method = Method::grid_muscl;
  std::string riemann = "hllc";     ///< riemann/riemann.hpp AllSolvers
  std::string limiter = "vanleer";  ///< reconstruction/limiters.hpp AllLimiters
  std::string kernel = "cubic-spline";
  double eta = 1.2348;
  int resolution = 100;  ///< cells or particles along the first axis
  double cfl = 0.8;
  SphOptions sph;            ///< used by Method::sph only
  MeshlessOptions meshless;  ///< used by Method::mfv and Method::mfm only
};

/// Safety limits of one run, so that no run hangs.
struct RunLimits {
  long max_steps = 10'000'000;
  double wall_seconds = 600;
  double min_dt_fraction = 1e-8;  ///< dt below this fraction of the first dt is a collapse
};

}  // namespace hydro
