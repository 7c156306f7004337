#include "solver/ic/relax.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <future>
#include <limits>
#include <map>
#include <mutex>
#include <random>
#include <sstream>

#include "solver/error.hpp"
#include "solver/ic/ic.hpp"
#include "solver/kernels/by_name.hpp"
#include "solver/kernels/registry.hpp"
#include "solver/particles/cell_grid.hpp"
#include "solver/particles/neighbour_lists.hpp"
#include "solver/particles/smoothing_length.hpp"

namespace hydro::ic {
namespace {

using particles::CellGrid;
using particles::Domain;

void check_options(const RelaxOptions& o) {
  auto require = [](bool ok, const std::string& what) {
    if (!ok) throw Error("relax: " + what);
  };
  require(o.max_iterations >= 0, "max_iterations must be >= 0");
  require(o.step > 0 && std::isfinite(o.step), "step must be positive");
  require(o.step_reduction > 0 && o.step_reduction <= 1, "step_reduction must lie in (0, 1]");
  require(o.displacement_tolerance >= 0, "displacement_tolerance must be >= 0");
  require(o.density_tolerance >= 0, "density_tolerance must be >= 0");
  require(o.check_every >= 1, "check_every must be >= 1");
  require(o.redistribute_every >= 1, "redistribute_every must be >= 1");
  require(o.redistribute_fraction_max >= o.redistribute_fraction_min &&
              o.redistribute_fraction_min > 0 && o.redistribute_fraction_max <= 1,
          "redistribution fractions need 0 < min <= max <= 1");
  require(o.threads >= 1, "threads must be >= 1");
  if (o.eta) require(*o.eta > 0, "eta must be positive");
}

/// rho(x), or an Error naming x when it is not positive and finite.
double target_at(const DensityFunction& rho, const std::array<double, 3>& x) {
  const double r = rho(x);
  if (!(r > 0) || !std::isfinite(r)) {
    std::ostringstream msg;
    msg << "relax: the target density must be positive and finite, got " << r << " at (" << x[0]
        << ", " << x[1] << ", " << x[2] << ")";
    throw Error(msg.str());
  }
  return r;
}

/// The integral of rho over the box: composite 3-point Gauss-Legendre on cells no wider than
/// the mean particle spacing (at least 16 per axis, at most 2^22 points), exact for
/// polynomials of degree 5 per cell.
double integrate(int dim, const std::array<double, 3>& box, const DensityFunction& rho,
                 std::size_t count) {
  int cells = std::max(16, static_cast<int>(std::ceil(std::pow(double(count), 1.0 / dim))));
  while (cells > 1 && std::pow(3.0 * cells, dim) > double(1 << 22)) --cells;
  const double node[3] = {-std::sqrt(0.6), 0, std::sqrt(0.6)};
  const double weight[3] = {5.0 / 9, 8.0 / 9, 5.0 / 9};
  const int per_axis = 3 * cells;
  std::array<int, 3> n{1, 1, 1};
  for (int d = 0; d < dim; ++d) n[d] = per_axis;
  double sum = 0;
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        const std::array<int, 3> idx{i, j, k};
        std::array<double, 3> x{0, 0, 0};
        double w = 1;
        for (int d = 0; d < dim; ++d) {
          const double width = box[d] / cells;
          x[d] = width * (idx[d] / 3 + 0.5 + 0.5 * node[idx[d] % 3]);
          w *= 0.5 * width * weight[idx[d] % 3];
        }
        sum += w * target_at(rho, x);
      }
  return sum;
}

template <int D>
std::array<double, 3> to_array(const Vec<D>& v) {
  std::array<double, 3> a{0, 0, 0};
  for (int d = 0; d < D; ++d) a[d] = v[d];
  return a;
}

/// The WVT iteration for kernel K; see relax.hpp for the equations.
template <kernels::Kernel K>
class Relaxation {
  static constexpr int D = K::dimension;

