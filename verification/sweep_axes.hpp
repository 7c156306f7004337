#pragma once
// The axes of a sweep ([sweep], and the overrides [quick], [sweep.METHOD], [quick.METHOD]).
#include <algorithm>
#include <string>
#include <vector>

#include "solver/ic/ic.hpp"
#include "solver/kernels/by_name.hpp"
#include "solver/methods.hpp"
#include "solver/reconstruction/limiters.hpp"
#include "solver/riemann/riemann.hpp"
#include "solver/scene.hpp"

namespace hydro::verification {

/// The axes of a sweep; an empty axis of an override means "as in the table it overrides".
struct SweepAxes {
  std::vector<int> resolution;
  std::vector<std::string> method;
  std::vector<std::string> kernel;
  std::vector<double> eta;
  /// N_neigh instead of eta (Dehnen & Aly 2012): each kernel at the eta that gives it.
  std::vector<double> neighbours;
  std::vector<std::string> riemann;
  std::vector<std::string> limiter;
  std::vector<double> cfl;

  /// What the table is: [sweep] itself (with the defaults), [quick] (overrides), or one
  /// method's table (overrides of the axes `of` uses; not set: not a method's table).
  bool overrides = false;
  const MethodInfo* of = nullptr;

  template <class K>
  void keys(K& k) {
    const std::string_view as = overrides ? "<as the table it overrides>" : "";
    if (!overrides) {
      k.set_default(kernel, std::vector<std::string>{"cubic-spline"});
      k.set_default(riemann, std::vector<std::string>{"hllc"});
      k.set_default(limiter, std::vector<std::string>{"vanleer"});
    }
    // An IC file's particles fix the resolution (ic::equivalent_resolution).
    const Snapshot* file = k.scene().particles.get();
    const int fixed = file ? ic::equivalent_resolution(*file) : 0;
    if (file && !overrides) k.set_default(resolution, std::vector{fixed});
    k.list(resolution, {"resolution", "cells or particles along x", range::in(2, 1e8),
                        !overrides && !file, as});
    k.check(!file || resolution.empty() || resolution == std::vector{fixed}, "resolution",
            "initial.type = file: its " + std::to_string(file ? file->size() : 0) +
                " particles fix the resolution at " + std::to_string(fixed));
    if (const Snapshot* tile = k.scene().tile.get()) {
      const int n = ic::tile_count(*tile, k.scene().dimension, k.scene().arrangement_file);
      for (int r : resolution)
        k.check(r % n == 0, "resolution",
                "initial.arrangement = file: " + std::to_string(r) +
                    " is not a multiple of the tile's " + std::to_string(n) +
                    " particles per axis");
    }
    if (!of) {  // a method table has no method axis
      k.choices(method, method_names(), {"method", "methods", {}, !overrides, as});
      for (const std::string& m : method) check_method(k, m);
    }
    const Axes uses = of ? of->axes : Axes{true, true, true};
    k.choices(kernel, kernels::names(), {"kernel", "particle methods: kernels", {}, false, as});
    k.list(eta, {"eta", "particle methods: h = eta (m / rho)^(1/dim)", range::positive(), false,
                 overrides ? as : "<the kernel's default eta>"});
    k.list(neighbours, {"neighbours",
                        "particle methods, instead of eta: expected neighbours within H at "
                        "uniform density, N_neigh = V_dim (Gamma eta)^dim",
                        range::in_left_open(1, 1e5), false, overrides ? as : "<from eta>"});
    k.check(eta.empty() || neighbours.empty(), "neighbours", "give eta or neighbours, not both");
    k.choices(riemann, riemann::solver_names(),
              {"riemann", "Riemann solvers", {}, false, as, "riemann solver"});
    k.choices(limiter, reconstruction::limiter_names(), {"limiter", "limiters", {}, false, as});
    k.list(cfl, {"cfl", "Courant numbers", range::in_left_open(0, 1), false,
                 overrides ? as : "<the method's default: 0.8, MFV in 3D 0.5>"});
    for (const auto& [axis, used, given] : {std::tuple{"kernel", uses.kernel, !kernel.empty()},
                                            {"eta", uses.kernel, !eta.empty()},
                                            {"neighbours", uses.kernel, !neighbours.empty()},
                                            {"riemann", uses.riemann, !riemann.empty()},
                                            {"limiter", uses.limiter, !limiter.empty()}})
      k.check(used || !given, axis,
              "method '" + std::string(of ? of->name : "") + "' does not use this axis");
  }

 private:
  /// A method of sweep.method must solve the equations of the scene, and start from
  /// particles when an IC file gives them.
  template <class K>
  static void check_method(K& k, const std::string& m) {
    const Scene& s = k.scene();
    const bool scalar = equations_of(s.initial) == Equations::advection;
    const auto known = method_names();
    if (std::find(known.begin(), known.end(), m) == known.end()) return;  // choices() reports it
    const bool advection = method_info(m).equations == Equations::advection;
    const std::string type(std::visit([](const auto& ic) { return ic.name; }, s.initial));
    k.check(advection == scalar, "method",
            "method '" + m + "' solves the " + (advection ? "advection" : "Euler") + " equation" +
                (advection ? "" : "s") + " but initial.type = " + type);
    k.check(method_info(m).particles || !std::holds_alternative<FileIC>(s.initial), "method",
            "method '" + m + "' does not start from particles, and initial.type = file gives them");
  }
};

/// Whether axis values were given (an override replaces only those).
template <class T>
void replace_if_given(std::vector<T>& axis, const std::vector<T>& with) {
  if (!with.empty()) axis = with;
}

}  // namespace hydro::verification
