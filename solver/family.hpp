#pragma once
// What a method family declares, once (families.hpp lists them): a family is the methods
// that share one implementation and its options. A family type F has
//   static constexpr std::string_view name;         its name, and the case table of its
//                                                   options ([sph], [meshless])
//   static constexpr std::string_view description;
//   static constexpr std::array<MethodInfo, N> methods;  its methods (methods.hpp)
//   static constexpr std::array<double, 3> bytes_per_element;  peak memory per cell or
//                                                   particle in 1D, 2D, 3D, measured: the
//                                                   runner refuses a run that would not fit
//   static constexpr double min_elements_for_threads;  smaller runs use one thread (no
//                                                   OpenMP region): measured where threads pay
//   using Options = ...;                            a struct with keys(k) (solver/keys.hpp);
//                                                   NoOptions when it has none
//   static RunResult run(const RunConfig& config);  runs config.choice.method, one of its
//                                                   methods, with family_options<Options>
// The case loader reads [name] with Options::keys, the sweep gives every run of the family
// those options, and the runner calls run: nothing outside the family switches on its
// methods.
#include <any>
#include <string>

#include "solver/error.hpp"

#include "solver/method.hpp"
#include "solver/methods.hpp"

namespace hydro {

/// The options of a family without any.
struct NoOptions {
  template <class K>
  void keys(K&) {}
};

/// Error unless `choice` names one of family F's methods (F::run's first check).
template <class F>
void check_family_method(const MethodChoice& choice) {
  for (const MethodInfo& m : F::methods)
    if (m.name == choice.method) return;
  throw Error(std::string(F::name) + ": method '" + choice.method + "' is not one of its methods");
}

/// The family options a run carries (MethodChoice::options), or the defaults when it carries
/// none. Error when it carries another family's.
template <class O>
O family_options(const MethodChoice& choice) {
  if (!choice.options.has_value()) return O{};
  if (const O* o = std::any_cast<O>(&choice.options)) return *o;
  throw Error("method '" + choice.method + "' was given the options of another family");
}

/// The same for writing: the defaults are stored first when the run carries none.
template <class O>
O& family_options(MethodChoice& choice) {
  if (!choice.options.has_value()) choice.options = O{};
  if (O* o = std::any_cast<O>(&choice.options)) return *o;
  throw Error("method '" + choice.method + "' was given the options of another family");
}

}  // namespace hydro
