#pragma once
// The uniform cell grid of the seed's section 6.1: equal cells, as wide as the caller asks
// (the driver: a typical support, not the largest), at most 8 per particle; a query of any
// radius visits the cells its ball overlaps. The seed also coarsens the grid until every
// cell with its neighbours holds 2 N_neigh particles, for its h iteration's candidates; our
// h solve widens its own search, and that rule made one sparse region (Sedov's hot centre)
// coarsen the whole grid. Particles are binned by a counting sort (callers may permute
// their arrays into that order for memory locality). The sort is redone only when particles
// moved more than a fraction of a cell since the last one; until then queries widen their
// stencil by the largest displacement, so results stay exact.
// Periodic axes use the minimum image.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "solver/gas/ideal_gas.hpp"

namespace hydro::particles {

/// The box [0, box) of periodic axes; non-periodic axes extend over the particles (ghosts
/// included), whatever `box` says.
template <int Dim>
struct Domain {
  Vec<Dim> box = Vec<Dim>::Ones();
  std::array<bool, Dim> periodic{};

  /// x_i - x_j, folded to the minimum image along periodic axes.
  Vec<Dim> separation(const Vec<Dim>& xi, const Vec<Dim>& xj) const {
    Vec<Dim> dx = xi - xj;
    for (int d = 0; d < Dim; ++d) {
      if (!periodic[d]) continue;
      if (dx[d] > 0.5 * box[d])
        dx[d] -= box[d];
      else if (dx[d] < -0.5 * box[d])
        dx[d] += box[d];
    }
    return dx;
  }
  /// Maps x into [0, box) along periodic axes.
  Vec<Dim> wrap(Vec<Dim> x) const {
    for (int d = 0; d < Dim; ++d)
      if (periodic[d]) {
        x[d] -= box[d] * std::floor(x[d] / box[d]);
        if (x[d] >= box[d]) x[d] = 0;  // -tiny rounds up to box
      }
    return x;
  }
};

struct GridOptions {
  /// Re-sort when some particle moved farther than this fraction of a cell since the last sort.
  double resort_fraction = 0.25;
};

template <int Dim>
class CellGrid {
 public:
  CellGrid(Domain<Dim> domain, GridOptions options) : domain_(domain), options_(options) {}

  /// Bins positions `x` into the finest cells at least `min_cell_size` wide with at most 8
  /// cells per particle (plus 64). Returns the
  /// permutation into cell order (new index i takes old index order[i]). Queries work on the
  /// arrays as they are; for memory locality a caller may permute its arrays by the returned
  /// order (Particles::reorder) and then build again (the second build finds the particles
  /// in cell order, so its index runs are contiguous).
  std::vector<std::size_t> build(std::span<const Vec<Dim>> x, double min_cell_size);

  /// Records how far the particles moved since the last build (arrays in the same order as
  /// at that build). True when a rebuild is due: a move beyond the resort fraction,
  /// a larger `min_cell_size` than the cells, or a change of particle count.
  bool update(std::span<const Vec<Dim>> x, double min_cell_size);

  /// Calls f(j, dx, r2) for every particle j with r2 = |dx|^2 < R^2, dx = x_i - x_j at the
  /// minimum image, where xi is any point; x are the current positions, indexed as at build.
  /// Visits j in an order fixed by the grid and xi alone (deterministic sums).
  template <class F>
  void for_each_neighbour(std::span<const Vec<Dim>> x, const Vec<Dim>& xi, double R, F&& f) const {
    const double R2 = R * R;
    std::array<int, Dim> lo, count;
    stencil(xi, R + moved_, lo, count);
    std::array<int, Dim> k{};
    while (true) {
      std::size_t cell = 0;
      for (int d = Dim - 1; d >= 0; --d) {
        int c = lo[d] + k[d];
        if (c >= cells_[d]) c -= cells_[d];
        cell = cell * static_cast<std::size_t>(cells_[d]) + static_cast<std::size_t>(c);
      }
      for (std::uint32_t k_ = start_[cell]; k_ < start_[cell + 1]; ++k_) {
        const std::uint32_t j = index_[k_];
        const Vec<Dim> dx = domain_.separation(xi, x[j]);
        const double r2 = dx.squaredNorm();
        if (r2 < R2) f(static_cast<std::size_t>(j), dx, r2);
      }
      int d = 0;
      while (d < Dim && ++k[d] == count[d]) k[d++] = 0;
      if (d == Dim) break;
    }
  }

