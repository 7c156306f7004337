#include "reference/references.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "solver/error.hpp"

namespace hydro::reference {
namespace {

TEST(References, EveryTypeBuildsFromItsDefaultsAndEvaluates) {
  for_each_choice(AllReferences{}, []<class R>() {
    const ReferenceParams params = typename R::Params{};
    const std::unique_ptr<Reference> ref = make_reference(params);
    ASSERT_NE(ref, nullptr) << R::name;
    EXPECT_NE(dynamic_cast<const R*>(ref.get()), nullptr) << R::name;
    const FlowState w = ref->at({0.45, 0.55, 0.5}, 0.1);
    EXPECT_TRUE(std::isfinite(w.rho) && w.rho > 0) << R::name;
    EXPECT_TRUE(std::isfinite(w.p) && w.p >= 0) << R::name;
    EXPECT_FALSE(std::isnan(ref->jump_distance({0.45, 0.55, 0.5}, 0.1))) << R::name;
  });
}

TEST(References, FilledParametersReachTheReference) {
  SedovParams sedov;
  sedov.dimension = 2;
  sedov.energy = 3;
  sedov.centre = {0.5, 0.5, 0};
  const std::unique_ptr<Reference> ref = make_reference(sedov);
  const Sedov direct(sedov);
  const Point x{0.5 + 0.5 * direct.shock_radius(0.2), 0.5, 0};
  EXPECT_EQ(ref->at(x, 0.2).rho, direct.at(x, 0.2).rho);
  EXPECT_EQ(ref->at(x, 0.2).p, direct.at(x, 0.2).p);
}

TEST(References, UnknownNamesAndBadParametersAreErrors) {
  try {
    with_reference("sedov-taylor", []<class R>() {});
    FAIL() << "no Error";
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("sedov-taylor"), std::string::npos);
    for (std::string_view name : reference_names())
      EXPECT_NE(message.find(std::string(name)), std::string::npos) << name;
  }
  SoundWaveParams bad;
  bad.amplitude = 0.5;
  EXPECT_THROW(make_reference(bad), Error);
}

TEST(References, AdvectedProfileIsTheShiftedInitialProfile) {
  AdvectedProfileParams p;
  p.profile.velocity = 0.7;
  const AdvectedProfile ref(p);
  for (double x : {0.1, 0.35, 0.9})
    EXPECT_DOUBLE_EQ(ref.at({x, 0, 0}, 3.0).rho, p.profile.value_at(x, 1.0, 3.0));
  // One period later the profile is back.
  EXPECT_NEAR(ref.at({0.3, 0, 0}, 1 / 0.7).rho, p.profile.value_at(0.3, 1.0), 1e-12);
}

}  // namespace
}  // namespace hydro::reference
