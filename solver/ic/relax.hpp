#pragma once
// Particle arrangements relaxed toward a target density by the weighted-Voronoi-tessellation
// (WVT) iteration of Diehl et al. 2015 as used by Arth et al. 2019 ("WVTICs", arXiv:1907.11250),
// written dimensionless here (their step in box units becomes `step`, their h^nu W(r, h) the
// shape w(q) / w(0)):
// every particle carries the support radius its target density asks for,
//   H_i = Gamma eta (m / rho(x_i))^(1/nu),
// and is pushed away from its neighbours by kernel-weighted unit vectors,
//   dx_i = step / N_ngb  sum_{j != i} H_ij (w(q_ij) / w(0)) (x_i - x_j) / r_ij,
//   H_ij = (H_i + H_j) / 2,  q_ij = r_ij / H_ij,  N_ngb = V_nu (Gamma eta)^nu,
// all particles at once (each gathers its own sum, so the result does not depend on the thread
// count). The fixed point spaces particles as H asks, which gives the target density; the step
// shrinks whenever the mean displacement grows (the arrangement stopped tightening), and a
// redistribution (Arth et al. 2019; on by default, as there) moves a few over-dense
// particles next to under-dense ones, which the local push alone carries there only slowly
// (long-wavelength errors decay at a rate ~ (spacing / wavelength)^2 per iteration). Periodic boxes
// only (walls would need mirror ghosts in the push and in the density measure).
#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "solver/scene.hpp"
#include "solver/snapshot.hpp"

namespace hydro::ic {

/// A target mass density rho(x) > 0 (unused coordinates are 0).
using DensityFunction = std::function<double(const std::array<double, 3>&)>;

struct RelaxOptions {
  /// Kernel of the push weights w(q) and of the SPH density that measures the error.
  std::string kernel = "cubic-spline";
  /// h over the mean spacing (Dehnen & Aly convention, as everywhere in hydro-verify) of the
  /// push and of the density measure; empty: the kernel's default_eta.
  std::optional<double> eta;
  int max_iterations = 300;
  /// The first iteration's step (dimensionless, see the push above).
  double step = 3.0;
  /// step *= step_reduction after an iteration whose mean displacement exceeds the previous one.
  double step_reduction = 0.9;
  /// Stop when the mean |dx_i| over the local spacing (m / rho(x_i))^(1/nu) falls below this.
  double displacement_tolerance = 1e-3;
  /// Stop when the mean |rho_SPH / rho - 1| falls below this (0: never); measured at the start
  /// and every `check_every` iterations, since it costs a smoothing-length solve.
  double density_tolerance = 0;
  int check_every = 10;
  /// Redistribution (Arth et al. 2019): every `redistribute_every` iterations up to
  /// iteration `redistribute_until`, a fraction of the particles, decaying exponentially from
  /// `redistribute_fraction_max` to `redistribute_fraction_min`, is probed; an over-dense
  /// particle (SPH density error d > 0) is taken with probability erf(d) and placed within
  /// 0.3 H of an under-dense one (taken with probability -d).
  bool redistribute = true;
  int redistribute_every = 10;
  int redistribute_until = 100;
  double redistribute_fraction_max = 0.02;
  double redistribute_fraction_min = 0.002;
  /// Seed of the redistribution's random numbers.
  std::uint64_t seed = 1;
  /// OpenMP threads; the result is bit-identical for any number.
  int threads = 1;
};

enum class RelaxStop { displacement, density, iterations };
inline constexpr NameTable<RelaxStop, 3> relax_stop_names{
    {{"displacement", RelaxStop::displacement},
     {"density", RelaxStop::density},
     {"iterations", RelaxStop::iterations}}};

struct RelaxReport {
  int iterations = 0;
  RelaxStop stopped = RelaxStop::iterations;
  /// Over particles, |rho_SPH / rho(x_i) - 1| at the final positions (h solved at eta).
  double mean_density_error = 0;
  double max_density_error = 0;
  /// The last iteration's mean |dx_i| in local spacings.
  double mean_displacement = 0;
  double final_step = 0;
  /// The particle mass: the integral of rho over the box (quadrature) over the count.
  double mass = 0;
  int redistributed = 0;  ///< particles moved by redistribution, summed over passes
  /// (iteration, mean density error) at every measurement, the start (iteration 0) included.
  std::vector<std::pair<int, double>> history;
};

/// Relaxes `x` (dimension `dim`, in the periodic box [0, box)) toward the target density `rho`
/// with equal masses; positions are wrapped into the box. Error for a bad dimension, box or
/// option, no particles, too few particles for the kernel's neighbours, or a non-positive or
/// non-finite rho at a particle or quadrature point.
RelaxReport relax(int dim, const std::array<double, 3>& box, std::vector<std::array<double, 3>>& x,
                  const DensityFunction& rho, const RelaxOptions& options = {});

/// relax() of a snapshot's coordinates; sets masses to the report's mass and densities to
/// rho(x) (the ic.hpp convention), recomputes internal energies from the pressures, and leaves
/// pressures, velocities and ids as they are.
RelaxReport relax(Snapshot& snapshot, const DensityFunction& rho, double gamma,
                  const RelaxOptions& options = {});

/// A glass: `count` points of random_uniform(seed) relaxed to the uniform density, in the state
/// `state`. Computed once per process for each argument set (an in-memory cache; `threads`
/// does not enter the key, since the result does not depend on it); later calls copy the
/// cached points, and concurrent first calls of one key wait for a single computation.
/// `report`, when given, receives the relaxation's report.
Snapshot glass(int dim, const std::array<double, 3>& box, std::size_t count, const GasState& state,
               double gamma, std::uint64_t seed, const RelaxOptions& options = {},
               RelaxReport* report = nullptr);

/// rho0 (1 + amplitude exp(-|x - centre|^2 / (2 sigma^2))), |x - centre| at the minimum image
/// of the periodic box (continuous across faces when sigma is well below the box).
struct GaussianBump {
  double rho0 = 1;
  double amplitude = 1;
  double sigma = 0.1;
  std::array<double, 3> centre{0.5, 0.5, 0.5};
  std::array<double, 3> box{1, 1, 1};
  int dim = 2;
  double operator()(const std::array<double, 3>& x) const;
};

/// `count` particles drawn at random from the bump (rejection sampling, std::mt19937_64 seeded
/// with `seed`), then relaxed to it; pressure `p` everywhere, at rest.
Snapshot gaussian_profile(const GaussianBump& bump, std::size_t count, double p, double gamma,
                          std::uint64_t seed, const RelaxOptions& options = {},
                          RelaxReport* report = nullptr);

}  // namespace hydro::ic
