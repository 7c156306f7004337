#pragma once
// The generic particle-loop driver: SWIFT's phases (init, density pair, end density, optional
// gradient pair, prepare force, force pair, end force, kick, drift, time step) as a C++20
// concept that a scheme type satisfies, and one driver, templated over dimension, kernel and
// scheme, that owns every neighbour loop. A scheme never writes a loop: it gives per-pair
// and per-particle functions; the driver bins the particles (cell_grid.hpp), solves the
// smoothing lengths (smoothing_length.hpp), builds the neighbour lists and calls the scheme.
//
// Every loop gathers per particle: particle i sums over its neighbours j in ascending j, and
// only i's own sums and fields are written, so results are bit-identical for any number of
// OpenMP threads (parallel_for, first_error.hpp: one thread runs without OpenMP). Pass
// neighbourhoods:
//   density pass: the j with r_ij < H_i (self included, r = 0); gradient pass: the same j
//   but i itself (the pairs and kernel values the density pass recorded);
//   force pass: the j != i with r_ij < max(H_i, H_j) (symmetric, so pair terms can be
//   antisymmetric and conserve momentum to round-off). Each pair's term is computed once,
//   by its lower index, into a buffer; then every particle gathers its terms in ascending j
//   (SWIFT's symmetric pair interaction, kept deterministic: the sums are those of each
//   particle computing all its pairs itself).
// Verlet lists: the grid search lists every j with r_ij < max(R_i, R_j), R = (1 + skin) H,
// and later steps reuse them while they provably hold every pass neighbourhood (the supports
// grown by twice the largest displacement since the search stay inside R). Each step then
// filters them to the pass lists, the j with r_ij < max(H_i, H_j) (self included), and each
// pass picks its exact neighbourhood from those: the sums are those of a fresh search.
// Walls: ghost particles (ghosts.hpp) after the real ones; the passes run over the real
// particles, and every field a pass produced is copied to the ghosts before the next pass.
// A scheme may add a phase between the gradient and force passes, `between_passes(p, pairs)`,
// given the force pass's neighbourhoods (Driver::PairSweep) for a global step of its own (the
// meshless face closure's linear solve); schemes without it cost nothing.
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <limits>
#include <span>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "solver/error.hpp"
#include "solver/first_error.hpp"
#include "solver/kernels/by_name.hpp"
#include "solver/kernels/kernels.hpp"
#include "solver/particles/cell_grid.hpp"
#include "solver/particles/ghosts.hpp"
#include "solver/particles/neighbour_lists.hpp"
#include "solver/particles/pair.hpp"
#include "solver/particles/particles.hpp"
#include "solver/particles/smoothing_length.hpp"

