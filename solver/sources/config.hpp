#pragma once
// The external accelerations a scene names (case keys sources.*; seed section 10.1) and the
// integrators of their source step; sources.hpp applies them.
#include <array>
#include "solver/keys.hpp"
#include "solver/names.hpp"

namespace hydro {

enum class SourceType { none, constant, radial };
inline constexpr NameTable<SourceType, 3> source_names{{{"none", SourceType::none},
                                                        {"constant", SourceType::constant},
                                                        {"radial", SourceType::radial}}};

enum class Integrator { rk2, rk4 };
inline constexpr NameTable<Integrator, 2> integrator_names{
    {{"rk2", Integrator::rk2}, {"rk4", Integrator::rk4}}};

/// External accelerations (seed section 10.1).
struct Sources {
  SourceType type = SourceType::none;
  std::array<double, 3> acceleration{0, 0, 0};  ///< constant
  double radial = 0;  ///< magnitude, from the box centre, positive outwards
  Integrator integrator = Integrator::rk2;

  template <class K>
  void keys(K& k) {
    k.choice(type, source_names, {"type", "the acceleration field", {}, false, {}, "source"});
    if (k.applies(type == SourceType::constant))
      k.point(acceleration, {"acceleration", "constant: acceleration, one number or one per axis"});
    if (k.applies(type == SourceType::radial))
      k.real(radial, {"radial", "radial: magnitude from the box centre, > 0 outwards"});
    if (k.applies(type != SourceType::none))
      // Both are exact here: the step holds x, so a(x) is constant and U(t) is quadratic.
      k.choice(integrator, integrator_names,
               {"integrator",
                "the source step's integrator; for these fields both are exact (x is held in "
                "the step) and the results agree to round-off"});
  }
};

}  // namespace hydro
