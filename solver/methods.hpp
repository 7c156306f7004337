#pragma once
// The methods of this build by name, for code that chooses or describes them without their
// implementations (the case loader, the sweep, results and reports): each method's family,
// description, the sweep axes it uses and the equations it solves. The families that own them
// are listed in families.hpp.
#include <array>
#include <span>
#include <string_view>

#include "solver/equations.hpp"

namespace hydro {

/// The sweep axes a method uses beside resolution and cfl; the others collapse to one point.
struct Axes {
  bool kernel = false;  ///< kernel and eta
  bool riemann = false;
  bool limiter = false;
};

struct MethodInfo {
  std::string_view name;         ///< the case-file and command-line name, e.g. "mfm"
  std::string_view family;       ///< the family that runs it (its case table of options)
  std::string_view description;  ///< one line
  Axes axes;
  Equations equations = Equations::euler;
  /// Starts from particles, so that an IC file's can seed it (initial.type = file, --ic).
  bool particles = false;
  /// The Courant number a sweep takes when it gives none, in 1D, 2D and 3D.
  std::array<double, 3> cfl{0.8, 0.8, 0.8};
};

/// Every method of every family, in the families' order, then those added by add_method.
std::span<const MethodInfo> methods();

/// Adds a method no family of this build runs (verify's external:NAME, an outside code run
/// by the harness): the loader, the sweep and the reports then know it; run_method refuses
/// it. Call before the sweep is expanded (the spans above are invalidated).
void add_method(const MethodInfo& info);

/// The method named `name`; Error "unknown method 'NAME' (known: ...)" otherwise.
const MethodInfo& method_info(std::string_view name);

/// The names of every method, in the order of methods().
std::span<const std::string_view> method_names();

}  // namespace hydro
