#pragma once
// The compared fields and the error norms of the harness.
#include "solver/names.hpp"

namespace hydro::verification {

/// Compared fields: density, velocity along the first axis, pressure, the azimuthal velocity
/// about compare.centre in the x-y plane, the advected scalar q, and `growth`, the rate of
/// ln(measure) of the case's [series] (one number per run, its error |rate - reference rate|
/// in every norm).
enum class Field { rho, u, p, vphi, q, growth };
inline constexpr NameTable<Field, 6> field_names{{{"rho", Field::rho},
                                                  {"u", Field::u},
                                                  {"p", Field::p},
                                                  {"vphi", Field::vphi},
                                                  {"q", Field::q},
                                                  {"growth", Field::growth}}};

/// Whether a field is measured per element (all but growth).
inline bool per_element(Field f) {
  return f != Field::growth;
}

enum class Norm { L1, L2, Linf };
inline constexpr NameTable<Norm, 3> norm_names{
    {{"L1", Norm::L1}, {"L2", Norm::L2}, {"Linf", Norm::Linf}}};

}  // namespace hydro::verification
