#pragma once
// The per-dimension entry points of meshless.cpp's dispatch, each in its own file
// (meshless_1d.cpp, meshless_2d.cpp, meshless_3d.cpp) so that the six kernel instantiations
// of one dimension compile apart from the others.
#include "solver/run_config.hpp"

namespace hydro::meshless::detail {

RunResult run_1d(const RunConfig& config);
RunResult run_2d(const RunConfig& config);
RunResult run_3d(const RunConfig& config);

}  // namespace hydro::meshless::detail