namespace hydro::particles {

/// The phases of a particle scheme (SWIFT's hydro.h / hydro_iact.h, checked by the compiler).
/// `Sum` types are per-particle accumulators that the driver value-initialises, hands to the
/// pair function of each neighbour and then to the matching end function. The force pass is
/// symmetric: `force_term` computes the pair's term once, for the pair (i, j) with i < j (or
/// `force_terms(p, pairs, out)` those of all pairs (i, j > i) of one particle i at once, for
/// a scheme that picked its pair function once per run and calls it per particle), and
/// `add_force(sum, p, k, other, term, lower)` adds it to particle k's sum (`lower`: k is the
/// pair's i). `check` returns an
/// empty view for a physical particle, else what is wrong (the driver adds where and raises
/// NumericalFailure). `time_step` is the particle's largest stable step.
template <class S, int Dim>
concept Scheme = FieldBlock<typename S::Fields> &&
    std::default_initializable<typename S::DensitySum> &&
    std::default_initializable<typename S::ForceSum> &&
    requires(const S s, Particles<Dim, typename S::Fields>& p,
             const Particles<Dim, typename S::Fields>& cp, std::size_t i, const Pair<Dim>& pair,
             typename S::DensitySum& ds, typename S::ForceSum& fs, double dt) {
  { S::needs_gradient_pass } -> std::convertible_to<bool>;
  s.init(p, i);
  s.density_pair(ds, cp, pair);
  s.end_density(p, i, ds);
  s.prepare_force(p, i);
  s.add_force(fs, cp, i, i, std::declval<const typename S::ForceTerm&>(), true);
  s.end_force(p, i, fs);
  s.kick(p, i, dt);
  s.drift(p, i, dt);
  { s.time_step(cp, i) } -> std::convertible_to<double>;
  { s.check(cp, i) } -> std::convertible_to<std::string_view>;
} &&(
    requires(const S s, const Particles<Dim, typename S::Fields>& cp, const Pair<Dim>& pair) {
      { s.force_term(cp, pair) } -> std::same_as<typename S::ForceTerm>;
    } ||
    requires(const S s, const Particles<Dim, typename S::Fields>& cp,
             std::span<const Pair<Dim>> pairs,
             typename S::ForceTerm* out) { s.force_terms(cp, pairs, out); }) &&
    (!S::needs_gradient_pass ||
     requires(const S s, Particles<Dim, typename S::Fields>& p,
              const Particles<Dim, typename S::Fields>& cp, std::size_t i, const Pair<Dim>& pair,
              typename S::GradientSum& gs) {
       s.gradient_pair(gs, cp, pair);
       s.end_gradient(p, i, gs);
     });

/// The union of each particle's list with the particles that have it in their lists: the
/// symmetric neighbourhood r_ij < max(R_i, R_j) of lists built with radii R, ascending in j,
/// self included.
NeighbourLists symmetric_lists(const NeighbourLists& gather);

struct DriverOptions {
  double eta = 1.2348;  ///< h in units of the mean spacing (D&A convention)
  /// A pair closer than this fraction of the local mean spacing h / eta has merged: the
  /// pairing (clumping) instability (Dehnen & Aly 2012, sect. 3). Shocks compress the spacing
  /// with h, so honest flows stay near 1 whatever the density.
  double pairing_limit = 0.01;
  /// Verlet skin: neighbour lists reach (1 + skin) H, so that they serve several steps;
  /// negative: 1 in 1D (few neighbours, so the search dominates: on 1D Sod with the cubic
  /// spline it runs every 8 steps instead of 4 with 0.5, 6 % fewer instructions by
  /// callgrind), 0.25 in 2D and 3D (the lists' volume grows as (1 + skin)^Dim).
  double skin = -1;
  int threads = 1;
  GridOptions grid;
  SmoothingOptions smoothing;
};

/// The closest pair found by the last density pass, in units of the local mean spacing
/// h_i / eta (a measure of the pairing instability).
struct Closest {
  std::size_t i = 0, j = 0;
  double ratio = std::numeric_limits<double>::infinity();
};

template <int Dim, kernels::Kernel K, Scheme<Dim> S>
requires(K::dimension == Dim) class Driver {
 public:
  using P = Particles<Dim, typename S::Fields>;

  /// The first `real_count` particles are real; walls on the non-periodic axes of `walls`
  /// (the domain's periodic axes must be the walls' periodic ones).
  Driver(Domain<Dim> domain, const Walls<Dim>& walls, std::size_t real_count, DriverOptions options)
      : options_(options),
        grid_(domain, options.grid),
        n_neigh_(kernels::neighbours_from_eta(Dim, K::Gamma, options.eta)),
        walls_(walls),
        real_(real_count),
        skin_(options.skin >= 0 ? options.skin
              : Dim == 1        ? 1.0
                                : 0.25) {
    for (int d = 0; d < Dim; ++d) {
      if (walls.periodic(d) != domain.periodic[d])
        throw Error("driver: axis " + std::to_string(d) + " is periodic in one of domain, walls");
      has_walls_ = has_walls_ || !walls.periodic(d);
    }
  }

  /// The force pass's neighbourhoods for a scheme's `between_passes(p, pairs)` phase: the j
  /// != i with r_ij < max(H_i, H_j) of each real particle i, with the pair's kernel values at
  /// both smoothing lengths exactly as the force pass computes them, and where each ghost
  /// comes from. Valid until the driver's next neighbours().
  class PairSweep {
   public:
    explicit PairSweep(const Driver& d) : d_(d) {}
    std::size_t real_count() const { return d_.real_; }
    /// Entries k of the lists: every pair (i, j) has one, k < entries().
    std::size_t entries() const { return d_.pass_.index.size(); }
    int threads() const { return d_.options_.threads; }
    /// The entries of i's list, [first, last): each() visits those with j != i.
    std::pair<std::size_t, std::size_t> range(std::size_t i) const {
      return {d_.pass_.offset[i], d_.pass_.offset[i + 1]};
    }
    /// f(pair, k) for every j != i of i's neighbourhood, in ascending j.
    template <class F>
    void each(const P& p, std::size_t i, F&& f) const {
      for (std::size_t k = d_.pass_.offset[i]; k < d_.pass_.offset[i + 1]; ++k) {
        const std::uint32_t j = d_.pass_.index[k];
        if (j == i) continue;
        Pair<Dim> pr;
        d_.force_pair(p, i, j, pr);
        f(static_cast<const Pair<Dim>&>(pr), k);
      }
    }
    /// The real particle that particle j is (itself, or the origin of a ghost).
    std::size_t origin(std::size_t j) const {
      return j < d_.real_ ? j : d_.ghosts_.origin[j - d_.real_];
    }
    /// Per axis, +1 or -1: how a vector of origin(j) maps to j's (a ghost's mirrors).
    Vec<Dim> mirror_signs(std::size_t j) const {
      Vec<Dim> s = Vec<Dim>::Ones();
      if (j < d_.real_) return s;
      for (int a = 0; a < Dim; ++a)
        if ((d_.ghosts_.mirror[j - d_.real_][a] & 3) != 0) s[a] = -1;
      return s;
    }

   private:
    const Driver& d_;
  };

  /// Re-sorting the real particles into cell order every this many grid searches.
  static constexpr long resort_interval = 16;

  /// Solves the real particles' smoothing lengths at their current positions, copies them to
  /// the ghosts of the walls (particles real_count.. of p) and readies the neighbourhoods of
  /// the next passes: from the last lists when they still hold every neighbourhood, else by
  /// a grid search. Throws NumericalFailure if some h does not converge.
  void neighbours(P& p) {
    for (std::size_t i = 0; i < real_; ++i) p.x[i] = grid_.domain().wrap(p.x[i]);
    if (!(listed_ && reuse_lists(p))) search(p);
    H2_.resize(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double H = K::Gamma * p.h[i];
      H2_[i] = H * H;
    }
    scale_kernels(p);
    filter_lists();
  }

  /// Copies every field of the real particles to their ghosts (mirrored).
  void refresh(P& p) const {
    if (has_walls_) refresh_ghosts(p, ghosts_, walls_);
  }

  /// init, the density pass and, if the scheme asks, the gradient pass; NumericalFailure when
  /// two particles paired (DriverOptions::pairing_limit).
  void density(const S& s, P& p) {
    const long n = static_cast<long>(real_);
    std::vector<double> closest(real_), partner(real_);
    std::vector<long long> pairs(real_);
    if constexpr (S::needs_gradient_pass) {
      gathered_.resize(pass_.index.size());
      gathered_count_.resize(real_);
    }
    parallel_for(n, options_.threads, [&](long ii) {
      const auto i = static_cast<std::size_t>(ii);
      s.init(p, i);
      typename S::DensitySum sum{};
      double nearest = std::numeric_limits<double>::infinity();
      std::size_t near_j = i;
      const double h = p.h[i], inv_H = 1 / (K::Gamma * h);
      const double norm = K::C * kernels::detail::ipow<Dim>(inv_H);
      long long count = 0;
      std::size_t gathered = 0;  // pairs j != i recorded for the gradient pass
      for (std::uint32_t j : pass_.of(i)) {
        Pair<Dim> pr;
        if (!in_reach(p, i, j, H2_[i], pr)) continue;
        const double q = pr.r * inv_H, w = K::w(q), dw = K::dw_dq(q);
        pr.W_i = norm * w;
        pr.dW_i = norm * inv_H * dw;
        pr.dWdh_i = -K::Gamma * norm * inv_H * (Dim * w + q * dw);  // seed eq. 34
        if constexpr (S::needs_gradient_pass)
          if (j != i) gathered_[pass_.offset[i] + gathered++] = {pr.dx, pr.r, pr.W_i, pr.dW_i, j};
        ++count;
        s.density_pair(sum, p, pr);
        // A particle near a wall and its own mirror image are not a pair that merged.
        const bool own_image = j >= real_ && ghosts_.origin[j - real_] == i;
        if (j != i && !own_image && pr.r < nearest) {
          nearest = pr.r;
          near_j = j;
        }
      }
      s.end_density(p, i, sum);
      closest[i] = nearest * options_.eta / h;
      partner[i] = static_cast<double>(near_j);
      pairs[i] = count;
      if constexpr (S::needs_gradient_pass) gathered_count_[i] = gathered;
    });
    closest_ = Closest{};
    for (std::size_t i = 0; i < real_; ++i)
      if (closest[i] < closest_.ratio)
        closest_ = {i, static_cast<std::size_t>(partner[i]), closest[i]};
    if (closest_.ratio < options_.pairing_limit) {
      std::ostringstream out;
      out.precision(6);
      out << "pairing instability: " << where(p, closest_.i) << " and " << where(p, closest_.j)
          << " are " << closest_.ratio << " mean spacings apart (limit " << options_.pairing_limit
          << ")";
      throw NumericalFailure(out.str());
    }
    for (long long c : pairs) density_pairs_ += c;
    refresh(p);
    if constexpr (S::needs_gradient_pass) gradient(s, p);
    if constexpr (requires { s.between_passes(p, std::declval<const PairSweep&>()); })
      between(s, p);
  }

  /// The scheme's phase between the gradient and force passes (density() runs it), then the
  /// ghosts refreshed if it did anything. Its returned work (sweeps over the pair lists) adds
  /// up in between_passes_work().
  void between(const S& s, P& p) {
    const long long work = s.between_passes(p, PairSweep(*this));
    between_work_ += work;
    if (work > 0) refresh(p);
  }

  /// The gradient pass alone over the real particles, then the ghosts refreshed (density()
  /// runs it when the scheme needs it; public so that benchmarks can time it apart). Its
  /// neighbourhoods r_ij < H_i, j != i, are the density pass's, at the same positions and h:
  /// it takes the pairs and kernel values that the last density pass recorded instead of
  /// computing them again.
  void gradient(const S& s, P& p) const requires S::needs_gradient_pass {
    const long n = static_cast<long>(real_);
    parallel_for(n, options_.threads, [&](long ii) {
      const auto i = static_cast<std::size_t>(ii);
      typename S::GradientSum sum{};
      const std::size_t first = pass_.offset[i];
      for (std::size_t k = first; k < first + gathered_count_[i]; ++k) {
        const Gathered& g = gathered_[k];
        Pair<Dim> pr;
        pr.i = i;
        pr.j = g.j;
        pr.dx = g.dx;
        pr.r = g.r;
        pr.h_i = p.h[i];
        pr.h_j = p.h[g.j];
        pr.W_i = g.W;
        pr.dW_i = g.dW;
        s.gradient_pair(sum, p, pr);
      }
      s.end_gradient(p, i, sum);
    });
    refresh(p);
  }

  /// prepare force, the force pass and end force; then checks every particle.
  void force(const S& s, P& p) {
    const long all = static_cast<long>(p.size()), n = static_cast<long>(real_);
    // Ghosts hold copies of their real particles' fields, so preparing them gives the
    // real particles' values (mirror-invariant: pressure, |div v|, |curl v|).
    parallel_for(all, options_.threads,
                 [&](long ii) { s.prepare_force(p, static_cast<std::size_t>(ii)); });
    // Each pair's term once, by its lower index (ghosts come after the real particles); a
    // NumericalFailure of a pair (a Riemann solver that does not converge) names that particle.
    terms_.resize(upper_[real_]);
    constexpr bool batched = requires(std::span<const Pair<Dim>> pairs) {
      s.force_terms(p, pairs, nullptr);
    };
    parallel_for_with<std::vector<Pair<Dim>>>(n, options_.threads, [&](auto& pairs, long ii) {
      const auto i = static_cast<std::size_t>(ii);
      try {
        if constexpr (batched) {
          // The lists ascend in j: the pairs j > i are the end of i's entries.
          pairs.clear();
          for (std::size_t k = pass_.offset[i]; k < pass_.offset[i + 1]; ++k) {
            const std::uint32_t j = pass_.index[k];
            if (j > i) force_pair(p, i, j, pairs.emplace_back());
          }
          s.force_terms(p, std::span<const Pair<Dim>>(pairs), terms_.data() + upper_[i]);
        } else {
          for (std::size_t k = pass_.offset[i]; k < pass_.offset[i + 1]; ++k) {
            const std::uint32_t j = pass_.index[k];
            if (j <= i) continue;
            Pair<Dim> pr;
            force_pair(p, i, j, pr);
            terms_[term_of(i, k)] = s.force_term(p, pr);
          }
        }
      } catch (const NumericalFailure& e) {
        throw NumericalFailure(std::string(e.what()) + " at " + where(p, i));
      }
    });
    // Every particle gathers its terms in ascending j: the term of (j, i), j < i, sits at
    // j's entry for i.
    parallel_for(n, options_.threads, [&](long ii) {
      const auto i = static_cast<std::size_t>(ii);
      typename S::ForceSum sum{};
      for (std::size_t k = pass_.offset[i]; k < pass_.offset[i + 1]; ++k) {
        const std::uint32_t j = pass_.index[k];
        if (j > i) s.add_force(sum, p, i, j, terms_[term_of(i, k)], true);
        if (j < i) s.add_force(sum, p, i, j, terms_[lower_entry_[k]], false);
      }
      s.end_force(p, i, sum);
    });
    // Pairs served to the gathers: each ordered pair (i, j) counts once, as in the density pass.
    force_pairs_ += static_cast<long long>(pass_.index.size() - real_);
    check(s, p);
  }

  /// The global step: the smallest step any particle allows.
  double time_step(const S& s, const P& p) const {
    double dt = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < real_; ++i) dt = std::min(dt, s.time_step(p, i));
    return dt;
  }

