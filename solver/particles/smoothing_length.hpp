#pragma once
// Smoothing lengths from the number density (seed section 7.1, eqs. 43-44):
//   f(h) = h^nu sum_j W(r_ij, h) - eta^nu = 0,
// with h the smoothing length of Dehnen & Aly 2012 (the seed's convention: support radius
// H = Gamma h, Gamma per kernel and dimension in kernels.hpp). `eta` is h in units of the
// mean particle spacing n^(-1/nu) in this convention everywhere in hydro-verify; Price's
// 2012 h (cubic support 2 h) is a different number: eta_Price = eta Gamma / 2 for the
// cubic spline.
#include <span>
#include <vector>

#include "solver/kernels/kernels.hpp"
#include "solver/particles/cell_grid.hpp"
#include "solver/particles/neighbour_lists.hpp"

namespace hydro::particles {

struct SmoothingOptions {
  /// Converged when |f(h)| <= tolerance * eta^nu, i.e. the number density matches eta to
  /// this relative tolerance (h itself is then accurate to about tolerance / nu).
  double tolerance = 1e-10;
  /// Newton and bisection steps per particle before NumericalFailure; bisection alone halves
  /// the bracket each step, so 100 steps resolve any bracket to round-off.
  int max_iterations = 100;
};

struct SmoothingStats {
  std::vector<int> n_neigh;  ///< particles j (self included) with r_ij < H_i, per solved particle
  long iterations = 0;       ///< summed over particles
  int most_iterations = 0;   ///< of the slowest particle
};

/// Solves f(h_i) = 0 for particles i < `count` by Newton-Raphson kept inside a bracket by
/// bisection, starting from h (non-positive h starts from eta times the mean spacing of the
/// grid). Neighbours are all particles of `x` (ghosts included), at current positions
/// indexed as at the grid's build; the search widens past the cells when h outgrows them.
/// Each particle gathers on its own, so results are identical for any `threads`.
/// Throws NumericalFailure naming the particle and its position when no root exists in the
/// box (too few particles) or the iteration cap is reached.
template <kernels::Kernel K>
SmoothingStats solve_smoothing_lengths(const CellGrid<K::dimension>& grid,
                                       std::span<const Vec<K::dimension>> x, std::span<double> h,
                                       std::size_t count, double eta,
                                       const SmoothingOptions& options = {}, int threads = 1);

/// The same solve with the candidates of particle i the particles of lists.of(i), their
/// squared distances (at the minimum image of `domain`) r2[k] for list entry k; the list must
/// hold every particle within reach[i] of i (Verlet lists with a skin: the driver's reuse
/// between searches). Summed in list order (ascending j), so results are identical for any
/// `threads`. Returns false, with h unchanged, when some support Gamma h_i would exceed
/// reach[i] (the caller then searches the grid); throws NumericalFailure as the grid solve
/// does (x names the particle).
template <kernels::Kernel K>
bool solve_smoothing_lengths(const Domain<K::dimension>& domain,
                             std::span<const Vec<K::dimension>> x, const NeighbourLists& lists,
                             std::span<const double> r2, std::span<const double> reach,
                             std::span<double> h, std::size_t count, double eta,
                             const SmoothingOptions& options = {}, int threads = 1);

/// SPH density rho_i = sum_j m_j W(r_ij, h_i) (seed eq. 39) of particles i < `count`,
/// gathered over all particles of `x` (ghosts included).
template <kernels::Kernel K>
std::vector<double> density_sum(const CellGrid<K::dimension>& grid,
                                std::span<const Vec<K::dimension>> x, std::span<const double> m,
                                std::span<const double> h, std::size_t count, int threads = 1);

}  // namespace hydro::particles
