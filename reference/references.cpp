#include "reference/references.hpp"

#include <type_traits>

namespace hydro::reference {
namespace {

/// The reference type of the list whose Params is P.
template <class P, class... Rs>
std::unique_ptr<Reference> build(const P& params, TypeList<Rs...>) {
  std::unique_ptr<Reference> out;
  (
      [&] {
        if constexpr (std::is_same_v<P, typename Rs::Params>) out = std::make_unique<Rs>(params);
      }(),
      ...);
  return out;
}

}  // namespace

std::unique_ptr<Reference> make_reference(const ReferenceParams& params) {
  return std::visit([](const auto& p) { return build(p, AllReferences{}); }, params);
}

}  // namespace hydro::reference