  /// The scheme's kick of every particle over dt.
  void kick(const S& s, P& p, double dt) const {
    parallel_for(static_cast<long>(real_), options_.threads,
                 [&](long i) { s.kick(p, static_cast<std::size_t>(i), dt); });
  }

  /// The scheme's drift of every particle over dt; positions are wrapped into periodic boxes
  /// by the next neighbours() call. h is not predicted (dh/dt = h div v / Dim): the solve
  /// would accept a prediction within its tolerance, so h would wander by up to 1e-10 from
  /// step to step, and on a hexagonal lattice at rest that noise grows ~7x per unit time
  /// (uniform-2d-hexagonal: |v| 1e-9 at t = 10, against 6e-14 with h kept).
  void drift(const S& s, P& p, double dt) const {
    parallel_for(static_cast<long>(real_), options_.threads,
                 [&](long i) { s.drift(p, static_cast<std::size_t>(i), dt); });
  }

  /// The closest pair of the last density pass.
  const Closest& closest() const { return closest_; }
  /// Pair interactions done so far (each ordered pair (i, j) of a gather counts once).
  long long density_pairs() const { return density_pairs_; }
  long long force_pairs() const { return force_pairs_; }
  /// Work of the scheme's between-passes phase so far (what it returned: its pair sweeps).
  long long between_passes_work() const { return between_work_; }
  /// Expected neighbours within H at uniform density for the driver's eta.
  double n_neigh() const { return n_neigh_; }
  const CellGrid<Dim>& grid() const { return grid_; }
  /// The real particles: 0 .. real_count - 1 (ghosts follow them).
  std::size_t real_count() const { return real_; }

