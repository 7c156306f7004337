#pragma once
// The state of a run at one time, in the SWIFT / GADGET-HDF5 layout of DESIGN.md (io/snapshot
// writes and reads it): what every method gives back and every reader returns.
#include <array>
#include <cstddef>
#include <vector>

namespace hydro {

/// The state at one time, in the SWIFT / GADGET-HDF5 layout of DESIGN.md. Grid runs store
/// cell centres as particles (mass = rho * cell volume) and their shape in grid_shape;
/// advection runs store the scalar in `densities`.
struct Snapshot {
  int dimension = 1;
  double time = 0;
  std::array<double, 3> box{1, 1, 1};
  std::vector<std::array<double, 3>> coordinates;
  std::vector<std::array<double, 3>> velocities;
  std::vector<double> masses;
  std::vector<double> densities;
  std::vector<double> internal_energies;
  std::vector<double> pressures;
  std::vector<double> smoothing_lengths;
  std::vector<long long> ids;
  std::array<int, 3> grid_shape{0, 0, 0};  ///< all zero for particle runs

  std::size_t size() const { return coordinates.size(); }
};

}  // namespace hydro
