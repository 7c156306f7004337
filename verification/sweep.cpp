#include "verification/sweep.hpp"

#include <algorithm>
#include <charconv>
#include <set>
#include <span>
#include <sstream>

#include "solver/kernels/by_name.hpp"
#include "solver/reconstruction/limiters.hpp"
#include "solver/riemann/riemann.hpp"
#include "verification/external.hpp"
#include "verification/fnv1a.hpp"
#include "verification/runner.hpp"

namespace hydro::verification {

namespace {

/// The entries of a comma-separated list given to `option`; an empty entry is an Error.
std::vector<std::string> split(const std::string& option, const std::string& list) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const auto comma = list.find(',', start);
    out.push_back(list.substr(start, comma == std::string::npos ? comma : comma - start));
    if (out.back().empty()) throw Error(option + ": empty entry in '" + list + "'");
    if (comma == std::string::npos) return out;
    start = comma + 1;
  }
}

/// The names of a comma-separated list, each one of `known`; "all" stands for every one.
std::vector<std::string> choices(const std::string& option, const std::string& list,
                                 std::span<const std::string_view> known, std::string_view what) {
  std::vector<std::string> out;
  for (const auto& name :
       list == "all" ? std::vector<std::string>(known.begin(), known.end()) : split(option, list)) {
    if (std::find(known.begin(), known.end(), name) == known.end()) {
      std::string names;
      for (auto n : known) names += std::string(n) + ", ";
      throw Error(option + ": unknown " + std::string(what) + " '" + name + "' (known: " + names +
                  "all)");
    }
    out.push_back(name);
  }
  return out;
}

std::string number(double x) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

template <class T>
std::vector<T> numbers(const std::string& option, const std::string& list, T lo, T hi) {
  const auto text = [](T x) {
    if constexpr (std::is_integral_v<T>)
      return std::to_string(x);
    else
      return number(x);
  };
  std::vector<T> out;
  for (const auto& s : split(option, list)) {
    T x{};
    const auto r = std::from_chars(s.data(), s.data() + s.size(), x);
    if (r.ec != std::errc() || r.ptr != s.data() + s.size() || !(x >= lo && x <= hi))
      throw Error(option + ": '" + s + "' is not a number in [" + text(lo) + ", " + text(hi) + "]");
    out.push_back(x);
  }
  return out;
}

void apply(SweepAxes& a, const SweepAxes& o) {
  replace_if_given(a.resolution, o.resolution);
  replace_if_given(a.method, o.method);
  replace_if_given(a.kernel, o.kernel);
  // eta and neighbours are one axis: an override giving either replaces both.
  if (!o.eta.empty() || !o.neighbours.empty()) {
    a.eta = o.eta;
    a.neighbours = o.neighbours;
  }
  replace_if_given(a.riemann, o.riemann);
  replace_if_given(a.limiter, o.limiter);
  replace_if_given(a.cfl, o.cfl);
}

}  // namespace

void parse_axis_option(SweepAxes& axes, const std::string& option, const std::string& list) {
  if (list.empty()) throw Error(option + ": empty list");
  if (option == "--methods" || option == "--method") {
    if (list == "all") throw Error(option + ": give the methods by name");
    // Outside codes are looked up beside the case file: expand() loads them.
    axes.method = split(option, list);
    for (const auto& m : axes.method)
      if (!is_external(m)) choices(option, m, method_names(), "method");
  } else if (option == "--kernels") {
    axes.kernel = choices(option, list, kernels::names(), "kernel");
  } else if (option == "--riemann") {
    axes.riemann = choices(option, list, riemann::solver_names(), "riemann solver");
  } else if (option == "--limiter") {
    axes.limiter = choices(option, list, reconstruction::limiter_names(), "limiter");
  } else if (option == "--resolutions") {
    axes.resolution = numbers<int>(option, list, 2, 100'000'000);
  } else if (option == "--eta") {
    axes.eta = numbers<double>(option, list, 1e-3, 1e3);
  } else if (option == "--neighbours") {
    axes.neighbours = numbers<double>(option, list, 1.0, 1e5);
    for (double n : axes.neighbours)
      if (n == 1.0)
        throw Error(option + ": a neighbour number must exceed 1 (the particle itself)");
  } else if (option == "--cfl") {
    axes.cfl = numbers<double>(option, list, 1e-6, 1.0);
  } else {
    throw Error("unknown sweep option " + option);
  }
}

