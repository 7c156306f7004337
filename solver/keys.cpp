#include "solver/keys.hpp"

#include <charconv>

namespace hydro::keys {
namespace {

/// x as TOML writes a float: the shortest text that reads back as x, with ".0" when it
/// would read as an integer ("1.0", "0.5", "1e-06").
std::string number(double x) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  std::string s(buf, r.ptr);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

}  // namespace

std::string Range::text() const {
  const bool low = !std::isinf(lo), high = !std::isinf(hi);
  if (low && high)
    return std::string(open_lo ? "(" : "[") + number(lo) + ", " + number(hi) +
           (open_hi ? ")" : "]");
  if (low) return (open_lo ? "> " : ">= ") + number(lo);
  if (high) return (open_hi ? "< " : "<= ") + number(hi);
  return "";
}

}  // namespace hydro::keys