 public:
  Relaxation(const std::array<double, 3>& box, std::vector<std::array<double, 3>>& points,
             const DensityFunction& rho, const RelaxOptions& o, double mass)
      : points_(points),
        rho_(rho),
        o_(o),
        mass_(mass),
        eta_(o.eta.value_or(kernels::default_eta(K::name, D))),
        n_ngb_(kernels::neighbours_from_eta(D, K::Gamma, eta_)),
        grid_(make_domain(box), particles::GridOptions{}),
        rng_(o.seed) {
    const std::size_t n = points.size();
    x_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      for (int d = 0; d < D; ++d) x_[i][d] = points[i][d];
      x_[i] = grid_.domain().wrap(x_[i]);
    }
    target_.resize(n);
    spacing_.resize(n);
    H_.resize(n);
    h_.assign(n, 0.0);
    m_.assign(n, mass);
    error_.resize(n);
    delta_.resize(n);
    update_targets();
    build_lists();
  }

  RelaxReport run() {
    RelaxReport report;
    report.mass = mass_;
    double step = o_.step;
    double last = std::numeric_limits<double>::infinity();
    bool measured = true;  // error_ belongs to the current positions
    report.history.emplace_back(0, measure(report));
    if (report.mean_density_error < o_.density_tolerance) {  // already relaxed
      report.stopped = RelaxStop::density;
      return finish(report, 0, step);
    }
    int it = 1;
    for (; it <= o_.max_iterations; ++it) {
      if (o_.redistribute && it <= o_.redistribute_until && it % o_.redistribute_every == 0) {
        if (!measured) measure(report);
        report.redistributed += redistribute(it);
        update_targets();
        build_lists();
        last = std::numeric_limits<double>::infinity();  // a jump, not a sign of divergence
      }
      report.mean_displacement = push(step);
      update_targets();
      if (lists_stale()) build_lists();
      measured = false;
      if (report.mean_displacement > last) step *= o_.step_reduction;
      last = report.mean_displacement;
      if (it % o_.check_every == 0) {
        const double e = measure(report);
        measured = true;
        report.history.emplace_back(it, e);
        if (e < o_.density_tolerance) {
          report.stopped = RelaxStop::density;
          break;
        }
      }
      if (report.mean_displacement < o_.displacement_tolerance) {
        report.stopped = RelaxStop::displacement;
        break;
      }
    }
    const int done = std::min(it, o_.max_iterations);
    if (!measured) report.history.emplace_back(done, measure(report));
    return finish(report, done, step);
  }

 private:
  static Domain<D> make_domain(const std::array<double, 3>& box) {
    Domain<D> domain;
    for (int d = 0; d < D; ++d) {
      domain.box[d] = box[d];
      domain.periodic[d] = true;
    }
    return domain;
  }

  RelaxReport& finish(RelaxReport& report, int iterations, double step) {
    report.iterations = iterations;
    report.final_step = step;
    for (std::size_t i = 0; i < x_.size(); ++i) points_[i] = to_array<D>(x_[i]);
    return report;
  }

  /// Target density, spacing and WVT support radius at every particle, and the largest radius.
  void update_targets() {
    H_max_ = 0;
    for (std::size_t i = 0; i < x_.size(); ++i) {
      target_[i] = target_at(rho_, to_array<D>(x_[i]));
      spacing_[i] = std::pow(mass_ / target_[i], 1.0 / D);
      H_[i] = K::Gamma * eta_ * spacing_[i];
      H_max_ = std::max(H_max_, H_[i]);
    }
    for (int d = 0; d < D; ++d)
      if (!(H_max_ < 0.5 * grid_.domain().box[d]))
        throw Error("relax: " + std::to_string(x_.size()) +
                    " particles are too few for the kernel support (H = " + std::to_string(H_max_) +
                    " reaches half the periodic box along axis " + std::to_string(d) + ")");
  }

