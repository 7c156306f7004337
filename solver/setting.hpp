#pragma once
// What every part of a scene is evaluated in: its dimension, the box [0, box) per axis and
// the gas's adiabatic index. The initial conditions (ic/scenes/) and references take it.
#include <array>

namespace hydro {

/// A point; the components beyond the dimension are ignored.
using Point = std::array<double, 3>;

struct Setting {
  int dimension = 1;
  double gamma = 5.0 / 3.0;
  std::array<double, 3> box{1, 1, 1};
};

}  // namespace hydro
