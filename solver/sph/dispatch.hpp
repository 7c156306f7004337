#pragma once
// The per-dimension entry points of sph.cpp's dispatch, each in its own file (sph_1d.cpp,
// sph_2d.cpp, sph_3d.cpp) so that the six kernel instantiations of one dimension compile
// apart from the others.
#include "solver/run_config.hpp"

namespace hydro::sph::detail {

RunResult run_1d(const RunConfig& config);
RunResult run_2d(const RunConfig& config);
RunResult run_3d(const RunConfig& config);

}  // namespace hydro::sph::detail
