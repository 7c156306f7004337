#pragma once
// Choices made by name at run time but compiled as types: a list of types, each with a static
// `name`, and one dispatch that turns a name into a call of a template with the named type,
// so that a scheme is written once as a template over its choices and picked once per run:
// nothing is switched per interaction. Kernels, Riemann solvers and limiters are such lists;
// adding one is its type plus one entry in its list.
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>

#include "solver/error.hpp"

namespace hydro {

template <class... Ts>
struct TypeList {
  static constexpr std::size_t size = sizeof...(Ts);
};

/// The names of a list's types, in list order.
template <class... Ts>
constexpr std::array<std::string_view, sizeof...(Ts)> names_of(TypeList<Ts...>) {
  return {Ts::name...};
}

/// Names comma separated, for messages and --help (any range of string-like names).
template <class Names>
std::string joined(const Names& names) {
  std::string out;
  for (const auto& n : names) {
    if (!out.empty()) out += ", ";
    out += std::string_view(n);
  }
  return out;
}

/// Calls f.template operator()<T>() for the type T of `list` named `name` and returns its
/// result; an unknown name is an Error "unknown WHAT 'NAME' (known: ...)".
template <class... Ts, class F>
decltype(auto) with_choice(TypeList<Ts...> list, std::string_view name, std::string_view what,
                           F&& f) {
  using R = std::common_type_t<decltype(f.template operator()<Ts>())...>;
  static_assert((std::is_same_v<R, decltype(f.template operator()<Ts>())> && ...),
                "with_choice: the callable must return the same type for every choice");
  const auto unknown = [&] {
    return Error("unknown " + std::string(what) + " '" + std::string(name) +
                 "' (known: " + joined(names_of(list)) + ")");
  };
  if constexpr (std::is_void_v<R>) {
    const bool found = ((name == Ts::name ? (f.template operator()<Ts>(), true) : false) || ...);
    if (!found) throw unknown();
  } else {
    static_assert(!std::is_reference_v<R>, "with_choice: return a value, not a reference");
    std::optional<R> out;
    const bool found =
        ((name == Ts::name ? (out.emplace(f.template operator()<Ts>()), true) : false) || ...);
    if (!found) throw unknown();
    R result = std::move(*out);
    return result;  // by value: decltype(auto) of a named local is R
  }
}

/// Calls f.template operator()<T>() for every type of the list, in order.
template <class... Ts, class F>
void for_each_choice(TypeList<Ts...>, F&& f) {
  (f.template operator()<Ts>(), ...);
}

/// Calls f.template operator()<Dim>() for dim in {1, 2, 3}; any other dimension is an Error.
template <class F>
decltype(auto) with_dimension(int dim, F&& f) {
  switch (dim) {
    case 1:
      return f.template operator()<1>();
    case 2:
      return f.template operator()<2>();
    case 3:
      return f.template operator()<3>();
    default:
      throw Error("dimension " + std::to_string(dim) + " is not 1, 2 or 3");
  }
}

}  // namespace hydro
