#pragma once
// What a simulation takes and gives, whatever its method: a RunConfig value in (the scene of
// a case plus one sweep point), a RunResult value out (status, counters, final snapshot).
// The harness builds RunConfigs from case files; each method family implements run().
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "solver/names.hpp"
#include "solver/riemann/riemann.hpp"

namespace hydro {

enum class Boundary { periodic, reflective, transmissive };
inline constexpr NameTable<Boundary, 3> boundary_names{{{"periodic", Boundary::periodic},
                                                        {"reflective", Boundary::reflective},
                                                        {"transmissive", Boundary::transmissive}}};

enum class Method {
  sph,
  mfv,
  mfm,
  grid_godunov,
  grid_waf,
  grid_muscl,
  advection_pwconst,
  advection_pwlin,
  advection_waf
};
inline constexpr NameTable<Method, 9> method_names{
    {{"sph", Method::sph},
     {"mfv", Method::mfv},
     {"mfm", Method::mfm},
     {"grid-godunov", Method::grid_godunov},
     {"grid-waf", Method::grid_waf},
     {"grid-muscl", Method::grid_muscl},
     {"advection-pwconst", Method::advection_pwconst},
     {"advection-pwlin", Method::advection_pwlin},
     {"advection-waf", Method::advection_waf}}};

enum class Limiter { none, minmod, superbee, vanleer, mc };
inline constexpr NameTable<Limiter, 5> limiter_names{{{"none", Limiter::none},
                                                      {"minmod", Limiter::minmod},
                                                      {"superbee", Limiter::superbee},
                                                      {"vanleer", Limiter::vanleer},
                                                      {"mc", Limiter::mc}}};

enum class SourceType { none, constant, radial };
inline constexpr NameTable<SourceType, 3> source_names{{{"none", SourceType::none},
                                                        {"constant", SourceType::constant},
                                                        {"radial", SourceType::radial}}};

enum class Integrator { rk2, rk4 };
inline constexpr NameTable<Integrator, 2> integrator_names{
    {{"rk2", Integrator::rk2}, {"rk4", Integrator::rk4}}};

/// How particle methods place their particles before a scene's profile is applied (case key
/// `initial.arrangement`; grid methods ignore it). A new arrangement: one value here and one
/// case in ic::arranged.
enum class Arrangement { cubic, hexagonal, random, glass };
inline constexpr NameTable<Arrangement, 4> arrangement_names{{{"cubic", Arrangement::cubic},
                                                              {"hexagonal", Arrangement::hexagonal},
                                                              {"random", Arrangement::random},
                                                              {"glass", Arrangement::glass}}};

/// A uniform gas state (the unused velocity components of lower dimensions stay zero).
struct GasState {
  double rho = 1;
  std::array<double, 3> v{0, 0, 0};
  double p = 1;
};

/// Two states separated by a plane x_axis = x0, or by a circle (sphere) of radius `radius`
/// around the box centre when `circular` (left = inside).
struct RiemannIC {
  int axis = 0;
  double x0 = 0.5;
  bool circular = false;
  double radius = 0.25;
  GasState left, right;
};

/// Uniform slabs along `axis`: states[k] between interfaces[k - 1] and interfaces[k] (the box
/// faces at the ends), for problems of more than two states, e.g. the interacting blast waves
/// of Woodward & Colella 1984 (JCP 54, 115, section IVa).
struct PiecewiseIC {
  int axis = 0;
  std::vector<double> interfaces;  ///< increasing, inside the box
  std::vector<GasState> states;    ///< interfaces.size() + 1 states, from low to high
};

/// A uniform gas.
struct UniformIC {
  GasState state;
};

/// The scalar profile of the linear advection equation q_t + a q_x = 0, periodic in x.
struct AdvectionIC {
  enum class Profile { sine, gaussian, square } profile = Profile::sine;
  double velocity = 1;   ///< advection speed a
  double amplitude = 1;  ///< height of the profile above `base`
  double base = 0;       ///< background value
  double width = 0.1;    ///< Gaussian sigma, or half width of the square
};

/// The Sedov-Taylor point explosion: a uniform gas (rho0, background pressure p0, at rest)
/// with the blast energy deposited as a Gaussian of width `radius` about `centre`:
///   p = p0 + (gamma - 1) E_dep exp(-r^2 / (2 radius^2)) / (2 pi radius^2)^(dim/2),
/// E_dep = E in 2D and 3D and 2E in 1D (Kamm & Timmes 2007: the 1D E is per unit area on one
/// side of the plane). Sampled at cell centres, the midpoint rule gives the deposited energy
/// to a relative 2 exp(-2 pi^2 radius^2 / dx^2) (1e-8 at radius = dx); with `centre` in a
/// corner and reflective walls through it, the box holds the 1/2^dim share of a full blast.
/// With radius_cells > 0 the width is radius_cells times the run's spacing (cell size or mean
/// particle spacing along x): the deposition shrinks with the resolution, so the runs converge
/// to the point blast of the reference instead of to a blast of fixed finite width.
struct SedovIC {
  double rho0 = 1;
  double p0 = 1e-6;
  double energy = 1;
  double radius = 0.01;
  double radius_cells = 0;
  std::array<double, 3> centre{0, 0, 0};
};

/// Noh's implosion (Noh 1987, section 4): a uniform gas rho0 streaming with speed u0 towards
/// `centre` (plane, axis or point by dimension), pressure p0 (the problem's zero, made tiny).
struct NohIC {
  double rho0 = 1;
  double u0 = 1;
  double p0 = 1e-6;
  std::array<double, 3> centre{0, 0, 0};
};

/// The Gresho-Chan vortex (Liska & Wendroff 2003, section 4.4) about `centre` in the x-y
/// plane: v_phi = 5r, 2 - 5r, 0 and the balancing pressure about p0 at the centre.
struct GreshoIC {
  double rho0 = 1;
  double p0 = 5;
  std::array<double, 3> centre{0.5, 0.5, 0};
};

/// A linear sound wave (Landau & Lifshitz section 64) along `axis` at t = 0, d = A sin(k x):
/// rho = rho0 (1 + d), v = c d (travelling) or 0 (standing), p = p0 (1 + gamma d).
struct SoundWaveIC {
  int axis = 0;
  double rho0 = 1;
  double p0 = 1;
  double amplitude = 1e-4;
  double wavelength = 1;
  bool standing = false;
};

/// The smooth Kelvin-Helmholtz shear layers of McNally, Lyra & Passy 2012 (ApJS 201, 18,
/// eqs. 1-4) in the unit-periodic y: bands rho2, u2 for 1/4 < y < 3/4 and rho1, u1 outside,
/// joined by exponential profiles of width `width`, uniform pressure p, seeded with
/// v_y = amplitude sin(2 pi x / wavelength).
struct KelvinHelmholtzIC {
  double rho1 = 1, rho2 = 2;
  double u1 = 0.5, u2 = -0.5;
  double width = 0.025;
  double p = 2.5;
  double amplitude = 0.01;
  double wavelength = 0.5;
};

/// An isothermal atmosphere at rest: rho = rho0 exp(-d / H), p = p0 exp(-d / H), H = p0 /
/// (rho0 g), with d = x_axis - y0 (a constant gravity g to -axis) or, `mirrored`, d =
/// |x_axis - y0| (the two halves of a radial field pointing to y0). Hydrostatic: dp/dd = -rho g.
struct HydrostaticIC {
  int axis = 1;
  double g = 1;
  double rho0 = 1;
  double p0 = 1;
  double y0 = 0;
  bool mirrored = false;
};

using InitialCondition = std::variant<RiemannIC, UniformIC, AdvectionIC, SedovIC, NohIC, GreshoIC,
                                      SoundWaveIC, KelvinHelmholtzIC, HydrostaticIC, PiecewiseIC>;

/// External accelerations (seed section 10.1).
struct Sources {
  SourceType type = SourceType::none;
  std::array<double, 3> acceleration{0, 0, 0};  ///< constant
  double radial = 0;  ///< magnitude, from the box centre, positive outwards
  Integrator integrator = Integrator::rk2;
};

/// What the case's scene fixes, independent of the sweep point.
struct Scene {
  int dimension = 1;
  double gamma = 5.0 / 3.0;
  double t_end = 0.1;
  std::array<double, 3> box{1, 1, 1};
  /// boundary[axis][side], side 0 = low, 1 = high.
  std::array<std::array<Boundary, 2>, 3> boundary{};
  InitialCondition initial;
  Sources sources;
  Arrangement arrangement = Arrangement::cubic;  ///< particle methods only
  std::uint64_t seed = 1;  ///< of Arrangement::random and glass (its random start)
  /// Times in [0, t_end], increasing, at which a run shows its state to RunConfig::observe;
  /// steps are cut to end on them, as on t_end.
  std::vector<double> output_times;
};

enum class ViscositySwitch { none, morris_monaghan };
inline constexpr NameTable<ViscositySwitch, 2> viscosity_switch_names{
    {{"none", ViscositySwitch::none}, {"morris-monaghan", ViscositySwitch::morris_monaghan}}};

/// Parameters of the SPH scheme (case keys `sph.*`). Artificial viscosity in the
/// signal-velocity form Pi_ij = -alpha_ij v_sig w_ij / (rho_i + rho_j), v_sig = c_i + c_j -
/// beta w_ij, w_ij = min(v_ij . r_ij / r, 0) (Monaghan 1997; Price 2012, sect. 4.2), where
/// alpha = 1, beta = 2 is the common fixed-alpha choice (Price 2012, sect. 4.2).
struct SphOptions {
  double alpha = 1;     ///< AV alpha: fixed, or the ceiling of the time-dependent alpha
  double beta = 2;      ///< AV beta (the quadratic, shock-penetration term)
  bool balsara = true;  ///< Balsara 1995 shear switch (2D and 3D only; 1D has no shear)
  ViscositySwitch alpha_switch = ViscositySwitch::none;
  double alpha_min = 0.1;    ///< Morris & Monaghan 1997: floor of alpha
  double alpha_decay = 0.1;  ///< Morris & Monaghan 1997: tau = h / (alpha_decay c)
  double conduction = 0;     ///< artificial conduction alpha_u (Price 2008); 0 = off
};

/// How the meshless face areas are closed. Hopkins 2015's eq. 18 areas sum to zero around a
/// particle only on centrally symmetric neighbourhoods (lattices); `laplacian` adds to each
/// A_ij the antisymmetric w_ij (lambda_i - lambda_j) with the lambda_i that make every
/// sum_j A_ij zero (solver/meshless/face_closure.hpp), so that a uniform state stays uniform
/// on any arrangement.
enum class FaceClosure { none, laplacian };
inline constexpr NameTable<FaceClosure, 2> face_closure_names{
    {{"none", FaceClosure::none}, {"laplacian", FaceClosure::laplacian}}};

/// Parameters of the meshless schemes mfv and mfm (case keys `meshless.*`; Hopkins 2015).
/// The slope limiter of MethodChoice::limiter acts on each face first; Hopkins' pairwise
/// limiter (his appendix B, psi_1 = 1/2, psi_2 = 1/4) then bounds the face values by the pair.
struct MeshlessOptions {
  bool pairwise_limiter = true;
  /// Condition number of the gradient matrix E_i above which particle i falls back to the
  /// SPH-style gradient and face area (GIZMO's CONDITION_NUMBER_DANGER is 1e3).
  double condition_limit = 1e3;
  /// Above this condition number (or without a neighbour in some direction) E_i is
  /// degenerate: the run ends unstable.
  double degenerate_limit = 1e10;
  FaceClosure face_closure = FaceClosure::none;
  /// Dual energy (Bryan et al. 1995's eta): where the thermal energy E - m v^2 / 2 is below
  /// this fraction of E, the pressure comes from the entropy P / rho^gamma carried with the
  /// mass instead. 0: off (the pressure always from E).
  double dual_energy = 0;
};

/// One sweep point: the method and its parameters.
struct MethodChoice {
  Method method = Method::grid_muscl;
  riemann::Solver riemann = riemann::Solver::hllc;
  Limiter limiter = Limiter::vanleer;
  std::string kernel = "cubic-spline";
  double eta = 1.2348;
  int resolution = 100;  ///< cells or particles along the first axis
  double cfl = 0.8;
  SphOptions sph;            ///< used by Method::sph only
  MeshlessOptions meshless;  ///< used by Method::mfv and Method::mfm only
};

/// Safety limits of one run, so that no run hangs.
struct RunLimits {
  long max_steps = 10'000'000;
  double wall_seconds = 600;
  double min_dt_fraction = 1e-8;  ///< dt below this fraction of the first dt is a collapse
};

struct Snapshot;

struct RunConfig {
  Scene scene;
  MethodChoice choice;
  RunLimits limits;
  int threads = 1;  ///< OpenMP threads inside the run
  /// Called with the state at each of scene.output_times the run reaches (may be empty): the
  /// harness measures it there, so a run keeps no states.
  std::function<void(const Snapshot&)> observe;
};

/// The state at one time, in the SWIFT / GADGET-HDF5 layout of DESIGN.md. Grid runs store
/// cell centres as particles (mass = rho * cell volume) and their shape in grid_shape;
/// advection runs store the scalar in `densities`.
struct Snapshot {
  int dimension = 1;
  double time = 0;
  std::array<double, 3> box{1, 1, 1};
  std::vector<std::array<double, 3>> coordinates;
  std::vector<std::array<double, 3>> velocities;
  std::vector<double> masses;
  std::vector<double> densities;
  std::vector<double> internal_energies;
  std::vector<double> pressures;
  std::vector<double> smoothing_lengths;
  std::vector<long long> ids;
  std::array<int, 3> grid_shape{0, 0, 0};  ///< all zero for particle runs

