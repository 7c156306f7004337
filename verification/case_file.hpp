#pragma once
// Case files (cases/*.toml, DESIGN.md "Case files"): loaded once into typed structs. Every key
// is validated (unknown key, wrong type, out-of-range value, unknown name: hydro::Error
// "FILE:LINE: key 'a.b': ..."), and every default lives in one table, case_keys().
#include <array>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "reference/factory.hpp"
#include "solver/riemann/state.hpp"
#include "solver/run_config.hpp"

namespace hydro::verification {

/// What a case measures: simulations against a reference, or a direct check of one piece.
enum class CaseType { simulation, riemann_solvers, kernel_checks, integrator_order };
inline constexpr NameTable<CaseType, 4> case_type_names{
    {{"simulation", CaseType::simulation},
     {"riemann-solvers", CaseType::riemann_solvers},
     {"kernel-checks", CaseType::kernel_checks},
     {"integrator-order", CaseType::integrator_order}}};

/// The solution a simulation is compared with: none, the advected profile, or one of the
/// references of reference/factory.hpp (same names).
enum class ReferenceType {
  none,
  advection,
  exact_riemann,
  sedov,
  noh,
  sound_wave,
  gresho,
  constant_acceleration,
  hydrostatic,
  converged_grid
};
inline constexpr NameTable<ReferenceType, 10> reference_names{
    {{"none", ReferenceType::none},
     {"advection", ReferenceType::advection},
     {"exact-riemann", ReferenceType::exact_riemann},
     {"sedov", ReferenceType::sedov},
     {"noh", ReferenceType::noh},
     {"sound-wave", ReferenceType::sound_wave},
     {"gresho", ReferenceType::gresho},
     {"constant-acceleration", ReferenceType::constant_acceleration},
     {"hydrostatic", ReferenceType::hydrostatic},
     {"converged-grid", ReferenceType::converged_grid}}};

/// Compared fields: density, velocity along the first axis, pressure, the azimuthal velocity
/// about compare.centre in the x-y plane, the advected scalar q, and `growth`, the rate of
/// ln(measure) of the case's [series] (one number per run, its error |rate - reference rate|
/// in every norm).
enum class Field { rho, u, p, vphi, q, growth };
inline constexpr NameTable<Field, 6> field_names{{{"rho", Field::rho},
                                                  {"u", Field::u},
                                                  {"p", Field::p},
                                                  {"vphi", Field::vphi},
                                                  {"q", Field::q},
                                                  {"growth", Field::growth}}};

/// Whether a field is measured per element (all but growth).
inline bool per_element(Field f) {
  return f != Field::growth;
}

/// What [series] measures at each of its times.
enum class SeriesMeasure { mode_amplitude };
inline constexpr NameTable<SeriesMeasure, 1> series_measure_names{
    {{"mode-amplitude", SeriesMeasure::mode_amplitude}}};

/// [series]: a scalar measured on the state at given times (Scene::output_times) and its
/// growth rate, the least-squares slope of ln(measure) over the times inside `fit`.
struct SeriesSpec {
  SeriesMeasure measure = SeriesMeasure::mode_amplitude;
  std::vector<double> times;
  std::array<double, 2> fit{0, 0};
};

struct ConvergedRun;  // verification/converged.hpp

enum class Norm { L1, L2, Linf };
inline constexpr NameTable<Norm, 3> norm_names{
    {{"L1", Norm::L1}, {"L2", Norm::L2}, {"Linf", Norm::Linf}}};

/// The axes of a sweep; an empty axis in a [quick] override means "as in [sweep]".
struct SweepAxes {
  std::vector<int> resolution;
  std::vector<Method> method;
  std::vector<std::string> kernel;
  std::vector<double> eta;
  std::vector<std::string> riemann;
  std::vector<std::string> limiter;
  std::vector<double> cfl;
};

/// Which runs or fits an expectation applies to; an empty member matches everything.
struct Selector {
  std::optional<Method> method;
  std::optional<std::string> kernel;
  std::optional<double> eta;
  std::optional<std::string> riemann;
  std::optional<std::string> limiter;
  std::optional<std::string> problem;  ///< riemann-solvers cases: the problem's name
};

/// [[expect.order]]: bounds on a fitted convergence order.
struct OrderBound {
  Selector select;
  Field field = Field::rho;
  Norm norm = Norm::L1;
  std::optional<double> min, max;
};

/// [[expect.error]]: an upper bound on an error norm at one resolution (default: finest).
struct ErrorBound {
  Selector select;
  Field field = Field::rho;
  Norm norm = Norm::L1;
  std::optional<int> resolution;
  double max = 0;
};

/// [[expect.front]]: how far (in resolution lengths box / resolution) the run's front may lie
/// from the reference's, for every selected run (see measures.hpp, front_offset).
struct FrontBound {
  Selector select;
  double max_cells = 0;
};

/// [[expect.status]]: every selected run ends with `status` and a reason containing `reason`
/// (for example: the cubic spline at large eta ends unstable by the pairing instability).
struct StatusBound {
  Selector select;
  Status status = Status::ok;
  std::string reason;
};

/// One Riemann problem of a riemann-solvers case ([[problem]]).
struct RiemannProblem {
  std::string name;
  riemann::State left, right;
  double x0 = 0.5;
  double t = 0.2;
};

/// [[expect.star]] of riemann-solvers cases: relative error bounds of p* and u* against
/// reference::ExactRiemann, and of the sampled profile (L1 over the points, relative to the
/// L1 norm of the reference profile).
struct StarBound {
  Selector select;
  double max_star = 0;
  std::optional<double> max_profile;
};

/// [[expect.integrator]] of integrator-order cases: bounds on the fitted order.
struct IntegratorBound {
  std::optional<Integrator> integrator;
  std::optional<double> min, max;
};

/// [expect] of kernel-checks cases: bounds on every kernel and dimension's checks.
struct KernelBounds {
  double norm_error = 0;
  double gamma_error = 0;
  std::optional<double> derivative_error;  ///< default kernels::derivative_tolerance()
};

struct Expect {
  /// Runs that end `unstable` are results, not failures (the extremes cases map where each
  /// method breaks); `failed` runs still fail the case.
  bool allow_unstable = false;
  std::vector<OrderBound> order;
  std::vector<ErrorBound> error;
  std::vector<FrontBound> front;
  std::vector<StatusBound> status;
  std::vector<StarBound> star;
  std::vector<IntegratorBound> integrator;
  KernelBounds kernels;
};

/// A case, fully resolved (defaults filled in).
struct Case {
  std::filesystem::path file;
  std::string name;
  std::string description;
  CaseType type = CaseType::simulation;
  Scene scene;
  ReferenceType reference = ReferenceType::none;
  std::vector<Field> fields;
  /// The parameters of a factory reference (every type but none, advection, converged-grid).
  std::optional<reference::ReferenceParams> reference_params;
  /// converged-grid: the method, Riemann solver, limiter, cfl and resolution of the reference
  /// run, and the run itself once verify has computed or loaded it (converged.hpp).
  MethodChoice reference_run;
  std::shared_ptr<const ConvergedRun> converged;
  std::optional<SeriesSpec> series;
  std::array<double, 2> region{0, 1};  ///< compared interval of the first coordinate
  /// Compared distances from `centre` (all when empty), and the centre of radii and vphi.
  std::optional<std::array<double, 2>> radius;
  std::array<double, 3> centre{0, 0, 0};
  /// Elements closer than this to a jump of the reference are left out of the norms.
  double exclude_jump_width = 0;
  /// compare.front_density: elements denser than this are behind the front (a shock).
  std::optional<double> front_density;
  SweepAxes sweep;
  SweepAxes quick;  ///< [quick] overrides of the sweep axes
  /// [sweep.METHOD] and [quick.METHOD]: axes of one method (all but method) that replace the
  /// general ones for its runs, e.g. SPH at its own resolutions beside the grid's.
  std::map<Method, SweepAxes> sweep_of, quick_of;
  SphOptions sph;            ///< [sph]: options of every sph run
  MeshlessOptions meshless;  ///< [meshless]: options of every mfv and mfm run
  RunLimits limits;
  Expect expect;
  // riemann-solvers cases
  std::vector<std::string> solvers;
  std::vector<RiemannProblem> problems;
  int points = 500;  ///< sample points of the profiles
  // integrator-order cases
  std::vector<Integrator> integrators;
  std::vector<double> dts;
  /// Every resolved key as `dotted.key = value` lines in reading order (for --show and for
  /// the run ids, which hash the scene's part of it).
  std::vector<std::pair<std::string, std::string>> resolved;
};

/// One documented key: its dotted name, its default (TOML text; empty = required) and
/// what it means.
struct KeyDoc {
  std::string_view key;
  std::string_view default_value;
  std::string_view meaning;
};

/// The one table of case keys and their defaults (printed by `verify --show`).
std::span<const KeyDoc> case_keys();

/// Loads and validates the case file `path`; each `sets` entry "dotted.key=value" overrides
/// or adds one key before validation (its value is parsed as TOML, else taken as a string).
Case load_case(const std::filesystem::path& path, const std::vector<std::string>& sets = {});

/// The folders searched for cases by name: HYDRO_SOURCE_DIR/cases, then a `cases` folder
/// above the executable `argv0` (the source tree it was built from).
std::vector<std::filesystem::path> case_folders(const std::filesystem::path& argv0 = {});

/// The case file named `name_or_path`: an existing path, else NAME.toml in case_folders().
/// Throws Error listing the known cases when there is none.
std::filesystem::path find_case(const std::string& name_or_path,
                                const std::filesystem::path& argv0 = {});

/// The case files `name` stands for: a path or NAME.toml as find_case, else the family
/// NAME-*.toml of the first case folder (sorted); Error as find_case when there is none.
std::vector<std::filesystem::path> find_cases(const std::string& name,
                                              const std::filesystem::path& argv0 = {});

/// The case files of the first case folder, sorted by name.
std::vector<std::filesystem::path> list_cases(const std::filesystem::path& argv0 = {});

/// The resolved case as `key = value` lines, then the table of keys and defaults.
std::string show_case(const Case& c);

}  // namespace hydro::verification