  /// "particle i (id k) at (x)": where a failure happened.
  static std::string where(const P& p, std::size_t i) {
    std::ostringstream out;
    out.precision(8);
    out << "particle " << i << " (id " << p.id[i] << ") at (" << p.x[i].transpose() << ")";
    return out.str();
  }

 private:
  /// 1 / H and the kernel normalisation of every particle (W = norm w(q)), for force_pair
  /// (neighbours() sets them with the smoothing lengths).
  void scale_kernels(const P& p) {
    inv_H_.resize(p.size());
    norm_.resize(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) {
      inv_H_[i] = 1 / (K::Gamma * p.h[i]);
      norm_[i] = K::C * kernels::detail::ipow<Dim>(inv_H_[i]);
    }
  }

  /// The force pass's pair (i, j) of a pass list, with the kernel values at both smoothing
  /// lengths (after scale_kernels).
  void force_pair(const P& p, std::size_t i, std::size_t j, Pair<Dim>& pr) const {
    in_reach(p, i, j, std::numeric_limits<double>::infinity(), pr);
    const double inv_Hi = inv_H_[i], inv_Hj = inv_H_[j];
    const double qi = pr.r * inv_Hi, qj = pr.r * inv_Hj;
    pr.W_i = norm_[i] * K::w(qi);
    pr.dW_i = norm_[i] * inv_Hi * K::dw_dq(qi);
    pr.W_j = norm_[j] * K::w(qj);
    pr.dW_j = norm_[j] * inv_Hj * K::dw_dq(qj);
  }

