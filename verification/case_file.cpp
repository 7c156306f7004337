#include "verification/case_file.hpp"

#include "verification/sweep.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <deque>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <toml.hpp>

#include "solver/kernels/by_name.hpp"
#include "solver/reconstruction/limiters.hpp"
#include "solver/riemann/riemann.hpp"

namespace hydro::verification {

namespace {

// Default "" = required; "<...>" = computed from other keys or optional (the text says how);
// anything else is the default's TOML text. STATE stands for every gas state table:
// initial (uniform), initial.left, initial.right, problem.left, problem.right.
constexpr KeyDoc keys[] = {
    {"name", "<file name without .toml>", "case name (--case NAME, output folder)"},
    {"description", "\"\"", "one line, shown by --list"},
    {"type", "\"simulation\"", "simulation | riemann-solvers | kernel-checks | integrator-order"},
    {"dimension", "1", "1, 2 or 3"},
    {"gamma", "1.6666666666666667", "adiabatic index, > 1"},
    {"t_end", "", "simulation, integrator-order: end time, > 0"},
    {"box", "1.0", "box side: one number for every axis or one per axis, > 0"},
    {"boundary", "\"periodic\"",
     "periodic | reflective | transmissive: one name, or per axis a name or [low, high]"},
    {"initial.type", "",
     "riemann | piecewise | uniform | advection | sedov | noh | gresho | sound-wave | "
     "kelvin-helmholtz | hydrostatic"},
    {"initial.arrangement", "\"cubic\"",
     "particle methods: cubic | hexagonal | random | glass (random relaxed by ic::glass; "
     "periodic boxes), the particles before the scene's profile (grid methods ignore it; "
     "riemann: cubic only; advection: none)"},
    {"initial.seed", "1",
     "arrangement random or glass: seed of its std::mt19937_64 (glass: of its random start), "
     "integer >= 0"},
    {"initial.axis", "0", "riemann: the axis normal to the discontinuity (0 = x)"},
    {"initial.x0", "0.5", "riemann: position of the discontinuity along the axis"},
    {"initial.circular", "false", "riemann: left state inside a circle/sphere at the centre"},
    {"initial.radius", "0.25", "riemann, circular: its radius, > 0"},
    {"initial.left", "", "riemann: gas state on the low side (inside when circular)"},
    {"initial.right", "", "riemann: gas state on the high side"},
    {"STATE.rho", "", "density, > 0"},
    {"STATE.u", "0.0", "velocity along x"},
    {"STATE.v", "0.0", "velocity along y (dimension >= 2)"},
    {"STATE.w", "0.0", "velocity along z (dimension 3)"},
    {"STATE.p", "", "pressure, > 0"},
    {"initial(piecewise).axis", "0", "piecewise: the axis across the slabs (0 = x)"},
    {"initial(piecewise).interfaces", "",
     "piecewise: positions of the interfaces along the axis, increasing, inside the box"},
    {"initial(piecewise).states", "",
     "piecewise: array of gas states, one more than interfaces, from low to high"},
    {"initial.profile", "\"sine\"", "advection: sine | gaussian | square"},
    {"initial.velocity", "1.0", "advection: speed a of q_t + a q_x = 0"},
    {"initial.amplitude", "1.0", "advection: height of the profile above base"},
    {"initial.base", "0.0", "advection: background value"},
    {"initial.width", "0.1", "advection: gaussian sigma or square half width, > 0"},
    // initial(TYPE).KEY: the keys of one initial.type (written initial.KEY in the file).
    {"initial(sedov).rho0", "1.0", "sedov: background density, > 0"},
    {"initial(sedov).p0", "1e-6", "sedov: background pressure (the cold gas's 0), > 0"},
    {"initial(sedov).energy", "1.0",
     "sedov: blast energy E (Kamm & Timmes: 1D per unit area on one side), > 0"},
    {"initial(sedov).radius", "0.01",
     "sedov: width of the Gaussian deposition (keep >= one cell: energy exact to 2e-8), > 0"},
    {"initial(sedov).radius_cells", "0.0",
     "sedov: > 0: the width in cells (shrinks with resolution, replaces radius)"},
    {"initial(sedov).centre", "0.0", "sedov: blast centre, one number or one per axis"},
    {"initial(noh).rho0", "1.0", "noh: inflow density, > 0"},
    {"initial(noh).u0", "1.0", "noh: inflow speed towards the centre, > 0"},
    {"initial(noh).p0", "1e-6", "noh: pressure (the cold gas's 0), > 0"},
    {"initial(noh).centre", "0.0", "noh: implosion centre, one number or one per axis"},
    {"initial(gresho).rho0", "1.0", "gresho: density, > 0"},
    {"initial(gresho).p0", "5.0", "gresho: pressure at the vortex centre, > 0"},
    {"initial(gresho).centre", "<box centre>", "gresho: vortex centre [x, y]"},
    {"initial(sound-wave).axis", "0", "sound-wave: direction of propagation"},
    {"initial(sound-wave).rho0", "1.0", "sound-wave: background density, > 0"},
    {"initial(sound-wave).p0", "1.0", "sound-wave: background pressure, > 0"},
    {"initial(sound-wave).amplitude", "1e-4", "sound-wave: relative amplitude A, |A| <= 1e-2"},
    {"initial(sound-wave).wavelength", "<box along axis>", "sound-wave: wavelength, > 0"},
    {"initial(sound-wave).standing", "false", "sound-wave: standing instead of travelling"},
    {"initial(kelvin-helmholtz).rho1", "1.0", "kelvin-helmholtz: density outside the band"},
    {"initial(kelvin-helmholtz).rho2", "2.0", "kelvin-helmholtz: density of the band"},
    {"initial(kelvin-helmholtz).u1", "0.5", "kelvin-helmholtz: x velocity outside the band"},
    {"initial(kelvin-helmholtz).u2", "-0.5", "kelvin-helmholtz: x velocity of the band"},
    {"initial(kelvin-helmholtz).width", "0.025", "kelvin-helmholtz: layer width L, > 0"},
    {"initial(kelvin-helmholtz).p", "2.5", "kelvin-helmholtz: uniform pressure, > 0"},
    {"initial(kelvin-helmholtz).amplitude", "0.01", "kelvin-helmholtz: seed v_y amplitude"},
    {"initial(kelvin-helmholtz).wavelength", "0.5", "kelvin-helmholtz: seed wavelength, > 0"},
    {"initial(hydrostatic).axis", "<dimension - 1>", "hydrostatic: the vertical"},
    {"initial(hydrostatic).g", "1.0", "hydrostatic: gravity towards -axis (or y0), > 0"},
    {"initial(hydrostatic).rho0", "1.0", "hydrostatic: density at y0, > 0"},
    {"initial(hydrostatic).p0", "1.0", "hydrostatic: pressure at y0, > 0"},
    {"initial(hydrostatic).y0", "0.0", "hydrostatic: reference height"},
    {"initial(hydrostatic).mirrored", "false",
     "hydrostatic: d = |x - y0| (a radial field towards y0) instead of x - y0"},
    {"sources.type", "\"none\"", "none | constant | radial"},
    {"sources.acceleration", "0.0", "constant: acceleration, one number or one per axis"},
    {"sources.radial", "0.0", "radial: magnitude from the box centre, > 0 outwards"},
    {"sources.integrator", "\"rk2\"", "constant, radial: rk2 | rk4"},
    {"reference.type", "\"none\"",
     "none | advection | exact-riemann | sedov | noh | sound-wave | gresho | "
     "constant-acceleration | hydrostatic (reference/factory.hpp; gamma, dimension from the "
     "scene; exact-riemann takes its states from initial; constant-acceleration without "
     "sources is the uniform initial state at rest in its frame) | converged-grid (a converged "
     "run)"},
    // reference(TYPE).KEY: written reference.KEY; "<initial.K>" = the initial condition's
    // value (required when initial.type differs).
    {"reference(sedov).energy", "<initial.energy>", "sedov: E, > 0"},
    {"reference(sedov).rho0", "<initial.rho0>", "sedov: background density, > 0"},
    {"reference(sedov).centre", "<initial.centre>", "sedov: blast centre"},
    {"reference(noh).rho0", "<initial.rho0>", "noh: inflow density, > 0"},
    {"reference(noh).u0", "<initial.u0>", "noh: inflow speed, > 0"},
    {"reference(noh).centre", "<initial.centre>", "noh: implosion centre"},
    {"reference(sound-wave).axis", "<initial.axis>", "sound-wave: direction"},
    {"reference(sound-wave).rho0", "<initial.rho0>", "sound-wave: background density"},
    {"reference(sound-wave).p0", "<initial.p0>", "sound-wave: background pressure"},
    {"reference(sound-wave).amplitude", "<initial.amplitude>", "sound-wave: |A| <= 1e-2"},
    {"reference(sound-wave).wavelength", "<initial.wavelength>", "sound-wave: wavelength"},
    {"reference(sound-wave).standing", "<initial.standing>", "sound-wave: standing wave"},
    {"reference(gresho).rho0", "<initial.rho0>", "gresho: density (periodic, box from scene)"},
    {"reference(gresho).p0", "<initial.p0>", "gresho: central pressure"},
    {"reference(gresho).centre", "<initial.centre>", "gresho: vortex centre at t = 0"},
    {"reference(constant-acceleration).rho0", "<initial.rho (uniform)>", "density at t = 0"},
    {"reference(constant-acceleration).v0", "<initial.u, v, w (uniform)>", "velocity at t = 0"},
    {"reference(constant-acceleration).p0", "<initial.p (uniform)>", "pressure"},
    {"reference(constant-acceleration).axis", "0", "axis of the entropy wave"},
    {"reference(constant-acceleration).amplitude", "0.0", "entropy wave amplitude, |A| < 1"},
    {"reference(constant-acceleration).wavelength", "1.0", "entropy wave length, > 0"},
    {"reference(hydrostatic).axis", "<initial.axis, else 1>", "hydrostatic: the vertical"},
    {"reference(hydrostatic).g", "<initial.g, else 1.0>", "hydrostatic: gravity, > 0"},
    {"reference(hydrostatic).rho0", "<initial.rho0, else 1.0>", "hydrostatic: rho at y0"},
    {"reference(hydrostatic).p0", "<initial.p0, else 1.0>", "hydrostatic: p at y0"},
    {"reference(hydrostatic).y0", "<initial.y0, else 0.0>", "hydrostatic: reference height"},
    {"reference(converged-grid).method", "\"grid-muscl\"",
     "converged-grid: the grid method of the reference run (grid-godunov | grid-waf | "
     "grid-muscl); no closed form: verify runs it and caches it in OUT/CASE/reference/"},
    {"reference(converged-grid).resolution", "",
     "converged-grid: cells along x of the reference run (well above the swept ones); a run "
     "at half of it estimates the reference's error"},
    {"reference(converged-grid).riemann", "\"hllc\"", "converged-grid: its Riemann solver"},
    {"reference(converged-grid).limiter", "\"vanleer\"", "converged-grid: its limiter"},
    {"reference(converged-grid).cfl", "0.8", "converged-grid: its Courant number, in (0, 1]"},
    {"series.measure", "\"mode-amplitude\"",
     "mode-amplitude: McNally et al. 2012 eqs. 10-13 (needs initial.type = kelvin-helmholtz)"},
    {"series.times", "",
     "times in [0, t_end], increasing, at which the measure is taken (the runs stop on them)"},
    {"series.fit", "<[first, last time]>",
     "[t0, t1]: growth = slope of ln(measure) over the times inside (>= 3 times)"},
    {"compare.fields", "<[\"rho\", \"u\", \"p\"]; [\"q\"] for advection>",
     "fields whose error norms are measured: rho, u, p, vphi (Euler), q (advection), growth "
     "(the rate of [series], against the reference's)"},
    {"compare.region", "<[0, box along x]>", "[low, high] interval of x that is compared"},
    {"compare.centre", "<the reference's centre, else the box centre>",
     "centre of compare.radius and of vphi, one number or one per axis"},
    {"compare.radius", "<all>", "[low, high] distances from compare.centre that are compared"},
    {"compare.front_density", "<none>",
     "measure the front: the farthest element from compare.centre denser than this"},
    {"compare.exclude_jump_width", "0.0",
     "elements closer than this to a jump of the reference are not compared, >= 0"},
    {"sweep.resolution", "", "cells or particles along x, each >= 2"},
    {"sweep.method", "", "methods (DESIGN.md names)"},
    {"sweep.kernel", "[\"cubic-spline\"]", "particle methods: kernels"},
    {"sweep.eta", "<per kernel>",
     "particle methods: h = eta (m / rho)^(1/dim), > 0; default: the kernel's default eta "
     "(README, table of eta and N_neigh)"},
    {"sweep.riemann", "[\"hllc\"]", "mfv, mfm, grid methods: Riemann solvers"},
    {"sweep.limiter", "[\"vanleer\"]", "mfv, mfm, grid-waf, grid-muscl, advection-pwlin/-waf"},
    {"sweep.cfl", "[0.8]", "Courant number, in (0, 1]"},
    {"quick.resolution", "<as sweep>", "--quick: replaces sweep.resolution"},
    {"quick.method", "<as sweep>", "--quick: replaces sweep.method"},
    {"quick.kernel", "<as sweep>", "--quick: replaces sweep.kernel"},
    {"quick.eta", "<as sweep>", "--quick: replaces sweep.eta"},
    {"quick.riemann", "<as sweep>", "--quick: replaces sweep.riemann"},
    {"quick.limiter", "<as sweep>", "--quick: replaces sweep.limiter"},
    {"quick.cfl", "<as sweep>", "--quick: replaces sweep.cfl"},
    // sweep(METHOD).KEY: written [sweep.METHOD] (a name of sweep.method, e.g. [sweep.sph]);
    // only the axes the method uses. Precedence: sweep, quick, sweep.METHOD, quick.METHOD,
    // then the command line.
    {"sweep(METHOD).resolution", "<sweep.resolution>", "this method's resolutions"},
    {"sweep(METHOD).kernel", "<sweep.kernel>", "this particle method's kernels"},
    {"sweep(METHOD).eta", "<sweep.eta>", "this particle method's etas"},
    {"sweep(METHOD).riemann", "<sweep.riemann>", "this method's Riemann solvers"},
    {"sweep(METHOD).limiter", "<sweep.limiter>", "this method's limiters"},
    {"sweep(METHOD).cfl", "<sweep.cfl>", "this method's Courant numbers"},
    {"quick(METHOD).resolution", "<as sweep.METHOD>", "--quick: this method's resolutions"},
    {"quick(METHOD).kernel", "<as sweep.METHOD>", "--quick: this particle method's kernels"},
    {"quick(METHOD).eta", "<as sweep.METHOD>", "--quick: this particle method's etas"},
    {"quick(METHOD).riemann", "<as sweep.METHOD>", "--quick: this method's Riemann solvers"},
    {"quick(METHOD).limiter", "<as sweep.METHOD>", "--quick: this method's limiters"},
    {"quick(METHOD).cfl", "<as sweep.METHOD>", "--quick: this method's Courant numbers"},
    {"sph.alpha", "1.0",
     "sph: artificial viscosity alpha (the ceiling of a time-dependent alpha), >= 0"},
    {"sph.beta", "2.0", "sph: the quadratic viscosity term beta (Monaghan 1997), >= 0"},
    {"sph.balsara", "true", "sph: Balsara 1995 shear switch (2D and 3D)"},
    {"sph.alpha_switch", "\"none\"", "sph: none or morris-monaghan (time-dependent alpha)"},
    {"sph.alpha_min", "0.1", "sph: morris-monaghan floor of alpha, in [0, sph.alpha]"},
    {"sph.alpha_decay", "0.1", "sph: morris-monaghan decay, tau = h / (alpha_decay c), > 0"},
    {"sph.conduction", "0.0", "sph: artificial conduction alpha_u (Price 2008), >= 0; 0 is off"},
    {"meshless.pairwise_limiter", "true",
     "mfv, mfm: Hopkins' pairwise limiter after sweep.limiter (Hopkins 2015, appendix B)"},
    {"meshless.condition_limit", "1000.0",
     "mfv, mfm: condition number of E_i above which the SPH-style gradient is used, >= 1"},
    {"meshless.degenerate_limit", "1e10",
     "mfv, mfm: condition number of E_i above which the run ends unstable, >= condition_limit"},
    {"meshless.face_closure", "\"none\"",
     "mfv, mfm: none (Hopkins 2015 eq. 18 areas) or laplacian (areas corrected so that "
     "sum_j A_ij = 0 on any arrangement: a uniform state stays uniform)"},
    {"meshless.dual_energy", "0.0",
     "mfv, mfm: thermal fraction of the total energy below which the pressure comes from the "
     "entropy carried with the mass (Bryan et al. 1995), in [0, 1); 0 is off"},
    {"limits.wall_seconds", "600.0", "per run: wall time after which it fails, > 0"},
    {"limits.max_steps", "10000000", "per run: steps after which it fails, >= 1"},
    {"limits.min_dt_fraction", "1e-8", "per run: dt below this times the first dt = collapse"},
    {"expect.allow_unstable", "false",
     "runs ending unstable do not fail the case (stability maps); failed runs still do"},
    {"expect.order", "<none>", "array of tables: bounds on fitted convergence orders"},
    {"expect.order.method", "<any>", "selects fits of this method"},
    {"expect.order.kernel", "<any>", "selects fits of this kernel"},
    {"expect.order.eta", "<any>", "selects fits of this eta"},
    {"expect.order.riemann", "<any>", "selects fits of this Riemann solver"},
    {"expect.order.limiter", "<any>", "selects fits of this limiter"},
    {"expect.order.field", "\"rho\"", "field of the fitted error"},
    {"expect.order.norm", "\"L1\"", "L1 | L2 | Linf"},
    {"expect.order.min", "<none>", "lowest acceptable order"},
    {"expect.order.max", "<none>", "highest acceptable order"},
    {"expect.error", "<none>", "array of tables: upper bounds on error norms"},
    {"expect.error.method", "<any>", "selects runs of this method"},
    {"expect.error.kernel", "<any>", "selects runs of this kernel"},
    {"expect.error.eta", "<any>", "selects runs of this eta"},
    {"expect.error.riemann", "<any>", "selects runs of this Riemann solver"},
    {"expect.error.limiter", "<any>", "selects runs of this limiter"},
    {"expect.error.field", "\"rho\"", "field of the error"},
    {"expect.error.norm", "\"L1\"", "L1 | L2 | Linf"},
    {"expect.error.resolution", "<finest swept>", "resolution the bound applies to"},
    {"expect.error.max", "", "largest acceptable error"},
    {"expect.front", "<none>",
     "array of tables: bounds on the front offset (needs "
     "compare.front_density)"},
    {"expect.front.method", "<any>", "selects runs of this method"},
    {"expect.front.kernel", "<any>", "selects runs of this kernel"},
    {"expect.front.eta", "<any>", "selects runs of this eta"},
    {"expect.front.riemann", "<any>", "selects runs of this Riemann solver"},
    {"expect.front.limiter", "<any>", "selects runs of this limiter"},
    {"expect.front.max_cells", "", "largest |run front - reference front| in cells, > 0"},
    {"expect.status", "<none>",
     "array of tables: the status every selected run must end with (stability maps)"},
    {"expect.status.method", "<any>", "selects runs of this method"},
    {"expect.status.kernel", "<any>", "selects runs of this kernel"},
    {"expect.status.eta", "<any>", "selects runs of this eta"},
    {"expect.status.riemann", "<any>", "selects runs of this Riemann solver"},
    {"expect.status.limiter", "<any>", "selects runs of this limiter"},
    {"expect.status.status", "", "ok | unstable | failed"},
    {"expect.status.reason", "\"\"", "text the run's reason must contain"},
    {"solvers", "[\"exact\", \"hllc\", \"trrs\", \"tsrs\"]", "riemann-solvers: the solvers"},
    {"points", "500", "riemann-solvers: sample points of each profile, >= 2"},
    {"problem", "", "riemann-solvers: array of tables, one Riemann problem each"},
    {"problem.name", "", "riemann-solvers: problem name"},
    {"problem.left", "", "riemann-solvers: state {rho, u, p} left of x0"},
    {"problem.right", "", "riemann-solvers: state {rho, u, p} right of x0"},
    {"problem.x0", "0.5", "riemann-solvers: initial discontinuity in [0, 1]"},
    {"problem.t", "", "riemann-solvers: time of the sampled profile, > 0"},
    {"expect.star", "<none>", "riemann-solvers: array of tables, bounds per solver/problem"},
    {"expect.star.riemann", "<any>", "selects this solver"},
    {"expect.star.problem", "<any>", "selects this problem"},
    {"expect.star.max_star", "", "largest relative error of p* and u*"},
    {"expect.star.max_profile", "<none>", "largest relative L1 error of rho, u, p profiles"},
    {"expect.max_norm_error", "1e-10",
     "kernel-checks: |int W - 1| (quadrature with relative tolerance 1e-13)"},
    {"expect.max_gamma_error", "1e-8", "kernel-checks: |Gamma by quadrature / Gamma - 1|"},
    {"expect.max_derivative_error", "<kernels::derivative_tolerance()>",
     "kernel-checks: analytic vs central-difference derivatives (truncation + round-off)"},
    {"integrators", "[\"rk2\", \"rk4\"]", "integrator-order: integrators measured"},
    {"dts", "", "integrator-order: step sizes of dy/dt = y cos t (>= 3, each > 0)"},
    {"expect.integrator", "<none>", "integrator-order: array of tables, order bounds"},
    {"expect.integrator.integrator", "<any>", "selects this integrator"},
    {"expect.integrator.min", "<none>", "lowest acceptable order"},
    {"expect.integrator.max", "<none>", "highest acceptable order"},
};

using Value = toml::value;

/// "FILE:LINE" of a value, or "--set" for command-line overrides.
std::string where(const Value& v, const std::string& file) {
  const auto& loc = v.location();
  if (loc.file_name() == "--set") return "--set";
  if (loc.file_name() == "unknown file" || loc.file_name().empty()) return file;
  return loc.file_name() + ":" + std::to_string(loc.line());
}

std::string number_text(double x) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  std::string s(buf, r.ptr);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

/// A value as inline TOML text.
std::string text_of(const Value& v) {
  if (v.is_boolean()) return v.as_boolean() ? "true" : "false";
  if (v.is_integer()) return std::to_string(v.as_integer());
  if (v.is_floating()) return number_text(v.as_floating());
  if (v.is_string()) return "\"" + v.as_string().str + "\"";
  if (v.is_array()) {
    std::string s = "[";
    for (const auto& e : v.as_array()) s += (s.size() > 1 ? ", " : "") + text_of(e);
    return s + "]";
  }
  if (v.is_table()) {
    std::map<std::string, std::string> sorted;
    for (const auto& [k, e] : v.as_table()) sorted[k] = text_of(e);
    std::string s = "{";
    for (const auto& [k, e] : sorted) s += (s.size() > 1 ? ", " : " ") + k + " = " + e;
    return s + " }";
  }
  return "?";
}

std::string type_name(const Value& v) {
  std::ostringstream os;
  os << v.type();
  return os.str();
}

/// Validation state shared by all tables of one file.
struct Context {
  std::string file;
  std::set<const Value*> used;
  std::vector<std::pair<std::string, std::string>> resolved;
  std::deque<Value> defaults;  // parsed defaults (a deque keeps references stable)
};

/// The key pattern of a dotted path: array indices dropped, gas states replaced by STATE.
std::string pattern_of(const std::string& path) {
  std::string p;
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (path[i] == '[') {
      while (i < path.size() && path[i] != ']') ++i;
      continue;
    }
    p += path[i];
  }
  // A uniform initial condition is a gas state itself.
  for (const char* k : {"initial.rho", "initial.u", "initial.v", "initial.w", "initial.p"})
    if (p == k) return "STATE." + p.substr(8);
  for (const char* state :
       {"initial.left.", "initial.right.", "initial.states.", "problem.left.", "problem.right."})
    if (p.starts_with(state) && p.find('.', std::string_view(state).size()) == std::string::npos)
      return "STATE." + p.substr(std::string_view(state).size());
  return p;
}

const KeyDoc* doc_of(const std::string& pattern) {
  for (const auto& k : keys)
    if (k.key == pattern) return &k;
  return nullptr;
}

/// One table of the file being read, with its dotted path.
class Table {
 public:
  Table(Context& ctx, const Value& v, std::string path)
      : ctx_(ctx), v_(v), path_(path), doc_path_(std::move(path)) {}
  /// The same table, its keys documented under `doc_path` (e.g. "initial(sedov)").
  Table typed(std::string doc_path) const {
    Table t = *this;
    t.doc_path_ = std::move(doc_path);
    return t;
  }

