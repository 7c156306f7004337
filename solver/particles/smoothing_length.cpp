#include "solver/particles/smoothing_length.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>
#include <tuple>

#include "solver/error.hpp"
#include "solver/first_error.hpp"

namespace hydro::particles {

using namespace hydro::kernels;

namespace {

/// What every particle's solve shares: the constants of f(h) (seed eqs. 43-44) and the caps.
template <Kernel K>
struct Problem {
  static constexpr int D = K::dimension;
  double scale = 0, target = 0, goal = 0;  // h^nu W = scale w(q); f = scale sum w - target
  double largest_H = std::numeric_limits<double>::infinity();  // half the periodic box
  double h_cap = std::numeric_limits<double>::infinity();
  std::size_t total = 0;  // particles in the domain (ghosts included)
  SmoothingOptions options;

  Problem(double eta, std::size_t total_count, const Domain<D>& domain, const SmoothingOptions& o)
      : total(total_count), options(o) {
    // h^nu W(r, h) = C / Gamma^nu w(r / (Gamma h)) (seed eq. 24), so f depends on h only
    // through q and is non-decreasing in h: a bracket always exists when a root does.
    scale = K::C / std::pow(K::Gamma, D);
    target = std::pow(eta, D);
    if (!(target > scale * K::w(0)))
      throw Error("eta = " + std::to_string(eta) + " is below the self contribution of " +
                  std::string(K::name) + " (no smoothing length has fewer than one neighbour)");
    goal = options.tolerance * target;
    // Minimum image is unique only for H < half the box along periodic axes.
    for (int d = 0; d < D; ++d)
      if (domain.periodic[d]) largest_H = std::min(largest_H, 0.5 * domain.box[d]);
    h_cap = largest_H / K::Gamma;  // infinite without periodic axes
  }
};

/// The distances of particle i's candidates, complete within `radius` (all particles when
/// `everyone`).
struct Candidates {
  std::vector<double> r;
  double radius = 0;
  bool everyone = false;
};

/// Newton-Raphson on f(h_i) kept inside a bracket by bisection, from h_i. `gather(R)` fills
/// `c` complete within at least min(R, largest_H) and returns true, or returns false when it
/// cannot reach farther than it did; then solve_one returns false (h_i unchanged). Throws
/// NumericalFailure when no root exists.
template <Kernel K, class Gather>
bool solve_one(const Problem<K>& pb, std::size_t i, const Vec<K::dimension>& xi, double& h_i,
               Candidates& c, Gather&& gather, int& iterations) {
  const double Gamma = K::Gamma;
  // f and df/dh (seed eqs. 43, 44); needs Gamma h <= c.radius.
  bool reached = true;
  auto evaluate = [&](double hh, double& df) {
    const double H = Gamma * hh;
    if (H > c.radius && !c.everyone && !gather(1.25 * H)) reached = false;
    double sum = 0, dsum = 0;
    const double inv_H = 1 / H;
    for (double rj : c.r) {
      const double q = rj * inv_H;
      if (q >= 1) continue;
      sum += K::w(q);
      dsum -= K::dw_dq(q) * q;
    }
    df = pb.scale * dsum / hh;
    return pb.scale * sum - pb.target;
  };
  double hh = std::min(h_i, pb.h_cap);
  if (!gather(1.2 * Gamma * hh)) return false;
  double lo = 0, hi = std::numeric_limits<double>::infinity();
  bool done = false;
  int it = 0;
  const char* why = "the iteration cap was reached";
  for (; it < pb.options.max_iterations; ++it) {
    double df = 0;
    const double f = evaluate(hh, df);
    if (!reached) return false;
    if (std::abs(f) <= pb.goal) {
      done = true;
      break;
    }
    if (f < 0)
      lo = hh;
    else
      hi = hh;
    if (f < 0 && hh >= pb.h_cap) {
      why = "H = Gamma h reaches half the periodic box (too few particles for eta)";
      break;
    }
    if (f < 0 && c.everyone && pb.scale * K::w(0) * static_cast<double>(pb.total) <= pb.target) {
      why = "fewer particles in the domain than eta asks for";
      break;
    }
    if (std::isfinite(hi) && hi - lo <= 4 * std::numeric_limits<double>::epsilon() * hi) {
      done = true;  // bracket at round-off: f jumps across zero only through rounding
      break;
    }
    double next = df > 0 ? hh - f / df : std::numeric_limits<double>::quiet_NaN();
    if (std::isinf(hi)) {
      // No upper bound yet: f < 0 here; grow by at most a factor 2 per step.
      next = std::min(std::isfinite(next) ? std::clamp(next, hh, 2 * hh) : 2 * hh, pb.h_cap);
    } else if (!(next > lo && next < hi) || it >= pb.options.max_iterations / 2) {
      next = 0.5 * (lo + hi);  // bisection: Newton left the bracket or is too slow
    }
    hh = next;
  }
  iterations = it;
  if (!done) {
    std::ostringstream msg;
    msg << "smoothing length of particle " << i << " at (" << xi.transpose()
        << ") did not converge: " << why << " (h = " << hh << ", bracket [" << lo << ", " << hi
        << "])";
    throw NumericalFailure(msg.str());
  }
  h_i = hh;
  return true;
}

}  // namespace

template <Kernel K>
SmoothingStats solve_smoothing_lengths(const CellGrid<K::dimension>& grid,
                                       std::span<const Vec<K::dimension>> x, std::span<double> h,
                                       std::size_t count, double eta,
                                       const SmoothingOptions& options, int threads) {
  constexpr int D = K::dimension;
  const Problem<K> pb(eta, x.size(), grid.domain(), options);
  double volume = 1;
  for (int d = 0; d < D; ++d) volume *= grid.cells()[d] * grid.cell_size()[d];
  const double start_h = eta * std::pow(volume / static_cast<double>(x.size()), 1.0 / D);

  SmoothingStats stats;
  stats.n_neigh.assign(count, 0);
  std::vector<int> iterations(count, 0);
  FirstError error;  // the lowest-index particle that fails
  const auto n = static_cast<long>(count);
#pragma omp parallel num_threads(threads)
  {
    Candidates c;  // of the current particle
#pragma omp for schedule(dynamic, 64)
    for (long ii = 0; ii < n; ++ii)
      error.guard(ii, [&] {
        const auto i = static_cast<std::size_t>(ii);
        auto gather = [&](double R) {
          c.radius = std::min(R, pb.largest_H);
          c.r.clear();
          grid.for_each_neighbour(x, x[i], c.radius, [&](std::size_t, const Vec<D>&, double r2) {
            c.r.push_back(std::sqrt(r2));
          });
          c.everyone = c.r.size() == x.size();
          return true;
        };
        double hh = h[i] > 0 ? h[i] : start_h;
        solve_one<K>(pb, i, x[i], hh, c, gather, iterations[i]);  // the grid reaches any H
        h[i] = hh;
        const double H = K::Gamma * hh;
        stats.n_neigh[i] = static_cast<int>(
            std::count_if(c.r.begin(), c.r.end(), [&](double rj) { return rj < H; }));
      });
  }
  error.rethrow();
  for (int it : iterations) {
    stats.iterations += it;
    stats.most_iterations = std::max(stats.most_iterations, it);
  }
  return stats;
}

template <Kernel K>
bool solve_smoothing_lengths(const Domain<K::dimension>& domain,
                             std::span<const Vec<K::dimension>> x, const NeighbourLists& lists,
                             std::span<const double> r2, std::span<const double> reach,
                             std::span<double> h, std::size_t count, double eta,
                             const SmoothingOptions& options, int threads) {
  const Problem<K> pb(eta, x.size(), domain, options);
  std::vector<double> solved(h.begin(), h.begin() + static_cast<long>(count));
  std::vector<unsigned char> out_of_reach(count, 0);
  // Candidates per thread: their buffer is reused from particle to particle.
  parallel_for_with<Candidates>(static_cast<long>(count), threads, [&](Candidates& c, long ii) {
    const auto i = static_cast<std::size_t>(ii);
    bool gathered = false;
    auto gather = [&](double) {  // the list is all there is
      if (gathered) return false;
      gathered = true;
      // Indexed into the thread's buffer, grown only when a list is longer than any before
      // (a push_back per entry was not inlined here).
      const std::size_t first = lists.offset[i];
      c.r.resize(lists.offset[i + 1] - first);
      for (std::size_t k = 0; k < c.r.size(); ++k) c.r[k] = std::sqrt(r2[first + k]);
      c.radius = reach[i];
      return true;
    };
    int iterations = 0;
    if (!solve_one<K>(pb, i, x[i], solved[i], c, gather, iterations)) out_of_reach[i] = 1;
  });
  if (std::find(out_of_reach.begin(), out_of_reach.end(), 1) != out_of_reach.end()) return false;
  std::copy(solved.begin(), solved.end(), h.begin());
  return true;
}

template <Kernel K>
std::vector<double> density_sum(const CellGrid<K::dimension>& grid,
                                std::span<const Vec<K::dimension>> x, std::span<const double> m,
                                std::span<const double> h, std::size_t count, int threads) {
  std::vector<double> rho(count, 0.0);
  const auto n = static_cast<long>(count);
  // Nothing in the loop throws (kernel sums over the grid's cells).
#pragma omp parallel for schedule(static) num_threads(threads)
  for (long ii = 0; ii < n; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    double sum = 0;
    grid.for_each_neighbour(x, x[i], K::Gamma * h[i],
                            [&](std::size_t j, const Vec<K::dimension>&, double r2) {
                              sum += m[j] * W<K>(std::sqrt(r2), h[i]);
                            });
    rho[i] = sum;
  }
  return rho;
}

// The templates above for every kernel of AllKernels in dimensions 1, 2 and 3: the addresses
// in this explicitly instantiated table make the compiler emit each of them here (the header
// only declares them).
template <Kernel K>
struct Instances {
  static constexpr int D = K::dimension;
  static constexpr std::tuple table{
      static_cast<SmoothingStats (*)(const CellGrid<D>&, std::span<const Vec<D>>, std::span<double>,
                                     std::size_t, double, const SmoothingOptions&, int)>(
          &solve_smoothing_lengths<K>),
      static_cast<bool (*)(const Domain<D>&, std::span<const Vec<D>>, const NeighbourLists&,
                           std::span<const double>, std::span<const double>, std::span<double>,
                           std::size_t, double, const SmoothingOptions&, int)>(
          &solve_smoothing_lengths<K>),
      &density_sum<K>};
};
template <class List>
struct EveryKernel;
template <template <int> class... Ks>
struct EveryKernel<KernelList<Ks...>> {
  static constexpr std::tuple table{Instances<Ks<1>>::table..., Instances<Ks<2>>::table...,
                                    Instances<Ks<3>>::table...};
};
template struct EveryKernel<AllKernels>;

}  // namespace hydro::particles