  /// Verlet lists: every j within 0.5 (H_i + H_max) + skin of i, so that pairs within
  /// H_ij stay listed while particles move and H changes by less than the skin allows.
  void build_lists() {
    const std::size_t n = x_.size();
    skin_ = 0.3 * *std::min_element(H_.begin(), H_.end());
    std::vector<double> radius(n);
    for (std::size_t i = 0; i < n; ++i) radius[i] = 0.5 * (H_[i] + H_max_) + skin_;
    const double reach = 0.5 * (*std::max_element(H_.begin(), H_.end()) + H_max_) + skin_;
    if (!grid_built_ || grid_.update(x_, reach)) grid_.build(x_, reach);
    grid_built_ = true;
    const int before = omp_get_max_threads();  // build_lists runs on the default team
    omp_set_num_threads(o_.threads);
    lists_ = particles::build_lists<D>(grid_, x_, radius);
    omp_set_num_threads(before);
    listed_x_ = x_;
    listed_H_ = H_;
    listed_H_max_ = H_max_;
  }

  /// True when a pair within H_ij may be missing from the lists: r grew by at most twice the
  /// largest move, and H_ij by at most half the growth of H_i plus half that of H_max.
  bool lists_stale() const {
    double moved2 = 0, grown = 0;
    for (std::size_t i = 0; i < x_.size(); ++i) {
      moved2 = std::max(moved2, grid_.domain().separation(x_[i], listed_x_[i]).squaredNorm());
      grown = std::max(grown, H_[i] - listed_H_[i]);
    }
    const double grown_max = std::max(0.0, H_max_ - listed_H_max_);
    return 2 * std::sqrt(moved2) + 0.5 * (grown + grown_max) > skin_;
  }

  /// One WVT step (all particles at once); returns the mean displacement in local spacings.
  double push(double step) {
    const auto n = static_cast<long>(x_.size());
    const double scale = step / (n_ngb_ * K::w(0));
#pragma omp parallel for schedule(static) num_threads(o_.threads)
    for (long ii = 0; ii < n; ++ii) {
      const auto i = static_cast<std::size_t>(ii);
      Vec<D> sum = Vec<D>::Zero();
      for (const std::uint32_t j : lists_.of(i)) {
        if (j == i) continue;
        const Vec<D> dx = grid_.domain().separation(x_[i], x_[j]);
        const double r2 = dx.squaredNorm();
        const double H = 0.5 * (H_[i] + H_[j]);
        if (r2 >= H * H) continue;
        const double r = std::sqrt(r2);
        if (r > 0)
          sum += (H * K::w(r / H) / r) * dx;
        else  // coincident: part them along axis 0, the lower index to the left
          sum[0] += (i < j ? -1 : 1) * H * K::w(0);
      }
      delta_[i] = scale * sum;
    }
    double total = 0;
    for (std::size_t i = 0; i < x_.size(); ++i) {
      total += delta_[i].norm() / spacing_[i];
      x_[i] = grid_.domain().wrap(x_[i] + delta_[i]);
    }
    return total / static_cast<double>(x_.size());
  }

  /// SPH density error per particle (error_, signed) at the current positions; returns the
  /// mean |error| and records mean and max in the report.
  double measure(RelaxReport& report) {
    const std::size_t n = x_.size();
    if (grid_.update(x_, grid_.min_cell_width())) grid_.build(x_, grid_.min_cell_width());
    particles::solve_smoothing_lengths<K>(grid_, x_, h_, n, eta_, {}, o_.threads);
    const auto rho = particles::density_sum<K>(grid_, x_, m_, h_, n, o_.threads);
    double mean = 0, most = 0;
    for (std::size_t i = 0; i < n; ++i) {
      error_[i] = rho[i] / target_[i] - 1;
      mean += std::abs(error_[i]);
      most = std::max(most, std::abs(error_[i]));
    }
    mean /= static_cast<double>(n);
    report.mean_density_error = mean;
    report.max_density_error = most;
    return mean;
  }