  std::size_t size() const { return coordinates.size(); }
};

enum class Status { ok, unstable, failed };
inline constexpr NameTable<Status, 3> status_names{
    {{"ok", Status::ok}, {"unstable", Status::unstable}, {"failed", Status::failed}}};

/// What a run gives back. Cost (wall, CPU, memory) is measured by the harness around run().
struct RunResult {
  Status status = Status::ok;
  std::string reason;  ///< for unstable/failed: what, where (particle/cell, position), when
  long steps = 0;
  long long element_steps = 0;  ///< particle-steps or cell-steps
  Snapshot final;
  /// The scheme as run, for results.json: a name and its parameters (empty when a method
  /// does not fill them).
  std::string formulation;
  std::vector<std::pair<std::string, double>> parameters;
};

/// Where a step from t must end at the latest: the first output time after t, else t_end.
inline double next_stop(const Scene& scene, double t) {
  for (double o : scene.output_times)
    if (o > t && o < scene.t_end) return o;
  return scene.t_end;
}

/// Calls config.observe(state()) for each output time that t has reached since the `kept`
/// ones before (the run loops call it at the start and after every step).
template <class State>
void observe_outputs(const RunConfig& config, double t, std::size_t& kept, State&& state) {
  const std::vector<double>& times = config.scene.output_times;
  for (; kept < times.size() && times[kept] <= t; ++kept)
    if (config.observe) config.observe(state());
}

}  // namespace hydro
