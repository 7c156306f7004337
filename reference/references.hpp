#pragma once
// The reference list: every exact or analytic solution a case can name (reference.type), each
// a Reference type with a static `name`, its parameter struct `Params` (whose keys() reads
// the case keys reference.*, defaulting to the scene's initial condition) and a constructor
// from it. The harness adds "none" and "converged-grid" (a fine grid run of our own,
// verification/converged.hpp). A new reference: its header and one entry here.
#include <memory>
#include <string_view>
#include <utility>
#include <variant>

#include "reference/advected_profile.hpp"
#include "reference/gresho.hpp"
#include "reference/noh.hpp"
#include "reference/reference.hpp"
#include "reference/riemann_reference.hpp"
#include "reference/sedov.hpp"
#include "reference/sound_wave.hpp"
#include "reference/source_scenes.hpp"
#include "solver/choices.hpp"

namespace hydro::reference {

using AllReferences = TypeList<RiemannReference, Sedov, Noh, SoundWave, Gresho,
                               ConstantAcceleration, HydrostaticAtmosphere, AdvectedProfile>;

template <class List>
struct ParamsOf;
template <class... Rs>
struct ParamsOf<TypeList<Rs...>> {
  using type = std::variant<typename Rs::Params...>;
};
/// The parameters of any reference of the list.
using ReferenceParams = ParamsOf<AllReferences>::type;

/// The names of every reference of the list, in order.
constexpr auto reference_names() {
  return names_of(AllReferences{});
}

/// Calls f.template operator()<R>() for the reference R named `name`; Error otherwise.
template <class F>
decltype(auto) with_reference(std::string_view name, F&& f) {
  return with_choice(AllReferences{}, name, "reference", std::forward<F>(f));
}

/// The reference that `params` describe; its constructor's Errors pass through.
std::unique_ptr<Reference> make_reference(const ReferenceParams& params);

}  // namespace hydro::reference
