#pragma once
// A case (cases/*.toml, DESIGN.md "Case files"), loaded once into typed structs. Each section
// of the file is a struct that declares its own keys (solver/keys.hpp): the scene and the
// method families' options in solver/, the reference in reference/, the harness's sections
// (what is compared, the sweep, the expectations, the checks of non-simulation cases) here.
// case_file.hpp reads them.
#include <array>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "reference/references.hpp"
#include "solver/run_config.hpp"
#include "verification/checks_spec.hpp"
#include "verification/expect.hpp"
#include "verification/fields.hpp"
#include "verification/sweep_axes.hpp"

namespace hydro::verification {

/// What a case measures: simulations against a reference, or a direct check of one piece.
enum class CaseType { simulation, riemann_solvers, kernel_checks, integrator_order };
inline constexpr NameTable<CaseType, 4> case_type_names{
    {{"simulation", CaseType::simulation},
     {"riemann-solvers", CaseType::riemann_solvers},
     {"kernel-checks", CaseType::kernel_checks},
     {"integrator-order", CaseType::integrator_order}}};

/// What [series] measures at each of its times.
enum class SeriesMeasure { mode_amplitude };
inline constexpr NameTable<SeriesMeasure, 1> series_measure_names{
    {{"mode-amplitude", SeriesMeasure::mode_amplitude}}};

/// [series]: a scalar measured on the state at given times (Scene::output_times) and its
/// growth rate, the least-squares slope of ln(measure) over the times inside `fit`.
struct SeriesSpec {
  SeriesMeasure measure = SeriesMeasure::mode_amplitude;
  std::vector<double> times;
  std::array<double, 2> fit{0, 0};  ///< default: [first, last time]

  template <class K>
  void keys(K& k) {
    const Scene& s = k.scene();
    k.choice(measure, series_measure_names,
             {"measure",
              "mode-amplitude: McNally et al. 2012 eqs. 10-13",
              {},
              false,
              {},
              "series measure"});
    k.check(std::holds_alternative<KelvinHelmholtzIC>(s.initial), "measure",
            "mode-amplitude needs initial.type = kelvin-helmholtz");
    k.list(times, {"times",
                   "times at which the measure is taken (the runs stop on them), "
                   "increasing",
                   range::in(0, s.t_end), true});
    k.check(std::adjacent_find(times.begin(), times.end(), std::greater_equal<>()) == times.end(),
            "times", "must increase");
    if (!times.empty()) k.set_default(fit, std::array<double, 2>{times.front(), times.back()});
    k.interval(fit, {"fit",
                     "[t0, t1]: growth = slope of ln(measure) over the times inside",
                     {},
                     false,
                     "<[first, last time]>"});
    const auto inside = std::count_if(times.begin(), times.end(),
                                      [&](double x) { return x >= fit[0] && x <= fit[1]; });
    k.check(inside >= 3, "fit", "a growth rate needs at least 3 series.times inside series.fit");
  }
};

/// How the elements weigh in the L1 and L2 norms: by the volume each stands for (m / rho, the
/// cell volume), or each the same (the particle mean of SWIFT's and PySPH's published errors).
enum class Weight { volume, particle };
inline constexpr NameTable<Weight, 2> weight_names{
    {{"volume", Weight::volume}, {"particle", Weight::particle}}};

/// [compare]: what is compared with the reference, and where.
struct Compare {
  std::vector<Field> fields;
  Weight weight = Weight::volume;
  std::array<double, 2> region{0, 1};  ///< compared interval of the first coordinate
  /// Compared distances from `centre` (all when empty), and the centre of radii and vphi.
  std::optional<std::array<double, 2>> radius;
  Point centre{0, 0, 0};
  /// Elements closer than this to a jump of the reference are left out of the norms.
  double exclude_jump_width = 0;
  /// Elements denser than this are behind the front (a shock) of [[expect.front]].
  std::optional<double> front_density;
  /// Set by the loader before the keys: the case has a [series] (the field growth) and the
  /// reference's centre, if it has one (the default of `centre`).
  bool series = false;
  std::optional<Point> reference_centre;

