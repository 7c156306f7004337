#include "verification/riemann_state_text.hpp"

#include <charconv>
#include <cmath>
#include <vector>

#include "solver/error.hpp"

namespace hydro::commands {

double parse_number(const std::string& text, const std::string& what) {
  double value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (text.empty() || ec != std::errc() || ptr != end || !std::isfinite(value))
    throw Error("riemann: " + what + ": '" + text + "' is not a finite number");
  return value;
}

riemann::State parse_state(const std::string& text, const std::string& what) {
  std::vector<std::string> parts{""};
  for (char c : text) {
    if (c == ',')
      parts.emplace_back();
    else
      parts.back() += c;
  }
  if (parts.size() != 3)
    throw Error("riemann: " + what + ": '" + text + "' is not RHO,U,P (three numbers)");
  return {parse_number(parts[0], what + " density"), parse_number(parts[1], what + " velocity"),
          parse_number(parts[2], what + " pressure")};
}

}  // namespace hydro::commands
