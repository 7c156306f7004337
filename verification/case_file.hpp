#pragma once
// Case files: finding them and loading one into a Case (case.hpp). Every key is validated
// by the declaration of the section it belongs to (unknown key, wrong type, out-of-range
// value, unknown name: hydro::Error "FILE:LINE: key 'a.b': ..."); the defaults are the
// declarations' (key_table.hpp prints them).
#include <filesystem>
#include <string>
#include <vector>

#include "verification/case.hpp"

namespace hydro::verification {

/// Loads and validates the case file `path`; each `sets` entry "dotted.key=value" overrides
/// or adds one key before validation (its value is parsed as TOML, else taken as a string).
Case load_case(const std::filesystem::path& path, const std::vector<std::string>& sets = {});

/// The folders searched for cases by name: HYDRO_SOURCE_DIR/cases, then a `cases` folder
/// above the executable `argv0` (the source tree it was built from).
std::vector<std::filesystem::path> case_folders(const std::filesystem::path& argv0 = {});

/// The case file named `name_or_path`: an existing path, else NAME.toml in case_folders().
/// Throws Error listing the known cases when there is none.
std::filesystem::path find_case(const std::string& name_or_path,
                                const std::filesystem::path& argv0 = {});

/// The case files `name` stands for: a path or NAME.toml as find_case, else the family
/// NAME-*.toml of the first case folder (sorted); Error as find_case when there is none.
std::vector<std::filesystem::path> find_cases(const std::string& name,
                                              const std::filesystem::path& argv0 = {});

/// The case files of the first case folder, sorted by name.
std::vector<std::filesystem::path> list_cases(const std::filesystem::path& argv0 = {});

/// The resolved case as `key = value` lines, then the table of keys and defaults.
std::string show_case(const Case& c);

}  // namespace hydro::verification