  /// Fills `pr` with the pair (i, j) at the minimum image if r_ij^2 < R2 (squared the way
  /// the grid search compares, so that a list gives exactly the set a search would).
  bool in_reach(const P& p, std::size_t i, std::size_t j, double R2, Pair<Dim>& pr) const {
    pr.dx = grid_.domain().separation(p.x[i], p.x[j]);
    const double r2 = pr.dx.squaredNorm();
    if (!(r2 < R2)) return false;
    pr.i = i;
    pr.j = j;
    pr.r = std::sqrt(r2);
    pr.h_i = p.h[i];
    pr.h_j = p.h[j];
    return true;
  }

  /// The pass lists of the real particles from the Verlet lists: the j with r_ij^2 <
  /// max(H_i, H_j)^2, self included, ascending (counted, then filled: the layout depends on
  /// the particles alone).
  void filter_lists() {
    const long n = static_cast<long>(real_);
    pass_.offset.assign(real_ + 1, 0);
    auto each = [&](std::size_t i, auto&& take) {
      for (std::size_t k = lists_.offset[i]; k < lists_.offset[i + 1]; ++k) {
        const std::uint32_t j = lists_.index[k];
        if (r2_[k] < std::max(H2_[i], H2_[j])) take(j);
      }
    };
    parallel_for(n, options_.threads, [&](long ii) {
      const auto i = static_cast<std::size_t>(ii);
      std::size_t count = 0;
      each(i, [&](std::uint32_t) { ++count; });
      pass_.offset[i + 1] = count;
    });
    for (std::size_t i = 0; i < real_; ++i) pass_.offset[i + 1] += pass_.offset[i];
    pass_.index.resize(pass_.offset[real_]);
    parallel_for(n, options_.threads, [&](long ii) {
      const auto i = static_cast<std::size_t>(ii);
      std::size_t k = pass_.offset[i];
      each(i, [&](std::uint32_t j) { pass_.index[k++] = j; });
    });
    // Row i's entries j > i, its end, hold their terms at upper_[i] on.
    upper_.assign(real_ + 1, 0);
    for (std::size_t i = 0; i < real_; ++i) {
      const auto row = pass_.of(i);
      const auto above = row.end() - std::upper_bound(row.begin(), row.end(), i);
      upper_[i + 1] = upper_[i] + static_cast<std::size_t>(above);
    }
    // The lists are symmetric and ascending: walking i upwards, the entries (j, i) with
    // i < j fill the front of j's list in order.
    lower_entry_.resize(pass_.index.size());
    std::vector<std::size_t> next(pass_.offset.begin(), pass_.offset.end() - 1);
    for (std::size_t i = 0; i < real_; ++i)
      for (std::size_t k = pass_.offset[i]; k < pass_.offset[i + 1]; ++k) {
        const std::uint32_t j = pass_.index[k];
        if (j <= i || j >= real_) continue;
        if (pass_.index[next[j]] != i)
          throw std::logic_error("driver: the pass lists are not symmetric");
        lower_entry_[next[j]++] = term_of(i, k);
      }
  }

