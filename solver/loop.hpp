#pragma once
// The time loop every method shares: output times and the end of a step.
#include <cstddef>
#include <vector>
#include "solver/run_config.hpp"

namespace hydro {

/// Where a step from t must end at the latest: the first output time after t, else t_end.
inline double next_stop(const Scene& scene, double t) {
  for (double o : scene.output_times)
    if (o > t && o < scene.t_end) return o;
  return scene.t_end;
}

/// Calls config.observe(state()) for each output time that t has reached since the `kept`
/// ones before (the run loops call it at the start and after every step).
template <class State>
void observe_outputs(const RunConfig& config, double t, std::size_t& kept, State&& state) {
  const std::vector<double>& times = config.scene.output_times;
  for (; kept < times.size() && times[kept] <= t; ++kept)
    if (config.observe) config.observe(state());
}

}  // namespace hydro
