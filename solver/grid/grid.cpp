// The grid driver: validation, the uniform mesh, the time loop (CFL step, Strang splitting of
// the axes and of the sources, exact end at t_end, stability and limit checks) and the
// snapshot. The physics of each scheme is in euler.hpp and advection.hpp; the sweep they all
// share is in sweep.hpp.
#include "solver/grid/grid.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "solver/choices.hpp"
#include "solver/error.hpp"
#include "solver/first_error.hpp"
#include "solver/grid/advection.hpp"
#include "solver/grid/euler.hpp"
#include "solver/grid/sweep.hpp"
#include "solver/ic/initial_state.hpp"
#include "solver/loop.hpp"
#include "solver/sources/sources.hpp"

namespace hydro::grid {
namespace {

/// The uniform mesh: cells per axis, cell sizes, and the flat index (x fastest).
struct Mesh {
  int dim = 1;
  std::array<int, 3> shape{1, 1, 1};
  std::array<double, 3> dx{1, 1, 1};
  std::array<long, 3> stride{1, 1, 1};
  long cells = 1;

  Mesh(const Scene& scene, int resolution) : dim(scene.dimension) {
    for (int d = 0; d < dim; ++d) {
      // Cells as close to cubes as the box allows, `resolution` along x.
      shape[d] =
          d == 0 ? resolution
                 : std::max(
                       1, static_cast<int>(std::lround(resolution * scene.box[d] / scene.box[0])));
      dx[d] = scene.box[d] / shape[d];
    }
    stride = {1, shape[0], static_cast<long>(shape[0]) * shape[1]};
    cells = static_cast<long>(shape[0]) * shape[1] * shape[2];
  }
  std::array<int, 3> index(long c) const {
    return {static_cast<int>(c % shape[0]), static_cast<int>((c / shape[0]) % shape[1]),
            static_cast<int>(c / stride[2])};
  }
  std::array<double, 3> centre(long c) const {
    const auto i = index(c);
    std::array<double, 3> x{0, 0, 0};
    for (int d = 0; d < dim; ++d) x[d] = (i[d] + 0.5) * dx[d];
    return x;
  }
  std::string describe(long c) const {
    std::ostringstream out;
    out.precision(6);
    const auto i = index(c);
    const auto x = centre(c);
    out << "cell " << c << " (index";
    for (int d = 0; d < dim; ++d) out << ' ' << i[d];
    out << ", x";
    for (int d = 0; d < dim; ++d) out << ' ' << x[d];
    out << ')';
    return out.str();
  }
};

template <int Dim>
Vec<Dim> to_vec(const std::array<double, 3>& x) {
  Vec<Dim> v;
  for (int d = 0; d < Dim; ++d) v[d] = x[d];
  return v;
}

// --- What differs between the systems: initial state, signal speed, sources, output. ---

template <int Dim>
Conserved<Dim> initial_state(const Euler<Dim>& sys, const Scene& scene,
                             const std::array<double, 3>& x, double dx) {
  const GasState s = ic::gas_state_at(scene, x, dx);
  Primitive<Dim> w;
  w.rho = s.rho;
  w.p = s.p;
  for (int d = 0; d < Dim; ++d) w.v[d] = s.v[d];
  return sys.gas.to_conserved(w);
}
double initial_state(const Advection&, const Scene& scene, const std::array<double, 3>& x, double) {
  return std::get<AdvectionIC>(scene.initial).value_at(x[0], scene.box[0]);
}

/// Raises speed[d] to the signal speed |v_d| + a of state u along each axis d; sets `why` if
/// the state is unphysical.
template <int Dim>
void max_signal_speeds(const Euler<Dim>& sys, const Conserved<Dim>& u, std::array<double, 3>& speed,
                       std::string& why) {
  const Primitive<Dim> w = sys.gas.to_primitive(u);
  if (!physical(w)) {
    why = unphysical(w);
    return;
  }
  const double a = sys.gas.sound_speed(w.rho, w.p);
  for (int d = 0; d < Dim; ++d) speed[d] = std::max(speed[d], std::abs(w.v[d]) + a);
}
void max_signal_speeds(const Advection& sys, double q, std::array<double, 3>& speed,
                       std::string& why) {
  if (!std::isfinite(q)) why = "non-finite value";
  speed[0] = std::max(speed[0], std::abs(sys.a));
}

template <int Dim>
void apply_sources(const Euler<Dim>&, const sources::Field& field, const Mesh& mesh, double t,
                   double dt, std::vector<Conserved<Dim>>& cells) {
  for (long c = 0; c < mesh.cells; ++c)
    sources::apply<Dim>(field, t, dt, to_vec<Dim>(mesh.centre(c)),
                        cells[static_cast<std::size_t>(c)]);
}
void apply_sources(const Advection&, const sources::Field&, const Mesh&, double, double,
                   std::vector<double>&) {}

template <int Dim>
void store(const Euler<Dim>& sys, const Conserved<Dim>& u, double volume, Snapshot& s) {
  const Primitive<Dim> w = sys.gas.to_primitive(u);
  std::array<double, 3> v{0, 0, 0};
  for (int d = 0; d < Dim; ++d) v[d] = w.v[d];
  s.velocities.push_back(v);
  s.masses.push_back(w.rho * volume);
  s.densities.push_back(w.rho);
  s.pressures.push_back(w.p);
  s.internal_energies.push_back(w.rho > 0 ? sys.gas.internal_energy(w.rho, w.p) : 0.0);
}
void store(const Advection& sys, double q, double volume, Snapshot& s) {
  s.velocities.push_back({sys.a, 0, 0});
  s.masses.push_back(q * volume);
  s.densities.push_back(q);
  s.pressures.push_back(0);
  s.internal_energies.push_back(0);
}

// --- The time loop, one for every system and scheme. ---

template <class State>
using MakeFluxes = std::function<std::unique_ptr<LineFluxes<State>>()>;

template <class System>
class Simulation {
 public:
  using State = typename System::State;