  template <class K>
  void keys(K& k) {
    const Scene& s = k.scene();
    const bool scalar = equations_of(s.initial) == Equations::advection;
    k.set_default(fields, scalar ? std::vector<Field>{Field::q}
                                 : std::vector<Field>{Field::rho, Field::u, Field::p});
    k.choices(fields, field_names,
              {"fields",
               "fields whose error norms are measured: rho, u, p, vphi (Euler), q "
               "(advection), growth (the rate of [series], against the reference's)",
               {},
               false,
               "<[\"rho\", \"u\", \"p\"]; [\"q\"] for advection>",
               "field"});
    for (Field f : fields)
      k.check(f == Field::growth ? series : (f == Field::q) == scalar, "fields",
              "field '" + std::string(name_of(field_names, f)) +
                  "' does not exist for this initial condition" +
                  (f == Field::growth ? " (growth needs [series])" : ""));
    k.choice(weight, weight_names,
             {"weight",
              "how elements weigh in L1 and L2: volume (m / rho, or the cell volume) or "
              "particle (every particle or cell the same, the mean peers publish)"});
    k.set_default(region, std::array<double, 2>{0, s.box[0]});
    k.interval(region, {"region", "[low, high] interval of x that is compared",
                        range::in(0, s.box[0]), false, "<[0, box along x]>"});
    k.set_default(centre,
                  reference_centre.value_or(Point{0.5 * s.box[0], 0.5 * s.box[1], 0.5 * s.box[2]}));
    k.point(centre, {"centre",
                     "centre of compare.radius and of vphi, one number or one per axis",
                     {},
                     false,
                     "<the reference's centre, else the box centre>"});
    k.interval(radius, {"radius", "[low, high] distances from compare.centre that are compared",
                        range::at_least(0), false, "<all>"});
    k.real(exclude_jump_width, {"exclude_jump_width",
                                "elements closer than this to a jump of "
                                "the reference are not compared",
                                range::at_least(0)});
    k.real(front_density, {"front_density",
                           "measure the front: the farthest element from "
                           "compare.centre denser than this",
                           range::positive(), false, "<none>"});
  }
};

struct ConvergedRun;  // verification/converged.hpp

/// reference.type = "converged-grid": a fine grid run of the case's own scene where no closed
/// form exists; verify runs it and caches it in OUT/CASE/reference/.
struct ConvergedGridSpec {
  MethodChoice run;

  template <class K>
  void keys(K& k) {
    k.check(equations_of(k.scene().initial) == Equations::euler, "type",
            "converged-grid needs a gas initial condition");
    k.choice(run.method, grid_euler_methods(), {"method", "the grid method of the reference run"});
    k.integer(run.resolution, {"resolution",
                               "cells along x of the reference run (well above the "
                               "swept ones); a run at half of it estimates the "
                               "reference's error",
                               range::in(4, 1e8), true});
    k.choice(run.riemann, riemann::solver_names(),
             {"riemann", "its Riemann solver", {}, false, {}, "riemann solver"});
    k.choice(run.limiter, reconstruction::limiter_names(), {"limiter", "its limiter"});
    k.real(run.cfl, {"cfl", "its Courant number", range::in_left_open(0, 1)});
  }

  /// The grid methods of the Euler equations.
  static std::vector<std::string_view> grid_euler_methods();
};

/// A case, fully resolved (defaults filled in).
struct Case {
  std::filesystem::path file;
  std::string name;
  std::string description;
  CaseType type = CaseType::simulation;
  Scene scene;
  /// "none", "converged-grid", or a name of reference/references.hpp.
  std::string reference = "none";
  /// The parameters of a reference of the list (reference/references.hpp).
  std::optional<reference::ReferenceParams> reference_params;
  /// converged-grid: the method, Riemann solver, limiter, cfl and resolution of the reference
  /// run, and the run itself once verify has computed or loaded it (converged.hpp).
  MethodChoice reference_run;
  std::shared_ptr<const ConvergedRun> converged;
  std::optional<SeriesSpec> series;
  Compare compare;
  SweepAxes sweep;
  SweepAxes quick;  ///< [quick] overrides of the sweep axes
  /// [sweep.METHOD] and [quick.METHOD]: axes of one method (all but method) that replace the
  /// general ones for its runs, e.g. SPH at its own resolutions beside the grid's.
  std::map<std::string, SweepAxes> sweep_of, quick_of;
  /// [FAMILY]: the options of every run of that method family (its Family::Options), by
  /// family name; a family the case gives none of runs with its defaults.
  std::map<std::string, std::any, std::less<>> options;
  RunLimits limits;
  Expect expect;
  ChecksSpec checks;  ///< riemann-solvers, kernel-checks and integrator-order cases
  /// Every resolved key as `dotted.key = value` lines in reading order (for --show and for
  /// the run ids, which hash the scene's part of it).
  std::vector<std::pair<std::string, std::string>> resolved;
};

}  // namespace hydro::verification
