#pragma once
// Density profiles along one axis, for placing equal-mass particles on them (ic::from_scene).
#include <functional>

namespace hydro::ic {

/// What a scene whose density varies along one axis gives (its `mass_profile`): the axis and
/// the integral cumulative(x) = int_0^x rho, the mass per unit cross-section between the low
/// face and x, in closed form.
struct MassProfile {
  int axis = 0;
  std::function<double(double)> cumulative;
};

/// A MassProfile with its density(x) = rho(x) > 0 for x in [0, L] (L the box along the
/// axis), which ic::axis_profile takes from the scene's state so that the integral and the
/// density are of one definition (ic_test checks each integral against its density).
struct AxisProfile {
  int axis = 0;
  std::function<double(double)> density;
  std::function<double(double)> cumulative;
};

}  // namespace hydro::ic
