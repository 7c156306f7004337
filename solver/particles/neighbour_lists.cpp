#include "solver/particles/neighbour_lists.hpp"

#include <omp.h>

#include <algorithm>

#include "solver/first_error.hpp"

namespace hydro::particles {

template <int Dim>
NeighbourLists build_lists(const CellGrid<Dim>& grid, std::span<const Vec<Dim>> x,
                           std::span<const double> radius, std::size_t real) {
  // One walk per particle into a per-thread buffer over a contiguous range of particles,
  // then the buffers are copied into place: the layout depends on particle indices only.
  const std::size_t n = x.size();
  NeighbourLists lists;
  lists.offset.assign(n + 1, 0);
  std::vector<std::vector<std::uint32_t>> buffers;
  std::vector<std::size_t> first_particle;
  FirstError error;  // push_back may throw (bad_alloc): not out of the region
#pragma omp parallel
  {
#pragma omp single
    {
      const auto threads = static_cast<std::size_t>(omp_get_num_threads());
      buffers.resize(threads);
      first_particle.resize(threads + 1);
      for (std::size_t t = 0; t <= threads; ++t) first_particle[t] = n * t / threads;
    }
    const auto t = static_cast<std::size_t>(omp_get_thread_num());
    auto& buffer = buffers[t];
    error.guard(static_cast<long>(first_particle[t]), [&] {
      for (std::size_t i = first_particle[t]; i < first_particle[t + 1]; ++i) {
        const std::size_t begin = buffer.size();
        const std::size_t listed = i < real ? n : real;
        if (radius[i] > 0)  // else empty (r < 0 holds for no j)
          grid.for_each_neighbour(x, x[i], radius[i], [&](std::size_t j, const Vec<Dim>&, double) {
            if (j < listed) buffer.push_back(static_cast<std::uint32_t>(j));
          });
        std::sort(buffer.begin() + static_cast<long>(begin), buffer.end());
        lists.offset[i + 1] = buffer.size() - begin;
      }
    });
  }
  error.rethrow();
  for (std::size_t i = 0; i < n; ++i) lists.offset[i + 1] += lists.offset[i];
  lists.index.resize(lists.offset.back());
  for (std::size_t t = 0; t < buffers.size(); ++t)
    std::copy(buffers[t].begin(), buffers[t].end(),
              lists.index.begin() + static_cast<long>(lists.offset[first_particle[t]]));
  return lists;
}

template NeighbourLists build_lists<1>(const CellGrid<1>&, std::span<const Vec<1>>,
                                       std::span<const double>, std::size_t);
template NeighbourLists build_lists<2>(const CellGrid<2>&, std::span<const Vec<2>>,
                                       std::span<const double>, std::size_t);
template NeighbourLists build_lists<3>(const CellGrid<3>&, std::span<const Vec<3>>,
                                       std::span<const double>, std::size_t);

}  // namespace hydro::particles
