#pragma once
// For typed tests: every kernel of AllKernels in dimensions 1, 2 and 3 as testing::Types, so
// that a new kernel is tested by every typed kernel test without touching them.
#include <gtest/gtest.h>

#include "solver/kernels/kernels.hpp"

namespace hydro::kernels {

template <class List>
struct TestTypes;
template <template <int> class... Ks>
struct TestTypes<KernelList<Ks...>> {
  using type = testing::Types<Ks<1>..., Ks<2>..., Ks<3>...>;
};

/// Every kernel in every dimension.
using EveryKernel = TestTypes<AllKernels>::type;

}  // namespace hydro::kernels
