#pragma once
// Readers for the seed C code's grid initial-condition files. Two kinds, named by a first
// `filetype = ...` line; `//` and `#` start comments, blank lines are skipped:
//   filetype = two-state   then `name = value` lines rho_L u_L p_L rho_R u_R p_R (a Riemann
//                          problem along x, discontinuity at the middle of the box);
//   filetype = arbitrary   then `nx = N`, `ndim = D` and N^D rows, one per cell, x varying
//                          fastest: `rho u p` in 1D, `rho ux uy p` in 2D.
#include <filesystem>
#include <vector>

#include "solver/scene.hpp"

namespace hydro::io {

/// The contents of one seed grid IC file.
struct SeedGridIC {
  enum class Type { two_state, arbitrary } type = Type::two_state;
  RiemannIC riemann;            ///< two-state: left/right states, x0 = 0.5 along x
  int nx = 0;                   ///< arbitrary: cells per axis
  int ndim = 1;                 ///< arbitrary: dimension (1 or 2)
  std::vector<GasState> cells;  ///< arbitrary: nx^ndim cells, x fastest
};

/// Reads a seed grid IC file. Throws Error naming the file and line (and key) for an unknown
/// filetype or key, a missing or repeated key, a malformed number, a row with the wrong
/// number of values, a non-positive density, a negative pressure, or a truncated file.
SeedGridIC read_seed_grid_ic(const std::filesystem::path& path);

}  // namespace hydro::io
