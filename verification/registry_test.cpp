// The lists (methods of the families, kernels, Riemann solvers, limiters, scenes, references)
// as the case loader, the sweep and the runner see them: every entry runs end to end, and a
// name missing from a list is an error that lists the names it knows.
#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <utility>
#include <variant>

#include "solver/families.hpp"
#include "solver/kernels/by_name.hpp"
#include "verification/case_file.hpp"
#include "verification/load_error.hpp"
#include "verification/runner.hpp"
#include "verification/sweep.hpp"

namespace hydro::verification {
namespace {

/// A short smooth problem for `method`: a linear sound wave (Euler methods) or an advected sine
/// (advection methods), on which every kernel, Riemann solver and limiter must run ok.
std::filesystem::path case_for(const MethodInfo& m) {
  const auto file =
      std::filesystem::path(HYDRO_BINARY_DIR) / ("registry_test_" + std::string(m.name) + ".toml");
  std::ofstream out(file);
  if (m.equations == Equations::advection)
    out << "dimension = 1\nt_end = 0.05\nboundary = \"periodic\"\n"
           "[initial]\ntype = \"advection\"\n[reference]\ntype = \"advection\"\n";
  else
    out << "dimension = 1\ngamma = 1.4\nt_end = 0.05\nboundary = \"periodic\"\n"
           "[initial]\ntype = \"sound-wave\"\n[reference]\ntype = \"sound-wave\"\n";
  out << "[sweep]\nresolution = [32]\nmethod = [\"" << m.name << "\"]\ncfl = [0.4]\n";
  return file;
}

TEST(Registry, EveryMethodRunsWithEveryKernelSolverAndLimiterItUses) {
  for (const MethodInfo& m : methods()) {
    const Case c = load_case(case_for(m));
    SweepOverrides all;
    parse_axis_option(all.axes, "--kernels", "all");
    parse_axis_option(all.axes, "--riemann", "all");
    parse_axis_option(all.axes, "--limiter", "all");
    const std::vector<SweepPoint> points = expand(c, all);
    const std::size_t expected = (m.axes.kernel ? kernels::names().size() : 1) *
                                 (m.axes.riemann ? riemann::solver_names().size() : 1) *
                                 (m.axes.limiter ? reconstruction::limiter_names().size() : 1);
    ASSERT_EQ(points.size(), expected) << m.name;
    const Reference reference = make_reference(c);
    for (const SweepPoint& p : points) {
      const RunRecord r = run_point(c, p, run_method, reference, 1, false);
      EXPECT_EQ(r.status, Status::ok) << label(p.choice) << ": " << r.reason;
      EXPECT_GT(r.steps, 0) << label(p.choice);
      EXPECT_FALSE(r.errors.empty()) << label(p.choice);
    }
  }
}

TEST(Registry, EveryFamilyHasItsMethodsAndEveryMethodAFamily) {
  std::size_t listed = 0;
  for_each_family([&]<class F>() {
    for (const MethodInfo& m : F::methods) {
      EXPECT_EQ(m.family, F::name) << m.name;
      EXPECT_EQ(method_info(m.name).family, F::name) << m.name;
      ++listed;
    }
  });
  EXPECT_EQ(listed, methods().size());
}

TEST(Registry, ANameMissingFromAListIsAnErrorListingTheKnownOnes) {
  const auto sod = case_for(method_info("mfm"));
  const std::vector<std::string> reference_names = [] {
    std::vector<std::string> out{"none", "converged-grid"};
    for (std::string_view n : reference::reference_names()) out.emplace_back(n);
    return out;
  }();
  struct Missing {
    std::string set, message;
  };
  const Missing cases[] = {
      {"sweep.kernel=[\"gaussian\"]",
       "unknown kernel 'gaussian' (known: " + joined(kernels::names()) + ")"},
      {"sweep.riemann=[\"roe\"]",
       "unknown riemann solver 'roe' (known: " + joined(riemann::solver_names()) + ")"},
      {"sweep.limiter=[\"koren\"]",
       "unknown limiter 'koren' (known: " + joined(reconstruction::limiter_names()) + ")"},
      {"sweep.method=[\"sph-crk\"]",
       "unknown method 'sph-crk' (known: " + joined(method_names()) + ")"},
      {"reference.type=\"ritchie\"",
       "unknown reference 'ritchie' (known: " + joined(reference_names) + ")"},
  };
  for (const auto& [set, message] : cases) {
    const std::string got = load_error(sod, {set});
    EXPECT_TRUE(got.starts_with("--set: key '")) << got;
    EXPECT_TRUE(got.ends_with(message)) << got << "\nexpected the end: " << message;
  }
  std::vector<std::string_view> scenes;
  [&]<std::size_t... I>(std::index_sequence<I...>) {
    (scenes.push_back(std::variant_alternative_t<I, InitialCondition>::name), ...);
  }
  (std::make_index_sequence<std::variant_size_v<InitialCondition>>{});
  EXPECT_TRUE(load_error(sod, {"initial.type=\"vortex\""})
                  .ends_with("unknown initial condition 'vortex' (known: " + joined(scenes) + ")"));
}

}  // namespace
}  // namespace hydro::verification
