#pragma once
// Reading a TOML file (a case file, a code description) within limits it must keep before it
// is parsed: toml11 parses nested arrays and inline tables by recursion, so thousands of `[`
// take seconds and tens of thousands overflow the stack. A case file is small and shallow;
// anything else is refused with its line.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <toml.hpp>

namespace hydro::verification {

/// Deepest nesting of arrays and inline tables a case file may use (cases use at most 3).
inline constexpr int max_toml_nesting = 16;
/// Largest case file, bytes.
inline constexpr std::size_t max_case_file_bytes = 1 << 20;

/// Where a text nests arrays or inline tables too deeply: its line and the key being assigned.
struct TooDeep {
  int line = 0;
  std::string key;
};

/// The first place where `text` nests arrays or inline tables deeper than max_toml_nesting
/// (brackets inside strings and comments do not count), if any.
std::optional<TooDeep> too_deep(const std::string& text);

/// The message for it: "arrays and inline tables nested deeper than 16 levels".
std::string too_deep_message();

/// The line of the first byte of `text` that is not UTF-8 (TOML's encoding) or is a NUL, if
/// any (toml11 mis-sizes strings on some invalid UTF-8 and throws std::length_error).
std::optional<int> not_utf8(const std::string& text);

/// The TOML file `path` (`what` it is, for "FILE: no such WHAT") parsed, after the checks
/// above and a size of at most max_case_file_bytes; its text in `text` if given. Error
/// "FILE[:LINE]: ..." for each problem.
toml::value read_toml_file(const std::filesystem::path& path, const std::string& what,
                           std::string* text = nullptr);

}  // namespace hydro::verification