  /// `make_fluxes` makes the scheme's line fluxes, one per thread (each has its scratch).
  Simulation(const RunConfig& config, System system, const MakeFluxes<State>& make_fluxes)
      : config_(config),
        scene_(config.scene),
        mesh_(config.scene, config.choice.resolution),
        system_(system),
        field_(sources::make_field(config.scene)) {
    cells_.resize(static_cast<std::size_t>(mesh_.cells));
    for (long c = 0; c < mesh_.cells; ++c)
      cells_[static_cast<std::size_t>(c)] =
          initial_state(system_, scene_, mesh_.centre(c), mesh_.dx[0]);
    workers_.resize(static_cast<std::size_t>(std::max(1, config.threads)));
    for (Worker& w : workers_) w.fluxes = make_fluxes();
  }

  RunResult run() { return run_loop(config_, *this, config_.choice.method); }

  // The phases of the shared loop (solver/loop.hpp).
  void start() const {}
  double time_step() const { return cfl_step(); }
  void step(double t, double dt) {
    sources::strang_split(
        field_, t, dt,
        [&](double ts, double h) { apply_sources(system_, field_, mesh_, ts, h, cells_); },
        [&](double, double h) { hydro_step(h); });
  }
  /// Every cell of the final state is physical (the time step checks them before each step).
  void check_final() const { (void)cfl_step(); }
  long size() const { return mesh_.cells; }
  Snapshot snapshot(double t) const {
    Snapshot s;
    s.dimension = mesh_.dim;
    s.time = t;
    s.box = scene_.box;
    double volume = 1;
    for (int d = 0; d < mesh_.dim; ++d) {
      volume *= mesh_.dx[d];
      s.grid_shape[d] = mesh_.shape[d];
    }
    const double h = *std::max_element(mesh_.dx.begin(), mesh_.dx.begin() + mesh_.dim);
    for (long c = 0; c < mesh_.cells; ++c) {
      s.coordinates.push_back(mesh_.centre(c));
      s.ids.push_back(c);
      s.smoothing_lengths.push_back(h);
      store(system_, cells_[static_cast<std::size_t>(c)], volume, s);
    }
    return s;
  }

