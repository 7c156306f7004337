// `hydro riemann`: one Riemann problem of an ideal gas, solved by a solver chosen by name
// (the seed's Riemann mode, main-riemann.c).
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "solver/error.hpp"
#include "solver/riemann/riemann.hpp"
#include "verification/commands.hpp"
#include "verification/riemann_state_text.hpp"

namespace hydro::commands {
namespace {

struct RiemannOptions {
  std::string left, right;
  std::string gamma = "1.6666666666666667";
  std::string solver = "exact";
  std::string x0, t, points, xmin, xmax;  ///< empty: not given
};

std::string_view wave_name(riemann::Wave w) {
  switch (w) {
    case riemann::Wave::shock:
      return "shock";
    case riemann::Wave::rarefaction:
      return "rarefaction";
    case riemann::Wave::vacuum:
      return "vacuum";
  }
  return "?";
}

nlohmann::json star_json(const std::string& solver, double gamma, const riemann::Star& s) {
  nlohmann::json out{{"solver", solver},
                     {"gamma", gamma},
                     {"p_star", s.p},
                     {"u_star", s.u},
                     {"rho_star_left", s.rho_left},
                     {"rho_star_right", s.rho_right},
                     {"vacuum", s.vacuum}};
  if (solver == "exact") {
    // A shock has head == tail == its speed; a rarefaction fans from head to tail.
    out["left_wave"] = {{"type", wave_name(s.left)}, {"head", s.left_head}, {"tail", s.left_tail}};
    out["right_wave"] = {
        {"type", wave_name(s.right)}, {"head", s.right_head}, {"tail", s.right_tail}};
    out["iterations"] = s.iterations;
  }
  return out;
}

void run_riemann(const RiemannOptions& o) {
  const IdealGas gas{parse_number(o.gamma, "--gamma")};
  const std::string& solver = o.solver;
  // The solver's star state and its sample at xi, by name.
  const auto solve = [&](const riemann::State& l, const riemann::State& r) {
    return riemann::with_solver(solver, [&]<class R>() { return riemann::solve<R>(gas, l, r); });
  };
  const auto sample = [&](const riemann::State& l, const riemann::State& r,
                          const riemann::Star& star, double xi) {
    return riemann::with_solver(solver,
                                [&]<class R>() { return riemann::sample<R>(gas, l, r, star, xi); });
  };
  const riemann::State left = parse_state(o.left, "--left");
  const riemann::State right = parse_state(o.right, "--right");
  const bool sampling =
      !o.x0.empty() || !o.t.empty() || !o.points.empty() || !o.xmin.empty() || !o.xmax.empty();
  if (!sampling) {
    const riemann::Star star = solve(left, right);
    std::cout << star_json(solver, gas.gamma, star).dump(2) << '\n';
    return;
  }
  if (o.x0.empty() || o.t.empty() || o.points.empty())
    throw Error("riemann: sampling needs all of --x0, --t and --points (--xmin, --xmax optional)");
  const double x0 = parse_number(o.x0, "--x0"), t = parse_number(o.t, "--t");
  const double xmin = o.xmin.empty() ? 0.0 : parse_number(o.xmin, "--xmin");
  const double xmax = o.xmax.empty() ? 1.0 : parse_number(o.xmax, "--xmax");
  const double n_real = parse_number(o.points, "--points");
  if (!(t > 0)) throw Error("riemann: --t must be > 0, got " + o.t);
  if (!(xmax > xmin)) throw Error("riemann: need --xmax > --xmin");
  if (!(n_real >= 1) || n_real != std::floor(n_real) || n_real > 1e8)
    throw Error("riemann: --points must be an integer in [1, 1e8], got " + o.points);
  const auto n = static_cast<long>(n_real);
  const riemann::Star star = solve(left, right);
  // Cell centres of N equal cells on [xmin, xmax], as the seed's Riemann mode samples its
  // grid.
  std::cout << "# x rho u p e\n";
  const double dx = (xmax - xmin) / static_cast<double>(n);
  for (long i = 0; i < n; ++i) {
    const double x = xmin + (static_cast<double>(i) + 0.5) * dx;
    const riemann::State w = sample(left, right, star, (x - x0) / t).w;
    const double e = w.rho > 0 ? gas.internal_energy(w.rho, w.p) : 0.0;  // vacuum: e = 0
    std::printf("%.15g %.15g %.15g %.15g %.15g\n", x, w.rho, w.u, w.p, e);
  }
}

}  // namespace

void add_riemann(CLI::App& app, int& status) {
  auto opts = std::make_shared<RiemannOptions>();
  CLI::App* sub =
      app.add_subcommand("riemann",
                         "Solve one Riemann problem: the star state as JSON, or with --x0 --t "
                         "--points the solution sampled at time t as columns x rho u p e");
  sub->add_option("--left", opts->left, "left state RHO,U,P")->required();
  sub->add_option("--right", opts->right, "right state RHO,U,P")->required();
  sub->add_option("--gamma", opts->gamma, "adiabatic index (default 5/3)");
  sub->add_option("--solver", opts->solver, "exact|hllc|trrs|tsrs (default exact)");
  sub->add_option("--x0", opts->x0, "position of the initial discontinuity");
  sub->add_option("--t", opts->t, "time of the sample (> 0)");
  sub->add_option("--points", opts->points, "number of sample points (cell centres)");
  sub->add_option("--xmin", opts->xmin, "left end of the sampled interval (default 0)");
  sub->add_option("--xmax", opts->xmax, "right end of the sampled interval (default 1)");
  // A state the solver cannot solve (NumericalFailure) is bad input too: program::run.
  sub->callback([opts, &status] {
    run_riemann(*opts);
    status = 0;
  });
}

}  // namespace hydro::commands
