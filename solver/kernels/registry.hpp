#pragma once
// The run-time choice of kernel and dimension: a name turns into a compile-time kernel type
// of AllKernels (kernels.hpp), so a scheme is written once as a template, instantiated per
// (kernel, dimension) and picked once per run: no virtual call per interaction.
#include <string>
#include <string_view>
#include <utility>

#include "solver/choices.hpp"
#include "solver/error.hpp"
#include "solver/kernels/kernels.hpp"

namespace hydro::kernels {

/// The names of all kernels, in list order.
constexpr auto kernel_names() {
  return names_of(AllKernels::at<1>{});
}

/// Calls f.template operator()<K<Dim>>() for the kernel K named `name` and returns its result;
/// an unknown name is an Error listing the known ones.
template <int Dim, class F>
decltype(auto) with_kernel(std::string_view name, F&& f) {
  return with_choice(AllKernels::at<Dim>{}, name, "kernel", std::forward<F>(f));
}

/// with_kernel in the dimension `dim` (1, 2 or 3).
template <class F>
decltype(auto) with_kernel_in(std::string_view name, int dim, F&& f) {
  return with_dimension(dim, [&]<int D>() { return with_kernel<D>(name, f); });
}

}  // namespace hydro::kernels