 private:
  [[noreturn]] void unstable(const std::string& what, long cell) const {
    throw NumericalFailure(what + " at " + mesh_.describe(cell));
  }

  /// The CFL step dt = C / max_cells,axes (|v_d| + a) / dx_d (Toro 2009, eq. 6.17), with the
  /// maximum over cells taken per axis before dividing by dx_d (the same number, one division
  /// per axis instead of one per cell). In more than one dimension each step is 2 D sweeps of
  /// dt / 2 (see hydro_step), so dt is twice that and every sweep runs at Courant number C.
  /// Checks every cell on the way.
  double cfl_step() const {
    std::array<double, 3> speed{0, 0, 0};
    std::string why;
    for (long c = 0; c < mesh_.cells; ++c) {
      max_signal_speeds(system_, cells_[static_cast<std::size_t>(c)], speed, why);
      if (!why.empty()) unstable(why, c);
    }
    double rate = 0;
    for (int d = 0; d < mesh_.dim; ++d) rate = std::max(rate, speed[d] / mesh_.dx[d]);
    if (!(rate > 0)) return std::numeric_limits<double>::infinity();
    return (mesh_.dim > 1 ? 2 : 1) * config_.choice.cfl / rate;
  }

  /// The homogeneous step H(dt). 1D: one sweep. In D dimensions the Strang sequence
  /// H(dt) = F(dt/2) G(dt) F(dt/2) of seed eq. 60, with the middle operator applied as two
  /// sweeps of dt/2 (X Y Y X in 2D, X Y Z Z Y X in 3D): each sweep then runs at the same
  /// Courant number, and every axis sees the same sequence of sub-steps, so a problem along y
  /// evolves exactly as the same problem along x.
  void hydro_step(double dt) {
    if (mesh_.dim == 1) {
      sweep_axis(0, dt);
      return;
    }
    for (int a = 0; a < mesh_.dim; ++a) sweep_axis(a, 0.5 * dt);
    for (int a = mesh_.dim - 1; a >= 0; --a) sweep_axis(a, 0.5 * dt);
  }

  /// Sweeps every line of cells along `axis`, in parallel over lines (each thread with its
  /// own line buffer and scheme scratch; lines are independent, so results do not depend on
  /// the number of threads).
  void sweep_axis(int axis, double dt) {
    const int n = mesh_.shape[axis];
    const long lines = mesh_.cells / n;
    // The two other axes, in increasing order, enumerate the lines.
    const int b = axis == 0 ? 1 : 0, c = axis == 2 ? 1 : 2;
    const double dt_dx = dt / mesh_.dx[axis];
    const std::array<Boundary, 2> bc = scene_.boundary[axis];
    const long stride = mesh_.stride[axis];
    FirstError error;  // the lowest failing line
#pragma omp parallel num_threads(static_cast <int>(workers_.size()))
    {
      Worker& worker = workers_[static_cast<std::size_t>(omp_get_thread_num())];
      LineFluxes<State>& scheme = *worker.fluxes;
      Line<State>& line = worker.line;
      line.resize(n);
#pragma omp for schedule(static)
      for (long l = 0; l < lines; ++l)
        error.guard(l, [&] {
          const long base =
              (l % mesh_.shape[b]) * mesh_.stride[b] + (l / mesh_.shape[b]) * mesh_.stride[c];
          for (int i = 0; i < n; ++i)
            line.u[static_cast<std::size_t>(kGhosts + i)] =
                cells_[static_cast<std::size_t>(base + i * stride)];
          fill_ghosts(system_, bc, axis, line);
          sweep(scheme, axis, dt_dx, line);  // a LineFailure leaves the cells as they were
          for (int i = 0; i < n; ++i)
            cells_[static_cast<std::size_t>(base + i * stride)] =
                line.u[static_cast<std::size_t>(kGhosts + i)];
        });
    }
    try {
      error.rethrow();
    } catch (const LineFailure& e) {
      const long l = error.index();
      const long base =
          (l % mesh_.shape[b]) * mesh_.stride[b] + (l / mesh_.shape[b]) * mesh_.stride[c];
      const int i = std::clamp(e.cell, 0, n - 1);
      unstable(e.what + " in the sweep along axis " + std::to_string(axis), base + i * stride);
    }
  }