  /// The redistribution of Arth et al. 2019, serial on one seeded generator (deterministic).
  /// Returns the number of particles moved.
  int redistribute(int it) {
    const std::size_t n = x_.size();
    const int passes = std::max(1, o_.redistribute_until / o_.redistribute_every);
    const int pass = it / o_.redistribute_every - 1;
    const double decay =
        passes > 1
            ? std::log(o_.redistribute_fraction_max / o_.redistribute_fraction_min) / (passes - 1)
            : 0;
    const double fraction = o_.redistribute_fraction_max * std::exp(-decay * pass);
    const auto wanted = static_cast<std::size_t>(fraction * static_cast<double>(n));
    std::vector<char> moved(n, 0);
    std::uniform_int_distribution<std::size_t> any(0, n - 1);
    std::uniform_real_distribution<double> u(0, 1);
    // Probes of all picks of a pass, at most one per particle: an acceptance probability
    // erf(error) is small once the errors are, and then the pass ends early.
    std::size_t probes = n;
    auto pick = [&](auto&& accept) -> std::optional<std::size_t> {
      while (probes > 0) {
        --probes;
        const std::size_t i = any(rng_);
        if (!moved[i] && accept(i)) return i;
      }
      return std::nullopt;
    };
    int count = 0;
    for (std::size_t k = 0; k < wanted; ++k) {
      const auto i = pick([&](std::size_t c) { return u(rng_) < std::erf(error_[c]); });
      if (!i) break;
      const auto j = pick([&](std::size_t c) { return c != *i && u(rng_) < -error_[c]; });
      if (!j) break;
      moved[*i] = 1;
      Vec<D> offset;
      for (int d = 0; d < D; ++d) offset[d] = (2 * u(rng_) - 1) * 0.3 * H_[*j];
      x_[*i] = grid_.domain().wrap(x_[*j] + offset);
      ++count;
    }
    return count;
  }

  std::vector<std::array<double, 3>>& points_;
  const DensityFunction& rho_;
  const RelaxOptions& o_;
  double mass_;
  double eta_;
  double n_ngb_;
  CellGrid<D> grid_;
  std::mt19937_64 rng_;
  std::vector<Vec<D>> x_, delta_;
  std::vector<double> target_, spacing_, H_, h_, m_, error_;
  double H_max_ = 0;
  particles::NeighbourLists lists_;
  std::vector<Vec<D>> listed_x_;
  std::vector<double> listed_H_;
  double listed_H_max_ = 0, skin_ = 0;
  bool grid_built_ = false;
};

}  // namespace

RelaxReport relax(int dim, const std::array<double, 3>& box, std::vector<std::array<double, 3>>& x,
                  const DensityFunction& rho, const RelaxOptions& options) {
  if (dim < 1 || dim > 3) throw Error("relax: dimension must be 1, 2 or 3");
  for (int d = 0; d < dim; ++d)
    if (!(box[d] > 0) || !std::isfinite(box[d])) throw Error("relax: box sizes must be positive");
  if (x.empty()) throw Error("relax: no particles to relax");
  if (!rho) throw Error("relax: no target density given");
  check_options(options);
  const double mass = integrate(dim, box, rho, x.size()) / static_cast<double>(x.size());
  return with_dimension(dim, [&]<int D>() {
    return kernels::with_kernel<D>(options.kernel, [&]<kernels::Kernel K>() {
      return Relaxation<K>(box, x, rho, options, mass).run();
    });
  });
}

RelaxReport relax(Snapshot& s, const DensityFunction& rho, double gamma,
                  const RelaxOptions& options) {
  if (!(gamma > 1)) throw Error("relax: gamma must exceed 1");
  if (s.pressures.size() != s.size()) throw Error("relax: the snapshot has no pressures");
  RelaxReport report = relax(s.dimension, s.box, s.coordinates, rho, options);
  s.masses.assign(s.size(), report.mass);
  s.densities.resize(s.size());
  s.internal_energies.resize(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    s.densities[i] = rho(s.coordinates[i]);
    s.internal_energies[i] = s.pressures[i] / ((gamma - 1) * s.densities[i]);
  }
  return report;
}