std::vector<SweepPoint> expand(const Case& c, const SweepOverrides& overrides) {
  for (const std::string& m : overrides.axes.method)
    if (is_external(m)) use_external_code(m, c.file);
  SweepAxes general = c.sweep;
  if (overrides.quick) apply(general, c.quick);
  apply(general, overrides.axes);
  if (c.scene.particles) {  // initial.type = file (the case's checks hold for its own axes)
    for (const std::string& m : general.method)
      if (!method_info(m).particles)
        throw Error("--methods: method '" + m +
                    "' does not start from particles, and initial.type = file gives them");
    if (!overrides.axes.resolution.empty() && overrides.axes.resolution != c.sweep.resolution)
      throw Error("--resolutions: initial.type = file: its particles fix the resolution at " +
                  std::to_string(c.sweep.resolution.front()));
  }
  std::vector<SweepPoint> out;
  std::set<std::string> seen;
  const MethodChoice defaults;
  for (const std::string& m : general.method) {
    // The method's own axes replace the general ones; the command line replaces both.
    SweepAxes a = general;
    if (const auto it = c.sweep_of.find(m); it != c.sweep_of.end()) apply(a, it->second);
    if (const auto it = c.quick_of.find(m); overrides.quick && it != c.quick_of.end())
      apply(a, it->second);
    apply(a, overrides.axes);
    const Axes r = axes_of(m);
    const std::vector<std::string> kernel_axis = r.kernel ? a.kernel : std::vector{defaults.kernel};
    const std::vector<std::string> solvers = r.riemann ? a.riemann : std::vector{defaults.riemann};
    const std::vector<std::string> limiters = r.limiter ? a.limiter : std::vector{defaults.limiter};
    const MethodInfo& info = method_info(m);
    const auto options = c.options.find(info.family);
    // No cfl given: the method's own default for the dimension.
    const std::vector<double> cfls =
        a.cfl.empty() ? std::vector{info.cfl[c.scene.dimension - 1]} : a.cfl;
    for (const auto& k : kernel_axis) {
      // Neither eta nor neighbours given: each kernel's own default (a lattice density error
      // below 1e-3).
      const int dim = c.scene.dimension;
      std::vector<double> etas = a.eta;
      for (double n : a.neighbours)
        etas.push_back(kernels::eta_from_neighbours(dim, kernels::gamma_of(k, dim), n));
      if (etas.empty()) etas = {kernels::default_eta(k, dim)};
      if (!r.kernel) etas = {defaults.eta};
      for (double eta : etas)
        for (auto rs : solvers)
          for (auto lim : limiters)
            for (double cfl : cfls)
              for (int n : a.resolution) {
                MethodChoice ch{m, rs, lim, k, eta, n, cfl, {}};
                if (options != c.options.end()) ch.options = options->second;
                std::string id = run_id(c, ch);
                if (seen.insert(id).second) out.push_back({ch, std::move(id)});
              }
    }
  }
  return out;
}

std::string label(const MethodChoice& ch) {
  const Axes r = axes_of(ch.method);
  std::string s = ch.method;
  auto add = [&s](std::string_view part) {
    s += ' ';
    s += part;
  };
  if (r.kernel) add(ch.kernel), add("eta=" + number(ch.eta));
  if (r.riemann) add(ch.riemann);
  if (r.limiter) add(ch.limiter);
  add("cfl=" + number(ch.cfl));
  add("n=" + std::to_string(ch.resolution));
  return s;
}

std::string run_id(const Case& c, const MethodChoice& ch) {
  std::string text = "version=" HYDRO_VERSION "\n";
  for (const auto& [k, v] : c.resolved) {
    // The sweep, the expectations and the names do not change what a run computes.
    if (k == "name" || k == "description" || k.starts_with("sweep.") || k.starts_with("quick.") ||
        k.starts_with("expect."))
      continue;
    text += k + "=" + v + "\n";
  }
  text += "limits=" + number(c.limits.wall_seconds) + "," + std::to_string(c.limits.max_steps) +
          "," + number(c.limits.min_dt_fraction) + "\n";
  text += "choice=" + label(ch) + "\n";
  if (is_external(ch.method)) text += "code=" + external_code(ch.method).text + "\n";
  // The files' contents, not only their names: a changed file is a new run.
  if (c.scene.particles) text += "particles=" + state_hash(*c.scene.particles) + "\n";
  if (c.scene.tile) text += "tile=" + state_hash(*c.scene.tile) + "\n";
  Fnv1a h;
  h.add(text);
  return h.hex();
}

}  // namespace hydro::verification
