#pragma once
// The text of `hydro riemann`'s options: a finite number, and a state RHO,U,P.
#include <string>

#include "solver/riemann/state.hpp"

namespace hydro::commands {

/// The whole of `text` as a finite double; Error naming the option `what` otherwise.
double parse_number(const std::string& text, const std::string& what);

/// A state written RHO,U,P (three parse_number fields); Error naming `what` otherwise.
riemann::State parse_state(const std::string& text, const std::string& what);

}  // namespace hydro::commands
