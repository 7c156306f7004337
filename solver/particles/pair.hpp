#pragma once
// What a scheme's pair function is given by the driver (driver.hpp): a header of its own so
// that a scheme's code depends on it, not on the driver and the kernels.
#include <cstddef>

#include "solver/gas/ideal_gas.hpp"

namespace hydro::particles {

/// What a pair function is given: the pair, its separation at the minimum image and the
/// kernel values at both smoothing lengths (H = Gamma h, Dehnen & Aly convention).
template <int Dim>
struct Pair {
  std::size_t i = 0, j = 0;
  Vec<Dim> dx = Vec<Dim>::Zero();  ///< x_i - x_j
  double r = 0;                    ///< |dx|
  double h_i = 0, h_j = 0;
  double W_i = 0, dW_i = 0;  ///< W(r, h_i), dW/dr(r, h_i)
  double W_j = 0, dW_j = 0;  ///< W(r, h_j), dW/dr(r, h_j) (force pass; zero otherwise)
  double dWdh_i = 0;         ///< dW/dh(r, h_i) (density pass; zero otherwise)
};

}  // namespace hydro::particles
