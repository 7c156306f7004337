#pragma once
// The table of every case key, generated from the same declarations the loader reads
// (solver/keys.hpp): printed by `verify --show`, and the set of documented keys that tells
// an unknown key from one this case does not use.
#include <set>
#include <string>
#include <vector>

namespace hydro::verification {

struct KeyRow {
  std::string key;            ///< dotted, e.g. "initial.rho0" or "sweep.METHOD.kernel"
  std::string when;           ///< the condition it exists under ("initial.type = sedov"), or ""
  std::string default_value;  ///< TOML text, "required", or "<...>" for a computed default
  std::string meaning;        ///< with its range and names
};

/// Every key of every case type, scene, reference and method family.
const std::vector<KeyRow>& key_table();

/// The dotted keys of key_table().
const std::set<std::string>& documented_keys();

/// key_table() as text: one "# key = default  -- meaning" line per key, grouped by condition.
std::string key_table_text();

/// The names a case can use, list by list: methods (with their family, the axes they use and
/// their equations), kernels, Riemann solvers, limiters, scenes (initial.type) and
/// references (reference.type), one "# kind: name  -- what" line each.
std::string names_text();

}  // namespace hydro::verification
