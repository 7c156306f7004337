#include "solver/keys.hpp"

#include <charconv>

namespace hydro::keys {
std::string number_text(double x) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  std::string s(buf, r.ptr);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

std::string Range::text() const {
  const bool low = !std::isinf(lo), high = !std::isinf(hi);
  if (low && high)
    return std::string(open_lo ? "(" : "[") + number_text(lo) + ", " + number_text(hi) +
           (open_hi ? ")" : "]");
  if (low) return (open_lo ? "> " : ">= ") + number_text(lo);
  if (high) return (open_hi ? "< " : "<= ") + number_text(hi);
  return "";
}

}  // namespace hydro::keys