  const std::string& path() const { return path_; }
  std::string key(std::string_view k) const {
    return path_.empty() ? std::string(k) : path_ + "." + std::string(k);
  }

  [[noreturn]] void fail(const Value& at, std::string_view k, const std::string& msg) const {
    throw Error(where(at, ctx_.file) + ": key '" + key(k) + "': " + msg);
  }
  [[noreturn]] void fail(std::string_view k, const std::string& msg) const { fail(v_, k, msg); }

  bool has(std::string_view k) const { return v_.as_table().count(std::string(k)) != 0; }

  /// The value of key k, or its default; nullptr if it is optional and absent.
  const Value* get(std::string_view k) {
    const auto& t = v_.as_table();
    if (const auto it = t.find(std::string(k)); it != t.end()) {
      ctx_.used.insert(&it->second);
      return &it->second;
    }
    const std::string pattern =
        pattern_of(doc_path_.empty() ? std::string(k) : doc_path_ + "." + std::string(k));
    const KeyDoc* doc = doc_of(pattern);
    if (!doc) throw std::logic_error("case key '" + pattern + "' missing from the key table");
    if (doc->default_value.empty()) fail(k, "required key missing");
    if (doc->default_value.starts_with("<")) return nullptr;
    std::istringstream is("v = " + std::string(doc->default_value));
    ctx_.defaults.push_back(toml::find(toml::parse(is, "default"), "v"));
    return &ctx_.defaults.back();
  }
  const Value& need(std::string_view k) {
    const Value* v = get(k);
    if (!v) throw std::logic_error("case key '" + key(k) + "' has no default");
    return *v;
  }
  void record(std::string_view k, const Value& v) {
    ctx_.resolved.emplace_back(key(k), text_of(v));
  }
  void record_text(std::string_view k, std::string text) {
    ctx_.resolved.emplace_back(key(k), std::move(text));
  }