Snapshot glass(int dim, const std::array<double, 3>& box, std::size_t count, const GasState& state,
               double gamma, std::uint64_t seed, const RelaxOptions& options, RelaxReport* report) {
  Snapshot s = random_uniform(dim, box, count, state, gamma, seed);  // checks the arguments
  check_options(options);
  // Everything the points depend on (threads excepted), exactly (hexfloat).
  std::ostringstream key;
  key << std::hexfloat << dim << ' ' << count << ' ' << seed << ' ' << options.kernel << ' '
      << options.eta.value_or(-1) << ' ' << options.max_iterations << ' ' << options.step << ' '
      << options.step_reduction << ' ' << options.displacement_tolerance << ' '
      << options.density_tolerance << ' ' << options.check_every << ' ' << options.redistribute
      << ' ' << options.redistribute_every << ' ' << options.redistribute_until << ' '
      << options.redistribute_fraction_max << ' ' << options.redistribute_fraction_min << ' '
      << options.seed << ' ' << state.rho;
  for (int d = 0; d < dim; ++d) key << ' ' << box[d];
  struct Glass {
    std::vector<std::array<double, 3>> points;
    RelaxReport report;
  };
  // The one process-wide store, a memo of pure results. The first caller of a key computes
  // it; concurrent callers of the same key (sweep points run by --jobs) wait for that result.
  static std::mutex mutex;
  static std::map<std::string, std::shared_future<Glass>> cache;
  std::promise<Glass> promise;
  std::shared_future<Glass> result;
  bool compute = false;
  {
    std::lock_guard<std::mutex> lock(mutex);
    auto [it, inserted] = cache.try_emplace(key.str());
    if (inserted) it->second = promise.get_future().share();
    result = it->second;
    compute = inserted;
  }
  if (compute) {
    try {
      const double rho0 = state.rho;
      Snapshot relaxed = s;
      const RelaxReport r = relax(
          relaxed, [rho0](const std::array<double, 3>&) { return rho0; }, gamma, options);
      promise.set_value(Glass{std::move(relaxed.coordinates), r});
    } catch (...) {
      promise.set_exception(std::current_exception());
    }
  }
  const Glass& g = result.get();  // rethrows the computing call's exception
  s.coordinates = g.points;
  s.masses.assign(s.size(), g.report.mass);
  if (report) *report = g.report;
  return s;
}

double GaussianBump::operator()(const std::array<double, 3>& x) const {
  double r2 = 0;
  for (int d = 0; d < dim; ++d) {
    double dx = x[d] - centre[d];
    dx -= box[d] * std::round(dx / box[d]);
    r2 += dx * dx;
  }
  return rho0 * (1 + amplitude * std::exp(-r2 / (2 * sigma * sigma)));
}

Snapshot gaussian_profile(const GaussianBump& bump, std::size_t count, double p, double gamma,
                          std::uint64_t seed, const RelaxOptions& options, RelaxReport* report) {
  if (bump.dim < 1 || bump.dim > 3) throw Error("gaussian_profile: dimension must be 1, 2 or 3");
  if (!(bump.rho0 > 0) || !(bump.amplitude > -1) || !(bump.sigma > 0))
    throw Error("gaussian_profile: needs rho0 > 0, amplitude > -1 and sigma > 0");
  if (!(p > 0) || !(gamma > 1)) throw Error("gaussian_profile: needs p > 0 and gamma > 1");
  if (count == 0) throw Error("gaussian_profile: needs at least one particle");
  for (int d = 0; d < bump.dim; ++d)
    if (!(bump.box[d] > 0)) throw Error("gaussian_profile: box sizes must be positive");
  Snapshot s;
  s.dimension = bump.dim;
  s.box = bump.box;
  for (int d = bump.dim; d < 3; ++d) s.box[d] = 1;
  const double rho_max = bump.rho0 * (1 + std::max(bump.amplitude, 0.0));
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  while (s.coordinates.size() < count) {
    std::array<double, 3> x{0, 0, 0};
    for (int d = 0; d < bump.dim; ++d) x[d] = u(rng) * s.box[d];
    if (u(rng) * rho_max < bump(x)) s.coordinates.push_back(x);
  }
  s.velocities.assign(count, {0, 0, 0});
  s.pressures.assign(count, p);
  s.smoothing_lengths.assign(count, 0);
  for (std::size_t i = 0; i < count; ++i) s.ids.push_back(static_cast<long long>(i));
  const RelaxReport r = relax(s, bump, gamma, options);
  if (report) *report = r;
  return s;
}

}  // namespace hydro::ic