  /// Where the term of row i's entry k, a pair j > i, is kept (terms_ holds those only).
  std::size_t term_of(std::size_t i, std::size_t k) const {
    return upper_[i + 1] - (pass_.offset[i + 1] - k);
  }

  /// The grid search: makes the ghosts of the walls (dropped and re-created), bins all
  /// particles (re-sorting the real ones into cell order every `resort_interval` searches,
  /// for memory locality), solves the smoothing lengths over the grid, copies them to the
  /// ghosts and lists every pair within max(R_i, R_j), R = (1 + skin) H. The cells are as
  /// wide as the median support, not the largest: in Sedov's hot centre the supports grow
  /// four-fold, and cells sized by them made every particle test a fifth of the domain.
  void search(P& p) {
    p.resize(real_);
    const double fallback = initial_support(p);  // where h is not set yet
    auto support = [&](std::size_t i) { return p.h[i] > 0 ? K::Gamma * p.h[i] : fallback; };
    std::vector<double> H(real_);
    for (std::size_t i = 0; i < real_; ++i) H[i] = support(i);
    const double cell = cell_size(0.625 * (1 + skin_) * median(H));
    if (searches_++ % resort_interval == 0) {
      p.reorder(grid_.build(p.x, cell));
      built_ = false;
    }
    // Ghosts for every pair within the supports grown by a quarter and the skin; when some
    // solved support outgrows them, again from the solved ones.
    std::vector<double> ghost_reach(real_);
    // (after the re-sort: support(i) reads the particles in their new order)
    for (std::size_t i = 0; i < real_; ++i) ghost_reach[i] = (1.25 + skin_) * support(i);
    for (int attempt = 0;; ++attempt) {
      if (has_walls_) ghosts_ = make_ghosts(p, real_, walls_, std::span<const double>(ghost_reach));
      if (has_walls_ || !built_ || grid_.update(p.x, cell)) {
        grid_.build(p.x, cell);
        built_ = true;
      }
      solve_smoothing_lengths<K>(grid_, std::span<const Vec<Dim>>(p.x), std::span<double>(p.h),
                                 real_, options_.eta, options_.smoothing, options_.threads);
      bool covered = true;
      for (std::size_t i = 0; i < real_; ++i)
        if ((1 + skin_) * K::Gamma * p.h[i] > ghost_reach[i]) {
          covered = false;
          ghost_reach[i] = (1.25 + skin_) * K::Gamma * p.h[i];
        }
      if (!has_walls_ || covered) break;
      if (attempt == 4)
        throw NumericalFailure("the smoothing lengths keep outgrowing the walls' ghost layer");
    }
    refresh(p);
    std::vector<double> radius(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) radius[i] = (1 + skin_) * K::Gamma * p.h[i];
    // A ghost farther outside the box than its radius lists no real particle: no query.
    for (std::size_t g = real_; g < p.size(); ++g)
      if (outside_box(p.x[g]) >= radius[g]) radius[g] = 0;
    {
      // build_lists opens its parallel regions with the default team size; hold it to the
      // run's thread count (an idle second thread costs a scheduler wake-up per region).
      const int saved = omp_get_max_threads();
      omp_set_num_threads(options_.threads);
      lists_ = symmetric_lists(build_lists<Dim>(grid_, p.x, radius, real_));
      omp_set_num_threads(saved);
    }
    reach_.assign(radius.begin(), radius.begin() + static_cast<long>(real_));
    x_listed_.assign(p.x.begin(), p.x.begin() + static_cast<long>(real_));
    listed_ = true;
    measure_lists(p);
  }