  double real_of(const Value& v, std::string_view k) const {
    if (v.is_floating()) return v.as_floating();
    if (v.is_integer()) return static_cast<double>(v.as_integer());
    fail(v, k, "expected a number, got " + type_name(v));
  }
  /// A number in [lo, hi] (open at an end when the flag says so).
  double real(std::string_view k, double lo = -INFINITY, double hi = INFINITY, bool open_lo = false,
              bool open_hi = false) {
    const Value& v = need(k);
    const double x = real_of(v, k);
    check_range(v, k, x, lo, hi, open_lo, open_hi);
    record(k, v);
    return x;
  }
  void check_range(const Value& v, std::string_view k, double x, double lo, double hi, bool open_lo,
                   bool open_hi) const {
    const bool below = open_lo ? !(x > lo) : !(x >= lo);
    const bool above = open_hi ? !(x < hi) : !(x <= hi);
    if (!below && !above) return;
    std::string range = std::string(open_lo ? "(" : "[") + number_text(lo) + ", " +
                        number_text(hi) + (open_hi ? ")" : "]");
    if (std::isinf(hi) && !std::isinf(lo))
      range = (open_lo ? "> " : ">= ") + number_text(lo);
    else if (std::isinf(lo) && !std::isinf(hi))
      range = (open_hi ? "< " : "<= ") + number_text(hi);
    fail(v, k, "value " + text_of(v) + " out of range (must be " + range + ")");
  }
  long integer_of(const Value& v, std::string_view k) const {
    if (!v.is_integer()) fail(v, k, "expected an integer, got " + type_name(v));
    return static_cast<long>(v.as_integer());
  }
  long integer(std::string_view k, long lo, long hi) {
    const Value& v = need(k);
    const long x = integer_of(v, k);
    check_range(v, k, static_cast<double>(x), static_cast<double>(lo), static_cast<double>(hi),
                false, false);
    record(k, v);
    return x;
  }
  bool boolean(std::string_view k) {
    const Value& v = need(k);
    if (!v.is_boolean()) fail(v, k, "expected a boolean, got " + type_name(v));
    record(k, v);
    return v.as_boolean();
  }
  std::string string_of(const Value& v, std::string_view k) const {
    if (!v.is_string()) fail(v, k, "expected a string, got " + type_name(v));
    return v.as_string().str;
  }
  std::string string(std::string_view k) {
    const Value& v = need(k);
    record(k, v);
    return string_of(v, k);
  }
  template <class E, std::size_t N>
  E name_of_value(const Value& v, std::string_view k, const NameTable<E, N>& table,
                  std::string_view what) const {
    try {
      return parse_name(table, string_of(v, k), what);
    } catch (const Error& e) {
      fail(v, k, e.what());
    }
  }
  /// A string value that must be one of `names`.
  template <std::size_t N>
  std::string choice_of(const Value& v, std::string_view k,
                        const std::array<std::string_view, N>& names, std::string_view what) const {
    const std::string s = string_of(v, k);
    if (std::find(names.begin(), names.end(), s) == names.end())
      fail(v, k, "unknown " + std::string(what) + " '" + s + "' (known: " + joined(names) + ")");
    return s;
  }
  template <std::size_t N>
  std::string choice(std::string_view k, const std::array<std::string_view, N>& names,
                     std::string_view what) {
    const Value& v = need(k);
    record(k, v);
    return choice_of(v, k, names, what);
  }
  template <class E, std::size_t N>
  E name(std::string_view k, const NameTable<E, N>& table, std::string_view what) {
    const Value& v = need(k);
    record(k, v);
    return name_of_value(v, k, table, what);
  }
  /// The elements of an array (or a single value, as a list of one), each checked by `f`.
  template <class F>
  auto list(std::string_view k, F f, bool optional = false)
      -> std::vector<decltype(f(std::declval<const Value&>()))> {
    std::vector<decltype(f(std::declval<const Value&>()))> out;
    const Value* v = optional && !has(k) ? nullptr : get(k);
    if (!v) return out;
    if (v->is_array()) {
      if (v->as_array().empty()) fail(*v, k, "must not be empty");
      for (const auto& e : v->as_array()) out.push_back(f(e));
    } else {
      out.push_back(f(*v));
    }
    record(k, *v);
    return out;
  }
  /// A sub-table (required unless it has a default or `optional`).
  std::optional<Table> sub(std::string_view k, bool optional = false) {
    if (!has(k)) {
      if (optional) return std::nullopt;
      fail(k, "required table missing");
    }
    const Value& v = *get(k);
    if (!v.is_table()) fail(v, k, "expected a table, got " + type_name(v));
    return Table(ctx_, v, key(k));
  }
  /// An array of tables ([[k]]); empty when absent.
  std::vector<Table> tables(std::string_view k) {
    std::vector<Table> out;
    if (!has(k)) return out;
    const Value& v = *get(k);
    if (!v.is_array()) fail(v, k, "expected an array of tables, got " + type_name(v));
    const auto& a = v.as_array();
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (!a[i].is_table()) fail(a[i], k, "expected a table, got " + type_name(a[i]));
      out.emplace_back(ctx_, a[i], key(k) + "[" + std::to_string(i) + "]");
    }
    return out;
  }
  const Value& value() const { return v_; }
  Context& context() const { return ctx_; }

