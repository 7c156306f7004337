#pragma once
// Distances from a centre over the scene's axes, shared by the scenes about a point.
#include <cmath>

#include "solver/setting.hpp"

namespace hydro::ic {

/// The distance from `centre` over the first `dimension` axes and the unit vector along it
/// (zero at the centre).
inline double radial(int dimension, const Point& x, const Point& centre, Point& unit) {
  double r2 = 0;
  unit = {0, 0, 0};
  for (int d = 0; d < dimension; ++d) r2 += (x[d] - centre[d]) * (x[d] - centre[d]);
  const double r = std::sqrt(r2);
  if (r > 0)
    for (int d = 0; d < dimension; ++d) unit[d] = (x[d] - centre[d]) / r;
  return r;
}

}  // namespace hydro::ic