  /// Distance from x to the box [0, box] (0 inside).
  double outside_box(const Vec<Dim>& x) const {
    double d2 = 0;
    for (int a = 0; a < Dim; ++a) {
      const double beyond = std::max({0.0, -x[a], x[a] - walls_.box[a]});
      d2 += beyond * beyond;
    }
    return std::sqrt(d2);
  }

  static double median(std::vector<double> v) {
    if (v.empty()) return 0;
    const auto mid = v.begin() + static_cast<long>(v.size() / 2);
    std::nth_element(v.begin(), mid, v.end());
    return *mid;
  }

  /// r2_[k]: the squared separation of the real particles' list entry k, now.
  void measure_lists(const P& p) {
    r2_.resize(lists_.offset[real_]);
    const long n = static_cast<long>(real_);
    parallel_for(n, options_.threads, [&](long ii) {
      const auto i = static_cast<std::size_t>(ii);
      for (std::size_t k = lists_.offset[i]; k < lists_.offset[i + 1]; ++k)
        r2_[k] = grid_.domain().separation(p.x[i], p.x[lists_.index[k]]).squaredNorm();
    });
  }

  /// The smoothing lengths from the last lists, if they still hold every neighbourhood: a
  /// pair now within max(H_i, H_j) was within max(H_i, H_j) + 2 d at the search (d the
  /// largest displacement since), so inside max(R_i, R_j) while every H_i + 2 d <= R_i (a
  /// ghost moves with its particle and has its H and R, so the ghosts made for pairs within
  /// max(R_i, R_j) still hold every such pair). False (h perhaps changed, still a fine
  /// start) when not.
  bool reuse_lists(P& p) {
    double d2 = 0;
    for (std::size_t i = 0; i < real_; ++i)
      d2 = std::max(d2, grid_.domain().separation(p.x[i], x_listed_[i]).squaredNorm());
    const double d = std::sqrt(d2);
    std::vector<double> reach(real_);
    for (std::size_t i = 0; i < real_; ++i) {
      reach[i] = reach_[i] - 2 * d;
      // A support already beyond its reach would fail the solve: search at once.
      if (K::Gamma * p.h[i] > reach[i]) return false;
    }
    refresh(p);  // the ghosts follow their particles
    measure_lists(p);
    if (!solve_smoothing_lengths<K>(grid_.domain(), std::span<const Vec<Dim>>(p.x), lists_, r2_,
                                    reach, std::span<double>(p.h), real_, options_.eta,
                                    options_.smoothing, options_.threads))
      return false;
    refresh(p);
    return true;
  }