 private:
  Context& ctx_;
  const Value& v_;
  std::string path_;
  std::string doc_path_;
};

/// Every key of the file that no reader consumed, as an Error for the first one.
void check_unknown(const Context& ctx, const Value& table, const std::string& path) {
  struct Unknown {
    std::uint_least32_t line;
    std::string message;
  };
  std::vector<Unknown> unknown;
  auto walk = [&](auto& self, const Value& t, const std::string& p) -> void {
    for (const auto& [k, child] : t.as_table()) {
      const std::string full = p.empty() ? k : p + "." + k;
      if (!ctx.used.count(&child)) {
        const bool elsewhere = doc_of(pattern_of(full)) != nullptr;
        unknown.push_back({child.location().line(),
                           where(child, ctx.file) + ": key '" + full + "': " +
                               (elsewhere ? "not used by this case (it belongs to another "
                                            "type or arrangement, or the dimension lacks "
                                            "the axis)"
                                          : "unknown key")});
        continue;
      }
      if (child.is_table()) self(self, child, full);
      if (child.is_array())
        for (std::size_t i = 0; i < child.as_array().size(); ++i)
          if (child.as_array()[i].is_table())
            self(self, child.as_array()[i], full + "[" + std::to_string(i) + "]");
    }
  };
  walk(walk, table, path);
  if (unknown.empty()) return;
  const auto first = std::min_element(unknown.begin(), unknown.end(),
                                      [](const auto& a, const auto& b) { return a.line < b.line; });
  throw Error(first->message);
}

/// A gas state table {rho, u, v, w, p}, velocity components limited to the dimension.
GasState read_state(Table t, int dimension) {
  GasState s;
  s.rho = t.real("rho", 0, INFINITY, true);
  const char* comps[] = {"u", "v", "w"};
  for (int d = 0; d < dimension; ++d) s.v[static_cast<std::size_t>(d)] = t.real(comps[d]);
  s.p = t.real("p", 0, INFINITY, true);
  return s;
}

riemann::State read_state_1d(Table t) {
  const GasState s = read_state(t, 1);
  return {s.rho, s.v[0], s.p};
}

/// A number or one number per axis.
std::array<double, 3> per_axis(Table& t, std::string_view k, int dimension, double lo, bool open_lo,
                               std::array<double, 3> fill) {
  const Value& v = t.need(k);
  std::array<double, 3> out = fill;
  if (v.is_array()) {
    const auto& a = v.as_array();
    if (static_cast<int>(a.size()) != dimension)
      t.fail(v, k,
             "expected " + std::to_string(dimension) + " values (one per axis), got " +
                 std::to_string(a.size()));
    for (std::size_t i = 0; i < a.size(); ++i) {
      out[i] = t.real_of(a[i], k);
      t.check_range(a[i], k, out[i], lo, INFINITY, open_lo, false);
    }
  } else {
    const double x = t.real_of(v, k);
    t.check_range(v, k, x, lo, INFINITY, open_lo, false);
    for (int i = 0; i < dimension; ++i) out[static_cast<std::size_t>(i)] = x;
  }
  t.record(k, v);
  return out;
}

std::array<std::array<Boundary, 2>, 3> read_boundary(Table& t, int dimension) {
  const Value& v = t.need("boundary");
  std::array<std::array<Boundary, 2>, 3> out{};
  auto one = [&](const Value& e) {
    return t.name_of_value(e, "boundary", boundary_names, "boundary");
  };
  auto pair = [&](const Value& e) -> std::array<Boundary, 2> {
    if (e.is_array()) {
      if (e.as_array().size() != 2) t.fail(e, "boundary", "expected [low, high]");
      return {one(e.as_array()[0]), one(e.as_array()[1])};
    }
    const Boundary b = one(e);
    return {b, b};
  };
  if (v.is_array()) {
    if (static_cast<int>(v.as_array().size()) != dimension)
      t.fail(v, "boundary", "expected " + std::to_string(dimension) + " entries (one per axis)");
    for (int d = 0; d < dimension; ++d)
      out[static_cast<std::size_t>(d)] = pair(v.as_array()[static_cast<std::size_t>(d)]);
  } else {
    for (int d = 0; d < dimension; ++d) out[static_cast<std::size_t>(d)] = pair(v);
  }
  t.record("boundary", v);
  return out;
}

bool is_advection(Method m) {
  return m == Method::advection_pwconst || m == Method::advection_pwlin ||
         m == Method::advection_waf;
}

std::string kernel_of(Table& t, const Value& v, std::string_view k) {
  const std::string s = t.string_of(v, k);
  const auto names = kernels::names();
  if (std::find(names.begin(), names.end(), s) == names.end()) {
    std::string known;
    for (auto n : names) known += (known.empty() ? "" : ", ") + std::string(n);
    t.fail(v, k, "unknown kernel '" + s + "' (known: " + known + ")");
  }
  return s;
}

/// The sweep axes of [sweep] (all, with defaults), [quick] (only those given), or of one
/// method's table (only those given, no method axis).
SweepAxes read_axes(Table t, bool optional, bool with_method = true) {
  SweepAxes a;
  a.resolution = t.list(
      "resolution",
      [&](const Value& v) {
        const long n = t.integer_of(v, "resolution");
        t.check_range(v, "resolution", static_cast<double>(n), 2, 1e8, false, false);
        return static_cast<int>(n);
      },
      optional);
  if (with_method)
    a.method = t.list(
        "method",
        [&](const Value& v) { return t.name_of_value(v, "method", method_names, "method"); },
        optional);
  a.kernel = t.list(
      "kernel", [&](const Value& v) { return kernel_of(t, v, "kernel"); }, optional);
  a.eta = t.list(
      "eta",
      [&](const Value& v) {
        const double x = t.real_of(v, "eta");
        t.check_range(v, "eta", x, 0, INFINITY, true, false);
        return x;
      },
      true);
  a.riemann = t.list(
      "riemann",
      [&](const Value& v) {
        return t.choice_of(v, "riemann", riemann::solver_names(), "riemann solver");
      },
      optional);
  a.limiter = t.list(
      "limiter",
      [&](const Value& v) {
        return t.choice_of(v, "limiter", reconstruction::limiter_names(), "limiter");
      },
      optional);
  a.cfl = t.list(
      "cfl",
      [&](const Value& v) {
        const double x = t.real_of(v, "cfl");
        t.check_range(v, "cfl", x, 0, 1, true, false);
        return x;
      },
      optional);
  return a;
}

