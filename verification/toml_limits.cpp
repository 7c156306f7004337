#include "verification/toml_limits.hpp"

#include <fstream>
#include <sstream>

#include "solver/error.hpp"

namespace hydro::verification {

namespace {

std::string trimmed(const std::string& s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string::npos) return "";
  return s.substr(first, s.find_last_not_of(" \t") - first + 1);
}

/// The first line of a toml11 message, without its "[error]" prefix.
std::string first_line(std::string s) {
  s = s.substr(0, s.find('\n'));
  if (s.starts_with("[error] ")) s = s.substr(8);
  return s;
}

}  // namespace

std::optional<TooDeep> too_deep(const std::string& text) {
  int depth = 0, line = 1;
  std::string key;         // the key of the value being read (text before '=' at depth 0)
  std::string line_start;  // text of the current line so far, at depth 0
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      line_start.clear();
      continue;
    }
    if (c == '#') {  // a comment runs to the end of the line
      while (i + 1 < text.size() && text[i + 1] != '\n') ++i;
      continue;
    }
    if (c == '"' || c == '\'') {  // a string, basic or literal, single- or multi-line
      const std::string quote =
          text.compare(i, 3, std::string(3, c)) == 0 ? std::string(3, c) : std::string(1, c);
      for (i += quote.size(); i < text.size(); ++i) {
        if (text[i] == '\n') ++line;
        if (c == '"' && text[i] == '\\') {
          ++i;
          continue;
        }
        if (text.compare(i, quote.size(), quote) == 0) {
          i += quote.size() - 1;
          break;
        }
      }
      continue;
    }
    if (depth == 0 && c == '=') key = trimmed(line_start);
    if (depth == 0) line_start += c;
    if (c == '[' || c == '{') {
      if (++depth > max_toml_nesting) return TooDeep{line, key};
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return std::nullopt;
}

std::string too_deep_message() {
  return "arrays and inline tables nested deeper than " + std::to_string(max_toml_nesting) +
         " levels";
}

std::optional<int> not_utf8(const std::string& text) {
  int line = 1;
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == '\n') ++line;
    if (c == 0) return line;
    // The length of the sequence from its lead byte, and the smallest code point it may hold.
    const std::size_t n = c < 0x80           ? 1
                          : (c >> 5) == 0x6  ? 2
                          : (c >> 4) == 0xe  ? 3
                          : (c >> 3) == 0x1e ? 4
                                             : 0;
    if (n == 0 || i + n > text.size()) return line;
    unsigned long code = n == 1 ? c : c & (0x7f >> n);
    for (std::size_t k = 1; k < n; ++k) {
      const auto b = static_cast<unsigned char>(text[i + k]);
      if ((b >> 6) != 0x2) return line;
      code = code << 6 | (b & 0x3f);
    }
    static constexpr unsigned long smallest[5] = {0, 0, 0x80, 0x800, 0x10000};
    if (code < smallest[n] || code > 0x10ffff || (code >= 0xd800 && code <= 0xdfff)) return line;
    i += n;
  }
  return std::nullopt;
}

toml::value read_toml_file(const std::filesystem::path& path, const std::string& what,
                           std::string* text_out) {
  const std::string file = path.string();
  if (!std::filesystem::is_regular_file(path)) throw Error(file + ": no such " + what);
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) throw Error(file + ": cannot read: " + ec.message());
  if (size > max_case_file_bytes)
    throw Error(file + ": larger than " + std::to_string(max_case_file_bytes) + " bytes");
  std::ifstream in(path, std::ios::binary);
  std::string text(static_cast<std::size_t>(size), '\0');  // sized by the file, not the limit
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad()) throw Error(file + ": cannot read");
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (const auto line = not_utf8(text))
    throw Error(file + ":" + std::to_string(*line) + ": not UTF-8 text (or a NUL byte)");
  if (const auto deep = too_deep(text))
    throw Error(file + ":" + std::to_string(deep->line) + ": key '" + deep->key +
                "': " + too_deep_message());
  toml::value root;
  try {
    std::istringstream is(text);
    root = toml::parse(is, file);
  } catch (const toml::syntax_error& e) {
    throw Error(file + ":" + std::to_string(e.location().line()) +
                ": malformed TOML: " + first_line(e.what()));
  } catch (const std::exception& e) {
    throw Error(file + ": cannot read: " + first_line(e.what()));
  }
  if (text_out) *text_out = std::move(text);
  return root;
}

}  // namespace hydro::verification