  const RunConfig& config_;
  const Scene& scene_;
  Mesh mesh_;
  System system_;
  sources::Field field_;
  std::vector<State> cells_;
  /// Per thread: the scheme's line fluxes (with their scratch) and a line buffer, kept
  /// across sweeps so that no sweep allocates.
  struct Worker {
    std::unique_ptr<LineFluxes<State>> fluxes;
    Line<State> line;
  };
  std::vector<Worker> workers_;
};

/// Runs `system` with the line fluxes of scheme (a value copied for every thread).
template <class System, class Scheme>
RunResult simulate(const RunConfig& config, System system, const Scheme& scheme) {
  const MakeFluxes<typename System::State> make = [&] {
    return std::make_unique<FluxesOf<Scheme>>(scheme);
  };
  return Simulation<System>(config, system, make).run();
}

/// f.template operator()<R, L>() for the run's Riemann solver R and limiter L.
template <class F>
RunResult with_solver_and_limiter(const MethodChoice& m, F&& f) {
  return riemann::with_solver(m.riemann, [&]<class R>() {
    return reconstruction::with_limiter(m.limiter,
                                        [&]<class L>() { return f.template operator()<R, L>(); });
  });
}

template <int Dim>
RunResult run_euler(const RunConfig& config) {
  const IdealGas gas{config.scene.gamma};
  const MethodChoice& m = config.choice;
  const Euler<Dim> system{gas};
  if (m.method == "grid-godunov")
    return riemann::with_solver(m.riemann, [&]<class R>() {
      return simulate(config, system, GodunovScheme<Dim, R>{gas, {}});
    });
  if (m.method == "grid-muscl")
    return with_solver_and_limiter(m, [&]<class R, class L>() {
      return simulate(config, system, MusclScheme<Dim, R, L>{gas, {}, {}, {}});
    });
  return with_solver_and_limiter(m, [&]<class R, class L>() {  // grid-waf
    return simulate(config, system, WafScheme<Dim, R, L>{gas, {}, {}});
  });
}

RunResult run_advection(const RunConfig& config) {
  const double a = std::get<AdvectionIC>(config.scene.initial).velocity;
  const Advection system{a};
  const std::string& method = config.choice.method;
  if (method == "advection-pwconst") return simulate(config, system, PwconstScheme{a});
  return reconstruction::with_limiter(config.choice.limiter, [&]<class L>() {
    if (method == "advection-pwlin") return simulate(config, system, PwlinScheme<L>{a});
    return simulate(config, system, WafAdvectionScheme<L>{a});  // advection-waf
  });
}

void validate_grid_run(const RunConfig& config) {
  check_family_method<Family>(config.choice);
  validate(config);
  const Scene& s = config.scene;
  const std::string& method = config.choice.method;
  if (method_info(method).equations != Equations::advection) return;
  if (s.dimension != 1)
    throw Error(method + ": solves 1D advection; dimension is " + std::to_string(s.dimension));
  if (s.sources.type != SourceType::none)
    throw Error(method + ": sources.type must be none for the advection equation");
}

}  // namespace

RunResult Family::run(const RunConfig& config) {
  validate_grid_run(config);
  if (method_info(config.choice.method).equations == Equations::advection)
    return run_advection(config);
  return with_dimension(config.scene.dimension, [&]<int D>() { return run_euler<D>(config); });
}

}  // namespace hydro::grid