/// The per-method tables of [sweep] or [quick] (`section`): each names a method of
/// `methods` and gives only axes that method uses.
std::map<Method, SweepAxes> read_method_axes(Table& t, const std::string& section,
                                             const std::vector<Method>& methods) {
  std::map<Method, SweepAxes> out;
  for (const auto& [k, v] : t.value().as_table()) {
    if (!v.is_table()) continue;
    Method m{};
    try {
      m = parse_name(method_names, k, "method");
    } catch (const Error& e) {
      t.fail(v, k, std::string(e.what()) + " (a table in [" + section + "] names a method)");
    }
    if (std::find(methods.begin(), methods.end(), m) == methods.end())
      t.fail(v, k, "names a method that sweep.method does not contain");
    Table mt = t.sub(k)->typed(section + "(METHOD)");
    const Relevance r = relevance(m);
    for (const auto& [axis, used] : {std::pair<std::string_view, bool>{"kernel", r.kernel},
                                     {"eta", r.kernel},
                                     {"riemann", r.riemann},
                                     {"limiter", r.limiter}})
      if (!used && mt.has(axis))
        mt.fail(*mt.get(axis), axis, "method '" + k + "' does not use this axis");
    out[m] = read_axes(mt, true, false);
  }
  return out;
}

Selector read_selector(Table& t, bool riemann_only) {
  Selector s;
  auto opt = [&](std::string_view k) { return t.has(k) ? t.get(k) : nullptr; };
  if (!riemann_only) {
    if (const Value* v = opt("method")) {
      s.method = t.name_of_value(*v, "method", method_names, "method");
      t.record("method", *v);
    }
    if (const Value* v = opt("kernel")) {
      s.kernel = kernel_of(t, *v, "kernel");
      t.record("kernel", *v);
    }
    if (const Value* v = opt("eta")) {
      s.eta = t.real_of(*v, "eta");
      t.record("eta", *v);
    }
    if (const Value* v = opt("limiter")) {
      s.limiter = t.choice_of(*v, "limiter", reconstruction::limiter_names(), "limiter");
      t.record("limiter", *v);
    }
  }
  if (const Value* v = opt("riemann")) {
    s.riemann = t.choice_of(*v, "riemann", riemann::solver_names(), "riemann solver");
    t.record("riemann", *v);
  }
  if (riemann_only)
    if (const Value* v = opt("problem")) {
      s.problem = t.string_of(*v, "problem");
      t.record("problem", *v);
    }
  return s;
}

/// A number that is written in the file or, by default, `fallback` (another key's value, or
/// nothing: then the key is required).
double real_or(Table& t, std::string_view k, std::optional<double> fallback, double lo = -INFINITY,
               bool open_lo = false) {
  if (!t.has(k) && !fallback) t.fail(k, "required key missing");
  if (t.has(k)) return t.real(k, lo, INFINITY, open_lo);
  t.record_text(k, number_text(*fallback));
  return *fallback;
}

std::array<double, 3> point_or(Table& t, std::string_view k, int dimension,
                               std::optional<std::array<double, 3>> fallback) {
  if (!t.has(k) && !fallback) t.fail(k, "required key missing");
  if (t.has(k)) return per_axis(t, k, dimension, -INFINITY, false, {0, 0, 0});
  std::string text = "[";
  for (int d = 0; d < dimension; ++d)
    text += (d ? ", " : "") + number_text((*fallback)[static_cast<std::size_t>(d)]);
  t.record_text(k, text + "]");
  return *fallback;
}

template <class T, class M>
std::optional<M> from_ic(const Scene& s, M T::*member) {
  if (const auto* ic = std::get_if<T>(&s.initial)) return ic->*member;
  return std::nullopt;
}

/// [reference]: its type and the parameters of that type (reference/factory.hpp); gamma and
/// dimension are the scene's, parameters the initial condition shares default to its values.
void read_reference(Table& ref, Case& c) {
  const Scene& s = c.scene;
  const Value& v = ref.need("type");
  c.reference = ref.name("type", reference_names, "reference");
  const std::string type(name_of(reference_names, c.reference));
  Table t = ref.typed("reference(" + type + ")");
  const auto* riemann_ic = std::get_if<RiemannIC>(&s.initial);
  switch (c.reference) {
    case ReferenceType::none:
      return;
    case ReferenceType::advection:
      if (!std::holds_alternative<AdvectionIC>(s.initial))
        ref.fail(v, "type", "advection needs initial.type = advection");
      return;
    case ReferenceType::exact_riemann: {
      if (!riemann_ic || riemann_ic->circular)
        ref.fail(v, "type",
                 "exact-riemann needs initial.type = riemann with a plane discontinuity");
      if (riemann_ic->axis != 0)
        ref.fail(v, "type", "exact-riemann compares along x: needs initial.axis = 0");
      reference::ExactRiemannParams p;
      p.gamma = s.gamma;
      p.axis = riemann_ic->axis;
      p.x0 = riemann_ic->x0;
      p.left = {riemann_ic->left.rho, riemann_ic->left.v, riemann_ic->left.p};
      p.right = {riemann_ic->right.rho, riemann_ic->right.v, riemann_ic->right.p};
      c.reference_params = p;
      return;
    }
    case ReferenceType::sedov: {
      reference::SedovParams p;
      p.dimension = s.dimension;
      p.gamma = s.gamma;
      p.energy = real_or(t, "energy", from_ic(s, &SedovIC::energy), 0, true);
      p.rho0 = real_or(t, "rho0", from_ic(s, &SedovIC::rho0), 0, true);
      p.centre = point_or(t, "centre", s.dimension, from_ic(s, &SedovIC::centre));
      c.reference_params = p;
      return;
    }
    case ReferenceType::noh: {
      reference::NohParams p;
      p.dimension = s.dimension;
      p.gamma = s.gamma;
      p.rho0 = real_or(t, "rho0", from_ic(s, &NohIC::rho0), 0, true);
      p.u0 = real_or(t, "u0", from_ic(s, &NohIC::u0), 0, true);
      p.centre = point_or(t, "centre", s.dimension, from_ic(s, &NohIC::centre));
      c.reference_params = p;
      return;
    }
    case ReferenceType::sound_wave: {
      reference::SoundWaveParams p;
      p.gamma = s.gamma;
      const auto axis = from_ic(s, &SoundWaveIC::axis);
      if (!axis && !t.has("axis")) t.fail("axis", "required key missing");
      p.axis = t.has("axis") ? static_cast<int>(t.integer("axis", 0, s.dimension - 1)) : *axis;
      if (!t.has("axis")) t.record_text("axis", std::to_string(*axis));
      p.rho0 = real_or(t, "rho0", from_ic(s, &SoundWaveIC::rho0), 0, true);
      p.p0 = real_or(t, "p0", from_ic(s, &SoundWaveIC::p0), 0, true);
      p.amplitude = real_or(t, "amplitude", from_ic(s, &SoundWaveIC::amplitude));
      p.wavelength = real_or(t, "wavelength", from_ic(s, &SoundWaveIC::wavelength), 0, true);
      const auto standing = from_ic(s, &SoundWaveIC::standing);
      if (!standing && !t.has("standing")) t.fail("standing", "required key missing");
      p.standing = t.has("standing") ? t.boolean("standing") : *standing;
      c.reference_params = p;
      return;
    }
    case ReferenceType::gresho: {
      if (s.dimension != 2) ref.fail(v, "type", "gresho needs dimension = 2");
      reference::GreshoParams p;
      p.rho0 = real_or(t, "rho0", from_ic(s, &GreshoIC::rho0), 0, true);
      p.p0 = real_or(t, "p0", from_ic(s, &GreshoIC::p0), 0, true);
      p.centre = point_or(t, "centre", s.dimension, from_ic(s, &GreshoIC::centre));
      p.box = {s.box[0], s.box[1]};
      p.periodic = s.boundary[0][0] == Boundary::periodic && s.boundary[1][0] == Boundary::periodic;
      c.reference_params = p;
      return;
    }
    case ReferenceType::constant_acceleration: {
      // Without sources the acceleration is zero: the uniform state itself (uniform cases).
      if (s.sources.type != SourceType::constant && s.sources.type != SourceType::none)
        ref.fail(v, "type", "constant-acceleration needs sources.type = constant or none");
      const auto* u = std::get_if<UniformIC>(&s.initial);
      reference::ConstantAccelerationParams p;
      p.rho0 = real_or(t, "rho0", u ? std::optional(u->state.rho) : std::nullopt, 0, true);
      p.v0 = point_or(t, "v0", s.dimension, u ? std::optional(u->state.v) : std::nullopt);
      p.p0 = real_or(t, "p0", u ? std::optional(u->state.p) : std::nullopt, 0, true);
      p.acceleration = s.sources.acceleration;
      p.axis = static_cast<int>(t.integer("axis", 0, s.dimension - 1));
      p.amplitude = t.real("amplitude", -1, 1, true, true);
      p.wavelength = t.real("wavelength", 0, INFINITY, true);
      c.reference_params = p;
      return;
    }
    case ReferenceType::converged_grid: {
      if (std::holds_alternative<AdvectionIC>(s.initial))
        ref.fail(v, "type", "converged-grid needs a gas initial condition");
      MethodChoice& r = c.reference_run;
      const Value& m = t.need("method");
      r.method = t.name("method", method_names, "method");
      if (r.method != Method::grid_godunov && r.method != Method::grid_waf &&
          r.method != Method::grid_muscl)
        t.fail(m, "method", "must be a grid Euler method (grid-godunov, grid-waf, grid-muscl)");
      r.resolution = static_cast<int>(t.integer("resolution", 4, 100000000));
      r.riemann = t.choice("riemann", riemann::solver_names(), "riemann solver");
      r.limiter = t.choice("limiter", reconstruction::limiter_names(), "limiter");
      r.cfl = t.real("cfl", 0, 1, true, false);
      return;
    }
    case ReferenceType::hydrostatic: {
      reference::HydrostaticParams p;
      const int axis = from_ic(s, &HydrostaticIC::axis).value_or(1);
      p.axis = t.has("axis") ? static_cast<int>(t.integer("axis", 0, s.dimension - 1)) : axis;
      if (!t.has("axis")) t.record_text("axis", std::to_string(axis));
      // Without a hydrostatic initial condition: the defaults the key table states.
      p.g = real_or(t, "g", from_ic(s, &HydrostaticIC::g).value_or(1.0), 0, true);
      p.rho0 = real_or(t, "rho0", from_ic(s, &HydrostaticIC::rho0).value_or(1.0), 0, true);
      p.p0 = real_or(t, "p0", from_ic(s, &HydrostaticIC::p0).value_or(1.0), 0, true);
      p.y0 = real_or(t, "y0", from_ic(s, &HydrostaticIC::y0).value_or(0.0));
      // The scene must apply the gravity the atmosphere balances: g to -axis (constant), or
      // in 1D a radial field of magnitude g towards y0 (compare x >= y0, where it is -g).
      const bool constant =
          s.sources.type == SourceType::constant &&
          std::abs(s.sources.acceleration[static_cast<std::size_t>(p.axis)] + p.g) <= 1e-12 * p.g;
      const bool radial = s.sources.type == SourceType::radial && s.dimension == 1 &&
                          std::abs(s.sources.radial + p.g) <= 1e-12 * p.g &&
                          std::abs(p.y0 - 0.5 * s.box[0]) <= 1e-12 * s.box[0];
      if (!constant && !radial)
        ref.fail(v, "type",
                 "hydrostatic needs sources.acceleration = -g along the axis, or in 1D "
                 "sources.radial = -g about y0 = the box centre");
      c.reference_params = p;
      return;
    }
  }
}

