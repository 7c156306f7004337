// Fuzz target: `hydro riemann`'s option text and what the command does with it. The input is
// up to five lines: --left, --right (RHO,U,P), --gamma (empty: 5/3), --solver (empty: exact)
// and a sample point xi = (x - x0) / t (empty: none). The states go through the solver's star
// state and, with xi, its sample; hydro::Error (bad input) and hydro::NumericalFailure (the
// exact iteration not converging) are expected outcomes, a crash or UB is a finding.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "solver/error.hpp"
#include "solver/riemann/riemann.hpp"
#include "verification/riemann_state_text.hpp"

namespace {

volatile double sink;  ///< the results go here, so that no computation is optimised away

/// `text` split at '\n' into exactly `count` fields (missing ones empty, the last one keeps
/// any further newlines, so that it is still parsed and refused).
std::vector<std::string> fields(const std::string& text, std::size_t count) {
  std::vector<std::string> out{""};
  for (char c : text) {
    if (c == '\n' && out.size() < count)
      out.emplace_back();
    else
      out.back() += c;
  }
  out.resize(count);
  return out;
}

void run(const std::string& text) {
  using namespace hydro;
  const std::vector<std::string> f = fields(text, 5);
  const IdealGas gas{f[2].empty() ? 5.0 / 3.0 : commands::parse_number(f[2], "--gamma")};
  const std::string solver = f[3].empty() ? "exact" : f[3];
  const riemann::State left = commands::parse_state(f[0], "--left");
  const riemann::State right = commands::parse_state(f[1], "--right");
  riemann::with_solver(solver, [&]<class R>() {
    const riemann::Star star = riemann::solve<R>(gas, left, right);
    sink = star.p + star.u + star.rho_left + star.rho_right;
    if (!f[4].empty()) {
      const double xi = commands::parse_number(f[4], "xi");
      const riemann::State w = riemann::sample<R>(gas, left, right, star, xi).w;
      sink = w.rho > 0 ? gas.internal_energy(w.rho, w.p) : 0.0;  // as the command's column e
    }
    return 0;
  });
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    run(std::string(reinterpret_cast<const char*>(data), size));
  } catch (const hydro::Error&) {
  } catch (const hydro::NumericalFailure&) {
  }
  return 0;
}
