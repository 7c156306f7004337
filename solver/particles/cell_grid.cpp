#include "solver/particles/cell_grid.hpp"

#include <limits>

#include "solver/error.hpp"

namespace hydro::particles {

template <int Dim>
std::vector<std::size_t> CellGrid<Dim>::build(std::span<const Vec<Dim>> x, double min_cell_size) {
  if (x.size() >= std::numeric_limits<std::uint32_t>::max())
    throw Error("cell grid: more than 2^32 - 1 particles");
  if (!(min_cell_size > 0)) throw Error("cell grid: the minimum cell size must be positive");
  // Extent: the box on periodic axes, the particles' bounding box on the others.
  Vec<Dim> extent;
  for (int d = 0; d < Dim; ++d) {
    if (domain_.periodic[d]) {
      origin_[d] = 0;
      extent[d] = domain_.box[d];
      if (min_cell_size > 0.5 * domain_.box[d])
        throw Error("cell grid: search radius " + std::to_string(min_cell_size) +
                    " exceeds half the periodic box along axis " + std::to_string(d));
    } else {
      double lo = std::numeric_limits<double>::infinity(), hi = -lo;
      for (const auto& p : x) {
        lo = std::min(lo, p[d]);
        hi = std::max(hi, p[d]);
      }
      origin_[d] = x.empty() ? 0 : lo;
      extent[d] = x.empty() ? 0 : hi - lo;
    }
  }
  // The finest grid with cells >= min_cell_size, at most 8 cells per particle.
  for (int d = 0; d < Dim; ++d) {
    const double n = std::floor(extent[d] / (min_cell_size * (1 + 1e-9)));
    cells_[d] = static_cast<int>(std::clamp(n, 1.0, 1e6));
  }
  std::size_t total = 1;
  while (true) {
    total = 1;
    for (int d = 0; d < Dim; ++d) {
      size_[d] = extent[d] > 0 ? extent[d] / cells_[d] : min_cell_size;
      inverse_size_[d] = 1 / size_[d];
      total *= static_cast<std::size_t>(cells_[d]);
    }
    if (total <= 8 * x.size() + 64) break;
    for (int d = 0; d < Dim; ++d) cells_[d] = std::max(1, cells_[d] / 2);
  }
  std::vector<std::uint32_t>& cell = cell_of_particle_;  // kept: no page faults per build
  cell.resize(x.size());
  start_.assign(total + 1, 0);
  for (std::size_t i = 0; i < x.size(); ++i) {
    std::size_t c = 0;
    for (int d = Dim - 1; d >= 0; --d)
      c = c * static_cast<std::size_t>(cells_[d]) + static_cast<std::size_t>(cell_of(x[i], d));
    cell[i] = static_cast<std::uint32_t>(c);
    ++start_[c + 1];
  }
  for (std::size_t c = 0; c < total; ++c) start_[c + 1] += start_[c];
  // Counting sort, stable in the old index.
  std::vector<std::uint32_t> next(start_.begin(), start_.end() - 1);
  index_.resize(x.size());
  for (std::size_t i = 0; i < x.size(); ++i)
    index_[next[cell[i]]++] = static_cast<std::uint32_t>(i);
  binned_.assign(x.begin(), x.end());
  std::vector<std::size_t> order(index_.begin(), index_.end());
  moved_ = 0;
  return order;
}

template <int Dim>
bool CellGrid<Dim>::update(std::span<const Vec<Dim>> x, double min_cell_size) {
  if (x.size() != binned_.size()) return true;
  double moved2 = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
    moved2 = std::max(moved2, domain_.separation(x[i], binned_[i]).squaredNorm());
  moved_ = std::sqrt(moved2);
  // Cells narrower than the search radius stay exact (queries widen their stencil) but cost
  // more; rebuild then, as after large moves.
  for (int d = 0; d < Dim; ++d)
    if (size_[d] < min_cell_size && cells_[d] > 1) return true;
  return moved_ > options_.resort_fraction * min_cell_width();
}

template class CellGrid<1>;
template class CellGrid<2>;
template class CellGrid<3>;

}  // namespace hydro::particles