/// The reference's centre, if it has one.
std::optional<std::array<double, 3>> reference_centre(const Case& c) {
  if (!c.reference_params) return std::nullopt;
  if (const auto* p = std::get_if<reference::SedovParams>(&*c.reference_params)) return p->centre;
  if (const auto* p = std::get_if<reference::NohParams>(&*c.reference_params)) return p->centre;
  if (const auto* p = std::get_if<reference::GreshoParams>(&*c.reference_params)) return p->centre;
  return std::nullopt;
}

/// compare.centre, compare.radius, compare.exclude_jump_width.
void read_compare_geometry(std::optional<Table>& cmp, Case& c) {
  const Scene& s = c.scene;
  const std::array<double, 3> box_centre{0.5 * s.box[0], 0.5 * s.box[1], 0.5 * s.box[2]};
  const auto fallback = reference_centre(c).value_or(box_centre);
  if (!cmp) {
    c.centre = fallback;
    return;
  }
  c.centre = point_or(*cmp, "centre", s.dimension, fallback);
  if (cmp->has("radius")) {
    const Value& v = cmp->need("radius");
    if (!v.is_array() || v.as_array().size() != 2) cmp->fail(v, "radius", "expected [low, high]");
    const std::array<double, 2> r{cmp->real_of(v.as_array()[0], "radius"),
                                  cmp->real_of(v.as_array()[1], "radius")};
    if (!(r[0] >= 0 && r[0] < r[1])) cmp->fail(v, "radius", "must satisfy 0 <= low < high");
    cmp->record("radius", v);
    c.radius = r;
  }
  c.exclude_jump_width = cmp->real("exclude_jump_width", 0, INFINITY);
  if (cmp->has("front_density")) c.front_density = cmp->real("front_density", 0, INFINITY, true);
}