  const Domain<Dim>& domain() const { return domain_; }
  /// Cells per axis.
  const std::array<int, Dim>& cells() const { return cells_; }
  /// Width of a cell per axis.
  const Vec<Dim>& cell_size() const { return size_; }
  /// The smallest cell width: the radius a 3^Dim stencil covers.
  double min_cell_width() const { return size_.minCoeff(); }
  /// Largest displacement since the last build (added to every query radius).
  double moved() const { return moved_; }
  /// Bytes held by the grid (cell starts and the binned positions).
  std::size_t bytes() const {
    return (start_.capacity() + index_.capacity()) * sizeof(std::uint32_t) +
           binned_.capacity() * sizeof(Vec<Dim>);
  }

 private:
  /// Cell of x along axis d (clamped: positions past the last face belong to the last cell).
  int cell_of(const Vec<Dim>& x, int d) const {
    double u = x[d] - origin_[d];
    if (domain_.periodic[d]) u -= domain_.box[d] * std::floor(u / domain_.box[d]);
    const int c = static_cast<int>(std::floor(u * inverse_size_[d]));
    return std::clamp(c, 0, cells_[d] - 1);
  }
  /// The cells along each axis that can hold a particle within `R` of xi: first cell and
  /// count, the cells of xi - R to xi + R (floor is monotone, so no particle within R lies
  /// outside), never visiting a cell twice on a periodic axis.
  void stencil(const Vec<Dim>& xi, double R, std::array<int, Dim>& lo,
               std::array<int, Dim>& count) const {
    for (int d = 0; d < Dim; ++d) {
      // The margin covers the rounding of x_i - x_j and of the cell index at a face.
      const double reach = R * (1 + 1e-9) + 1e-12 * (std::abs(origin_[d]) + size_[d] * cells_[d]);
      const double u = xi[d] - origin_[d];
      const int first = static_cast<int>(std::floor((u - reach) * inverse_size_[d]));
      const int last = static_cast<int>(std::floor((u + reach) * inverse_size_[d]));
      if (domain_.periodic[d]) {
        // u may lie in [-box, 2 box) for drifted particles; cells wrap modulo cells_.
        if (last - first + 1 >= cells_[d]) {
          lo[d] = 0;
          count[d] = cells_[d];
        } else {
          lo[d] = ((first % cells_[d]) + cells_[d]) % cells_[d];
          count[d] = last - first + 1;
        }
      } else {
        lo[d] = std::clamp(first, 0, cells_[d] - 1);
        count[d] = std::clamp(last, 0, cells_[d] - 1) - lo[d] + 1;
      }
    }
  }

  Domain<Dim> domain_;
  GridOptions options_;
  std::array<int, Dim> cells_{};
  Vec<Dim> origin_ = Vec<Dim>::Zero();
  Vec<Dim> size_ = Vec<Dim>::Ones();
  Vec<Dim> inverse_size_ = Vec<Dim>::Ones();
  std::vector<std::uint32_t> start_;             ///< cell c holds index_[start_[c] .. start_[c+1])
  std::vector<std::uint32_t> index_;             ///< particle indices in cell order (counting sort)
  std::vector<Vec<Dim>> binned_;                 ///< positions at the last build
  std::vector<std::uint32_t> cell_of_particle_;  ///< scratch of build()
  double moved_ = 0;
};

extern template class CellGrid<1>;
extern template class CellGrid<2>;
extern template class CellGrid<3>;

}  // namespace hydro::particles
