#pragma once
// The family list: every method family of this build (family.hpp says what one declares).
// A new family: its folder with its Family type and one entry here.
#include <utility>

#include "solver/choices.hpp"
#include "solver/grid/grid.hpp"
#include "solver/meshless/meshless.hpp"
#include "solver/sph/sph.hpp"

namespace hydro {

using AllFamilies = TypeList<sph::Family, meshless::Family, grid::Family>;

/// Calls f.template operator()<F>() for every family F, in list order.
template <class Fn>
void for_each_family(Fn&& f) {
  for_each_choice(AllFamilies{}, std::forward<Fn>(f));
}

/// Runs config.choice.method by its family; Error for an unknown method.
RunResult run_method(const RunConfig& config);

}  // namespace hydro