void read_simulation(Table& root, Case& c) {
  Scene& s = c.scene;
  s.dimension = static_cast<int>(root.integer("dimension", 1, 3));
  s.gamma = root.real("gamma", 1, INFINITY, true);
  s.t_end = root.real("t_end", 0, INFINITY, true);
  s.box = per_axis(root, "box", s.dimension, 0, true, {1, 1, 1});
  s.boundary = read_boundary(root, s.dimension);

  Table init = *root.sub("initial");
  const std::string type = init.string("type");
  bool advection_ic = false;
  if (type == "riemann") {
    RiemannIC ic;
    ic.axis = static_cast<int>(init.integer("axis", 0, s.dimension - 1));
    ic.circular = init.boolean("circular");
    if (ic.circular)
      ic.radius = init.real("radius", 0, INFINITY, true);
    else
      ic.x0 = init.real("x0", 0, s.box[static_cast<std::size_t>(ic.axis)]);
    ic.left = read_state(*init.sub("left"), s.dimension);
    ic.right = read_state(*init.sub("right"), s.dimension);
    s.initial = ic;
  } else if (type == "piecewise") {
    Table t = init.typed("initial(piecewise)");
    PiecewiseIC ic;
    ic.axis = static_cast<int>(t.integer("axis", 0, s.dimension - 1));
    const double length = s.box[static_cast<std::size_t>(ic.axis)];
    double last = 0;
    ic.interfaces = t.list("interfaces", [&](const Value& v) {
      const double x = t.real_of(v, "interfaces");
      t.check_range(v, "interfaces", x, 0, length, true, true);
      if (!(x > last)) t.fail(v, "interfaces", "must increase");
      return last = x;
    });
    for (Table st : t.tables("states")) ic.states.push_back(read_state(st, s.dimension));
    if (ic.states.size() != ic.interfaces.size() + 1)
      t.fail(t.need("states"), "states",
             "expected " + std::to_string(ic.interfaces.size() + 1) +
                 " states (one more than interfaces), got " + std::to_string(ic.states.size()));
    s.initial = ic;
  } else if (type == "uniform") {
    s.initial = UniformIC{read_state(init, s.dimension)};
  } else if (type == "advection") {
    AdvectionIC ic;
    const Value& p = init.need("profile");
    const std::string profile = init.string("profile");
    if (profile == "sine")
      ic.profile = AdvectionIC::Profile::sine;
    else if (profile == "gaussian")
      ic.profile = AdvectionIC::Profile::gaussian;
    else if (profile == "square")
      ic.profile = AdvectionIC::Profile::square;
    else
      init.fail(p, "profile", "unknown profile '" + profile + "' (known: sine, gaussian, square)");
    ic.velocity = init.real("velocity");
    ic.amplitude = init.real("amplitude");
    ic.base = init.real("base");
    if (ic.profile != AdvectionIC::Profile::sine) ic.width = init.real("width", 0, INFINITY, true);
    s.initial = ic;
    advection_ic = true;
  } else if (type == "sedov") {
    Table t = init.typed("initial(sedov)");
    SedovIC ic;
    ic.rho0 = t.real("rho0", 0, INFINITY, true);
    ic.p0 = t.real("p0", 0, INFINITY, true);
    ic.energy = t.real("energy", 0, INFINITY, true);
    ic.radius_cells = t.real("radius_cells", 0, INFINITY);
    if (ic.radius_cells == 0) ic.radius = t.real("radius", 0, INFINITY, true);
    ic.centre = per_axis(t, "centre", s.dimension, -INFINITY, false, {0, 0, 0});
    s.initial = ic;
  } else if (type == "noh") {
    Table t = init.typed("initial(noh)");
    NohIC ic;
    ic.rho0 = t.real("rho0", 0, INFINITY, true);
    ic.u0 = t.real("u0", 0, INFINITY, true);
    ic.p0 = t.real("p0", 0, INFINITY, true);
    ic.centre = per_axis(t, "centre", s.dimension, -INFINITY, false, {0, 0, 0});
    s.initial = ic;
  } else if (type == "gresho") {
    Table t = init.typed("initial(gresho)");
    if (s.dimension != 2) init.fail(init.need("type"), "type", "gresho needs dimension = 2");
    GreshoIC ic;
    ic.rho0 = t.real("rho0", 0, INFINITY, true);
    ic.p0 = t.real("p0", 0, INFINITY, true);
    ic.centre = {0.5 * s.box[0], 0.5 * s.box[1], 0};
    if (t.has("centre"))
      ic.centre = per_axis(t, "centre", s.dimension, -INFINITY, false, {0, 0, 0});
    else
      t.record_text("centre",
                    "[" + number_text(ic.centre[0]) + ", " + number_text(ic.centre[1]) + "]");
    s.initial = ic;
  } else if (type == "sound-wave") {
    Table t = init.typed("initial(sound-wave)");
    SoundWaveIC ic;
    ic.axis = static_cast<int>(t.integer("axis", 0, s.dimension - 1));
    ic.rho0 = t.real("rho0", 0, INFINITY, true);
    ic.p0 = t.real("p0", 0, INFINITY, true);
    ic.amplitude = t.real("amplitude", -1e-2, 1e-2);
    ic.wavelength = s.box[static_cast<std::size_t>(ic.axis)];
    if (t.has("wavelength"))
      ic.wavelength = t.real("wavelength", 0, INFINITY, true);
    else
      t.record_text("wavelength", number_text(ic.wavelength));
    ic.standing = t.boolean("standing");
    s.initial = ic;
  } else if (type == "kelvin-helmholtz") {
    Table t = init.typed("initial(kelvin-helmholtz)");
    if (s.dimension != 2)
      init.fail(init.need("type"), "type", "kelvin-helmholtz needs dimension = 2");
    KelvinHelmholtzIC ic;
    ic.rho1 = t.real("rho1", 0, INFINITY, true);
    ic.rho2 = t.real("rho2", 0, INFINITY, true);
    ic.u1 = t.real("u1");
    ic.u2 = t.real("u2");
    ic.width = t.real("width", 0, INFINITY, true);
    ic.p = t.real("p", 0, INFINITY, true);
    ic.amplitude = t.real("amplitude");
    ic.wavelength = t.real("wavelength", 0, INFINITY, true);
    s.initial = ic;
  } else if (type == "hydrostatic") {
    Table t = init.typed("initial(hydrostatic)");
    HydrostaticIC ic;
    ic.axis = s.dimension - 1;
    if (t.has("axis"))
      ic.axis = static_cast<int>(t.integer("axis", 0, s.dimension - 1));
    else
      t.record_text("axis", std::to_string(ic.axis));
    ic.g = t.real("g", 0, INFINITY, true);
    ic.rho0 = t.real("rho0", 0, INFINITY, true);
    ic.p0 = t.real("p0", 0, INFINITY, true);
    ic.y0 = t.real("y0");
    ic.mirrored = t.boolean("mirrored");
    s.initial = ic;
  } else {
    init.fail(init.need("type"), "type",
              "unknown initial condition '" + type +
                  "' (known: riemann, piecewise, uniform, advection, sedov, noh, gresho, "
                  "sound-wave, "
                  "kelvin-helmholtz, hydrostatic)");
  }

  if (!advection_ic) {
    s.arrangement = init.name("arrangement", arrangement_names, "arrangement");
    if (type == "riemann" && s.arrangement != Arrangement::cubic)
      init.fail(init.need("arrangement"), "arrangement",
                "riemann places a cubic lattice per state: only \"cubic\" is supported");
    if (s.arrangement == Arrangement::glass)
      for (int d = 0; d < s.dimension; ++d)
        if (s.boundary[d][0] != Boundary::periodic)
          init.fail(init.need("arrangement"), "arrangement",
                    "glass is relaxed in a periodic box: needs boundary = \"periodic\" on "
                    "every axis");
    if (s.arrangement == Arrangement::random || s.arrangement == Arrangement::glass)
      s.seed =
          static_cast<std::uint64_t>(init.integer("seed", 0, std::numeric_limits<long>::max()));
  }

  if (auto src = root.sub("sources", true)) {
    s.sources.type = src->name("type", source_names, "source");
    if (s.sources.type == SourceType::constant)
      s.sources.acceleration =
          per_axis(*src, "acceleration", s.dimension, -INFINITY, false, {0, 0, 0});
    if (s.sources.type == SourceType::radial) s.sources.radial = src->real("radial");
    if (s.sources.type != SourceType::none)
      s.sources.integrator = src->name("integrator", integrator_names, "integrator");
  }

  if (auto ser = root.sub("series", true)) {
    SeriesSpec sp;
    const Value& m = ser->need("measure");
    sp.measure = ser->name("measure", series_measure_names, "series measure");
    if (sp.measure == SeriesMeasure::mode_amplitude &&
        !std::holds_alternative<KelvinHelmholtzIC>(s.initial))
      ser->fail(m, "measure", "mode-amplitude needs initial.type = kelvin-helmholtz");
    double last = -1;
    sp.times = ser->list("times", [&](const Value& v) {
      const double x = ser->real_of(v, "times");
      ser->check_range(v, "times", x, 0, s.t_end, false, false);
      if (!(x > last)) ser->fail(v, "times", "must increase");
      return last = x;
    });
    sp.fit = {sp.times.front(), sp.times.back()};
    if (ser->has("fit")) {
      const Value& v = ser->need("fit");
      if (!v.is_array() || v.as_array().size() != 2) ser->fail(v, "fit", "expected [t0, t1]");
      sp.fit = {ser->real_of(v.as_array()[0], "fit"), ser->real_of(v.as_array()[1], "fit")};
      ser->record("fit", v);
    } else {
      ser->record_text("fit", "[" + number_text(sp.fit[0]) + ", " + number_text(sp.fit[1]) + "]");
    }
    const auto inside = std::count_if(sp.times.begin(), sp.times.end(),
                                      [&](double x) { return x >= sp.fit[0] && x <= sp.fit[1]; });
    if (inside < 3)
      ser->fail(ser->has("fit") ? ser->need("fit") : ser->need("times"), "fit",
                "a growth rate needs at least 3 series.times inside series.fit");
    s.output_times = sp.times;
    c.series = sp;
  }

  if (auto ref = root.sub("reference", true)) read_reference(*ref, c);

  std::vector<Field> allowed =
      advection_ic ? std::vector<Field>{Field::q}
                   : std::vector<Field>{Field::rho, Field::u, Field::p, Field::vphi};
  if (c.series) allowed.push_back(Field::growth);
  std::optional<Table> cmp = root.sub("compare", true);
  if (cmp && cmp->has("fields")) {
    c.fields = cmp->list("fields", [&](const Value& v) {
      const Field f = cmp->name_of_value(v, "fields", field_names, "field");
      if (std::find(allowed.begin(), allowed.end(), f) == allowed.end())
        cmp->fail(v, "fields",
                  std::string("field '") + std::string(name_of(field_names, f)) +
                      "' does not exist for this initial condition" +
                      (f == Field::growth ? " (growth needs [series])" : ""));
      return f;
    });
  } else {
    c.fields = advection_ic ? allowed : std::vector<Field>{Field::rho, Field::u, Field::p};
    std::string text = "[";
    for (Field f : c.fields)
      text += (text.size() > 1 ? ", \"" : "\"") + std::string(name_of(field_names, f)) + "\"";
    c.resolved.emplace_back("compare.fields", text + "]");
  }
  c.region = {0, s.box[0]};
  if (cmp && cmp->has("region")) {
    const Value& v = cmp->need("region");
    if (!v.is_array() || v.as_array().size() != 2) cmp->fail(v, "region", "expected [low, high]");
    c.region = {cmp->real_of(v.as_array()[0], "region"), cmp->real_of(v.as_array()[1], "region")};
    if (!(c.region[0] >= 0 && c.region[1] <= s.box[0] && c.region[0] < c.region[1]))
      cmp->fail(v, "region", "must satisfy 0 <= low < high <= box along x");
    cmp->record("region", v);
  } else {
    c.resolved.emplace_back("compare.region",
                            "[" + number_text(c.region[0]) + ", " + number_text(c.region[1]) + "]");
  }
  read_compare_geometry(cmp, c);

  Table sweep = *root.sub("sweep");
  c.sweep = read_axes(sweep, false);
  for (std::size_t i = 0; i < c.sweep.method.size(); ++i)
    if (is_advection(c.sweep.method[i]) != advection_ic)
      sweep.fail(sweep.need("method"), "method",
                 "method '" + std::string(name_of(method_names, c.sweep.method[i])) +
                     (advection_ic ? "' solves the Euler equations but initial.type = advection"
                                   : "' solves the advection equation but initial.type = " + type));
  c.sweep_of = read_method_axes(sweep, "sweep", c.sweep.method);
  if (auto quick = root.sub("quick", true)) {
    c.quick = read_axes(*quick, true);
    c.quick_of = read_method_axes(*quick, "quick", c.sweep.method);
  }

  if (auto t = root.sub("sph", true)) {
    c.sph.alpha = t->real("alpha", 0);
    c.sph.beta = t->real("beta", 0);
    c.sph.balsara = t->boolean("balsara");
    c.sph.alpha_switch = t->name("alpha_switch", viscosity_switch_names, "viscosity switch");
    c.sph.alpha_min = t->real("alpha_min", 0, c.sph.alpha);
    c.sph.alpha_decay = t->real("alpha_decay", 0, INFINITY, true);
    c.sph.conduction = t->real("conduction", 0);
  }

  if (auto ml = root.sub("meshless", true)) {
    c.meshless.pairwise_limiter = ml->boolean("pairwise_limiter");
    c.meshless.condition_limit = ml->real("condition_limit", 1, INFINITY);
    c.meshless.degenerate_limit = ml->real("degenerate_limit", 1, INFINITY);
    if (!(c.meshless.degenerate_limit >= c.meshless.condition_limit))
      ml->fail(ml->need("degenerate_limit"), "degenerate_limit",
               "must be >= meshless.condition_limit");
    c.meshless.face_closure = ml->name("face_closure", face_closure_names, "face closure");
    c.meshless.dual_energy = ml->real("dual_energy", 0, 1, false, true);
  }

  if (auto lim = root.sub("limits", true)) {
    c.limits.wall_seconds = lim->real("wall_seconds", 0, INFINITY, true);
    c.limits.max_steps = lim->integer("max_steps", 1, std::numeric_limits<long>::max());
    c.limits.min_dt_fraction = lim->real("min_dt_fraction", 0, 1, true, true);
  }

  if (auto ex = root.sub("expect", true)) {
    c.expect.allow_unstable = ex->boolean("allow_unstable");
    auto check_method = [&](Table& t, const Selector& sel) {
      if (sel.method && std::find(c.sweep.method.begin(), c.sweep.method.end(), *sel.method) ==
                            c.sweep.method.end())
        t.fail(t.need("method"), "method", "selects a method that sweep.method does not contain");
    };
    auto field_of = [&](Table& t) {
      const Value& v = t.need("field");
      const Field f = t.name("field", field_names, "field");
      if (std::find(c.fields.begin(), c.fields.end(), f) == c.fields.end())
        t.fail(v, "field", "field is not in compare.fields");
      return f;
    };
    for (Table t : ex->tables("order")) {
      OrderBound b;
      b.select = read_selector(t, false);
      check_method(t, b.select);
      b.field = field_of(t);
      b.norm = t.name("norm", norm_names, "norm");
      if (t.has("min")) b.min = t.real("min");
      if (t.has("max")) b.max = t.real("max");
      if (!b.min && !b.max) t.fail("min", "an order bound needs min or max");
      c.expect.order.push_back(b);
    }
    for (Table t : ex->tables("error")) {
      ErrorBound b;
      b.select = read_selector(t, false);
      check_method(t, b.select);
      b.field = field_of(t);
      b.norm = t.name("norm", norm_names, "norm");
      if (t.has("resolution"))
        b.resolution = static_cast<int>(t.integer("resolution", 2, 100000000));
      b.max = t.real("max", 0, INFINITY, true);
      c.expect.error.push_back(b);
    }
    for (Table t : ex->tables("status")) {
      StatusBound b;
      b.select = read_selector(t, false);
      check_method(t, b.select);
      b.status = t.name("status", status_names, "status");
      b.reason = t.string("reason");
      c.expect.status.push_back(b);
    }
    for (Table t : ex->tables("front")) {
      FrontBound b;
      b.select = read_selector(t, false);
      check_method(t, b.select);
      if (!c.front_density) t.fail("max_cells", "a front bound needs compare.front_density");
      b.max_cells = t.real("max_cells", 0, INFINITY, true);
      c.expect.front.push_back(b);
    }
  }
}