  /// Gamma eta times the mean spacing of the particles' bounding box (periodic axes: the box).
  double initial_support(const P& p) const {
    double volume = 1;
    for (int d = 0; d < Dim; ++d) {
      double lo = std::numeric_limits<double>::infinity(), hi = -lo;
      for (std::size_t i = 0; i < real_; ++i) {
        const Vec<Dim>& x = p.x[i];
        lo = std::min(lo, x[d]);
        hi = std::max(hi, x[d]);
      }
      volume *= grid_.domain().periodic[d] ? grid_.domain().box[d] : std::max(hi - lo, 1e-300);
    }
    return K::Gamma * options_.eta * std::pow(volume / static_cast<double>(real_), 1.0 / Dim);
  }

  /// The cell width for supports up to H (a periodic axis cannot hold cells wider than half
  /// the box: minimum image).
  double cell_size(double H) const {
    for (int d = 0; d < Dim; ++d)
      if (grid_.domain().periodic[d]) H = std::min(H, 0.5 * grid_.domain().box[d]);
    return H;
  }

  /// Lowest-index unphysical particle (or non-finite position) -> NumericalFailure.
  void check(const S& s, const P& p) const {
    std::vector<unsigned char> bad(real_);
    parallel_for(static_cast<long>(real_), options_.threads, [&](long i) {
      const auto u = static_cast<std::size_t>(i);
      bad[u] = !p.x[u].allFinite() || !p.v[u].allFinite() || !s.check(p, u).empty();
    });
    const auto first = std::find(bad.begin(), bad.end(), 1);  // the lowest index
    if (first == bad.end()) return;
    const auto u = static_cast<std::size_t>(first - bad.begin());
    std::string what(s.check(p, u));
    if (what.empty()) what = "non-finite position or velocity";
    throw NumericalFailure(what + " at " + where(p, u));
  }

  DriverOptions options_;
  CellGrid<Dim> grid_;
  double n_neigh_;
  bool built_ = false;
  Walls<Dim> walls_;
  bool has_walls_ = false;
  std::size_t real_;
  double skin_;
  GhostMap<Dim> ghosts_;
  long searches_ = 0;
  bool listed_ = false;   ///< lists_ hold a search's pairs
  NeighbourLists lists_;  ///< pairs within max(R_i, R_j) at the last search, self included
  NeighbourLists pass_;   ///< of the real particles: pairs within max(H_i, H_j), self included
  std::vector<std::size_t> lower_entry_;      ///< entry k = (i, j), j < i: the term of (j, i)
  std::vector<std::size_t> upper_;            ///< row i's terms start at upper_[i]
  std::vector<typename S::ForceTerm> terms_;  ///< the force terms of the entries (i, j), i < j
  std::vector<double> r2_;          ///< squared separations of the real particles' list entries
  std::vector<double> reach_;       ///< R_i of the last search (real particles)
  std::vector<Vec<Dim>> x_listed_;  ///< positions at the last search (real particles)
  std::vector<double> H2_;          ///< (Gamma h)^2 of every particle, for the passes' reach
  std::vector<double> inv_H_, norm_;
  /// A pair of the density pass, r_ij < H_i and j != i, with W(r, h_i) and dW/dr(r, h_i).
  struct Gathered {
    Vec<Dim> dx;
    double r, W, dW;
    std::uint32_t j;
  };
  /// The density pass's pairs of real particle i (for the gradient pass):
  /// gathered_[pass_.offset[i] ..) in ascending j, gathered_count_[i] of them.
  std::vector<Gathered> gathered_;
  std::vector<std::size_t> gathered_count_;
  Closest closest_;
  long long density_pairs_ = 0, force_pairs_ = 0, between_work_ = 0;
};

}  // namespace hydro::particles
