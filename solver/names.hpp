#pragma once
// Run-time names of enumerated choices (solvers, limiters, boundaries...). Each choice keeps
// one table of {name, value}; parsing an unknown name is an Error that lists the known ones.
#include <algorithm>
#include <array>
#include <cctype>
#include <string>
#include <string_view>
#include <utility>

#include "solver/error.hpp"

namespace hydro {

template <class E, std::size_t N>
using NameTable = std::array<std::pair<std::string_view, E>, N>;

/// Whether `name` can name a file or folder of ours as it is (a case, an outside code, a
/// label): [A-Za-z0-9._-]+, and not "." or "..".
inline bool is_plain_name(std::string_view name) {
  const auto allowed = [](char ch) {
    return std::isalnum(static_cast<unsigned char>(ch)) || ch == '.' || ch == '_' || ch == '-';
  };
  return !name.empty() && name != "." && name != ".." &&
         std::all_of(name.begin(), name.end(), allowed);
}

/// The names of a table, comma separated, for error messages and --help.
template <class E, std::size_t N>
std::string known_names(const NameTable<E, N>& table) {
  std::string out;
  for (const auto& [name, value] : table) {
    if (!out.empty()) out += ", ";
    out += name;
  }
  return out;
}

/// The value named `name`; `what` says which choice it is ("riemann solver").
template <class E, std::size_t N>
E parse_name(const NameTable<E, N>& table, std::string_view name, std::string_view what) {
  for (const auto& [n, value] : table)
    if (n == name) return value;
  throw Error("unknown " + std::string(what) + " '" + std::string(name) +
              "' (known: " + known_names(table) + ")");
}

/// The name of `value` in `table`.
template <class E, std::size_t N>
std::string_view name_of(const NameTable<E, N>& table, E value) {
  for (const auto& [n, v] : table)
    if (v == value) return n;
  return "?";
}

}  // namespace hydro