void read_riemann_solvers(Table& root, Case& c) {
  c.scene.gamma = root.real("gamma", 1, INFINITY, true);
  c.solvers = root.list("solvers", [&](const Value& v) {
    return root.choice_of(v, "solvers", riemann::solver_names(), "riemann solver");
  });
  c.points = static_cast<int>(root.integer("points", 2, 10000000));
  std::vector<Table> problems = root.tables("problem");
  if (problems.empty()) root.fail("problem", "required: at least one [[problem]]");
  for (Table t : problems) {
    RiemannProblem p;
    p.name = t.string("name");
    p.left = read_state_1d(*t.sub("left"));
    p.right = read_state_1d(*t.sub("right"));
    p.x0 = t.real("x0", 0, 1);
    p.t = t.real("t", 0, INFINITY, true);
    c.problems.push_back(p);
  }
  if (auto ex = root.sub("expect", true))
    for (Table t : ex->tables("star")) {
      StarBound b;
      b.select = read_selector(t, true);
      if (b.select.problem &&
          std::none_of(c.problems.begin(), c.problems.end(),
                       [&](const RiemannProblem& p) { return p.name == *b.select.problem; }))
        t.fail(t.need("problem"), "problem", "no [[problem]] has this name");
      b.max_star = t.real("max_star", 0, INFINITY, true);
      if (t.has("max_profile")) b.max_profile = t.real("max_profile", 0, INFINITY, true);
      c.expect.star.push_back(b);
    }
}

void read_kernel_checks(Table& root, Case& c) {
  std::optional<Table> ex = root.sub("expect", true);
  Value empty = toml::table{};
  Table t = ex ? *ex : Table(root.context(), empty, "expect");
  c.expect.kernels.norm_error = t.real("max_norm_error", 0, INFINITY, true);
  c.expect.kernels.gamma_error = t.real("max_gamma_error", 0, INFINITY, true);
  if (t.has("max_derivative_error"))
    c.expect.kernels.derivative_error = t.real("max_derivative_error", 0, INFINITY, true);
}

void read_integrator_order(Table& root, Case& c) {
  c.scene.t_end = root.real("t_end", 0, INFINITY, true);
  c.integrators = root.list("integrators", [&](const Value& v) {
    return root.name_of_value(v, "integrators", integrator_names, "integrator");
  });
  c.dts = root.list("dts", [&](const Value& v) {
    const double x = root.real_of(v, "dts");
    root.check_range(v, "dts", x, 0, c.scene.t_end, true, false);
    return x;
  });
  if (c.dts.size() < 3) root.fail(root.need("dts"), "dts", "a fit needs at least 3 step sizes");
  if (auto ex = root.sub("expect", true))
    for (Table t : ex->tables("integrator")) {
      IntegratorBound b;
      if (t.has("integrator")) b.integrator = t.name("integrator", integrator_names, "integrator");
      if (t.has("min")) b.min = t.real("min");
      if (t.has("max")) b.max = t.real("max");
      if (!b.min && !b.max) t.fail("min", "an order bound needs min or max");
      c.expect.integrator.push_back(b);
    }
}

/// Splits "a.b.c=value" and inserts the value (parsed as TOML, else as a string) into root.
void apply_set(Value& root, const std::string& set) {
  const auto eq = set.find('=');
  if (eq == std::string::npos || eq == 0)
    throw Error("--set '" + set + "': expected dotted.key=value");
  const std::string key = set.substr(0, eq), text = set.substr(eq + 1);
  Value value;
  try {
    std::istringstream is("v = " + text);
    value = toml::find(toml::parse(is, "--set"), "v");
  } catch (const std::exception&) {
    std::string escaped;
    for (char ch : text)
      escaped += (ch == '"' || ch == '\\') ? std::string("\\") + ch : std::string(1, ch);
    std::istringstream is("v = \"" + escaped + "\"");
    value = toml::find(toml::parse(is, "--set"), "v");
  }
  Value* t = &root;
  std::size_t start = 0;
  while (true) {
    const auto dot = key.find('.', start);
    const std::string part =
        key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (part.empty()) throw Error("--set '" + set + "': empty key part");
    if (!t->is_table())
      throw Error("--set: key '" + key + "': '" + key.substr(0, start - 1) + "' is not a table");
    auto& table = t->as_table();
    if (dot == std::string::npos) {
      table[part] = value;
      return;
    }
    if (!table.count(part)) table[part] = toml::table{};
    t = &table[part];
    start = dot + 1;
  }
}

/// The first line of a toml11 message, without its "[error]" prefix.
std::string first_line(std::string s) {
  s = s.substr(0, s.find('\n'));
  if (s.starts_with("[error] ")) s = s.substr(8);
  return s;
}

}  // namespace

std::span<const KeyDoc> case_keys() {
  return keys;
}

Case load_case(const std::filesystem::path& path, const std::vector<std::string>& sets) {
  const std::string file = path.string();
  if (!std::filesystem::is_regular_file(path)) throw Error(file + ": no such case file");
  Value root;
  try {
    root = toml::parse(path);
  } catch (const toml::syntax_error& e) {
    throw Error(file + ":" + std::to_string(e.location().line()) +
                ": malformed TOML: " + first_line(e.what()));
  } catch (const std::exception& e) {
    throw Error(file + ": cannot read: " + first_line(e.what()));
  }
  for (const auto& s : sets) apply_set(root, s);

  Context ctx{file, {}, {}, {}};
  Table t(ctx, root, "");
  Case c;
  c.file = path;
  c.name = t.has("name") ? t.string("name") : path.stem().string();
  if (!t.has("name")) t.record_text("name", "\"" + c.name + "\"");
  c.description = t.string("description");
  c.type = t.name("type", case_type_names, "case type");
  if (c.type == CaseType::simulation)
    read_simulation(t, c);
  else if (c.type == CaseType::riemann_solvers)
    read_riemann_solvers(t, c);
  else if (c.type == CaseType::kernel_checks)
    read_kernel_checks(t, c);
  else
    read_integrator_order(t, c);
  check_unknown(ctx, root, "");
  c.resolved = std::move(ctx.resolved);
  return c;
}

std::vector<std::filesystem::path> case_folders(const std::filesystem::path& argv0) {
  std::vector<std::filesystem::path> out;
  const std::filesystem::path source = std::filesystem::path(HYDRO_SOURCE_DIR) / "cases";
  if (std::filesystem::is_directory(source)) out.push_back(source);
  if (!argv0.empty()) {
    std::error_code ec;
    auto dir = std::filesystem::weakly_canonical(argv0, ec).parent_path();
    for (int up = 0; up < 5 && !dir.empty(); ++up, dir = dir.parent_path()) {
      const auto candidate = dir / "cases";
      if (std::filesystem::is_directory(candidate) &&
          std::find(out.begin(), out.end(), candidate) == out.end()) {
        out.push_back(candidate);
        break;
      }
      if (dir == dir.parent_path()) break;
    }
  }
  return out;
}

std::vector<std::filesystem::path> list_cases(const std::filesystem::path& argv0) {
  std::vector<std::filesystem::path> out;
  const auto folders = case_folders(argv0);
  if (folders.empty()) return out;
  for (const auto& e : std::filesystem::directory_iterator(folders.front()))
    if (e.path().extension() == ".toml") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

std::filesystem::path find_case(const std::string& name_or_path,
                                const std::filesystem::path& argv0) {
  const std::filesystem::path p(name_or_path);
  if (std::filesystem::is_regular_file(p)) return p;
  for (const auto& folder : case_folders(argv0))
    if (std::filesystem::is_regular_file(folder / (name_or_path + ".toml")))
      return folder / (name_or_path + ".toml");
  std::string known;
  for (const auto& f : list_cases(argv0)) known += (known.empty() ? "" : ", ") + f.stem().string();
  throw Error("no case '" + name_or_path + "' (known: " + known + "; or give a path)");
}

std::vector<std::filesystem::path> find_cases(const std::string& name,
                                              const std::filesystem::path& argv0) {
  std::vector<std::filesystem::path> family;
  for (const auto& f : list_cases(argv0))
    if (f.stem().string().starts_with(name + "-")) family.push_back(f);
  try {
    return {find_case(name, argv0)};
  } catch (const Error&) {
    if (family.empty()) throw;
  }
  return family;
}

std::string show_case(const Case& c) {
  std::ostringstream os;
  os << "# " << c.file.string() << ", fully resolved (each line works as --set key=value)\n";
  for (const auto& [k, v] : c.resolved) os << k << " = " << v << '\n';
  os << "\n# every case key: default (\"required\" when none), meaning\n";
  for (const auto& k : keys)
    os << "# " << k.key << " = " << (k.default_value.empty() ? "required" : k.default_value)
       << "  -- " << k.meaning << '\n';
  return os.str();
}

}  // namespace hydro::verification
