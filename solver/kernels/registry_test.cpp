// The run-time kernel registry: names, dispatch to the right type, errors for unknown names.
#include <gtest/gtest.h>

#include <string>
#include <string_view>

#include "solver/error.hpp"
#include "solver/kernels/registry.hpp"

namespace hydro::kernels {
namespace {

TEST(Registry, DesignsKernelsComeFirstInTheirOrder) {
  const auto names = kernel_names();
  ASSERT_GE(names.size(), 6u);
  EXPECT_EQ(names[0], "cubic-spline");
  EXPECT_EQ(names[1], "quartic-spline");
  EXPECT_EQ(names[2], "quintic-spline");
  EXPECT_EQ(names[3], "wendland-c2");
  EXPECT_EQ(names[4], "wendland-c4");
  EXPECT_EQ(names[5], "wendland-c6");
}

TEST(Registry, DispatchesToTheNamedKernelAndDimension) {
  for (std::string_view name : kernel_names()) {
    for (int dim = 1; dim <= 3; ++dim) {
      const auto [got, got_dim] = with_dimension(dim, [&]<int D>() {
        return with_kernel<D>(name, []<class K>() {
          return std::pair<std::string_view, int>(K::name, K::dimension);
        });
      });
      EXPECT_EQ(got, name);
      EXPECT_EQ(got_dim, dim);
    }
  }
}

TEST(Registry, VoidCallablesAreCalledOnce) {
  int calls = 0;
  with_kernel<3>("quintic-spline", [&]<class K>() {
    static_assert(Kernel<K>);
    calls += K::name == "quintic-spline" && K::dimension == 3;
  });
  EXPECT_EQ(calls, 1);
}

TEST(Registry, UnknownKernelListsTheKnownOnes) {
  try {
    with_kernel<1>("gaussian", []<class K>() { return 0; });
    FAIL() << "no error for an unknown kernel";
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("gaussian"), std::string::npos);
    for (std::string_view name : kernel_names())
      EXPECT_NE(message.find(name), std::string::npos) << name;
  }
}

TEST(Registry, OnlyDimensionsOneToThree) {
  EXPECT_EQ(with_dimension(2, []<int D>() { return D; }), 2);
  EXPECT_THROW(with_dimension(0, []<int D>() { return D; }), Error);
  EXPECT_THROW(with_dimension(4, []<int D>() { return D; }), Error);
}

}  // namespace
}  // namespace hydro::kernels
