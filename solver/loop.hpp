#pragma once
// The time loop every method shares (grid and particles): output times, the end of a step,
// limits, step-size collapse, stop reasons and the formatting of failures, in one place.
#include <chrono>
#include <cstddef>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>
#include "solver/error.hpp"
#include "solver/interrupt.hpp"
#include "solver/result.hpp"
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

/// Ends `result` with `status` and "what at step N, t = T".
inline void stop_run(RunResult& result, Status status, const std::string& what, long steps,
                     double t) {
  std::ostringstream out;
  out.precision(6);
  out << what << " at step " << steps << ", t = " << t;
  result.status = status;
  result.reason = out.str();
}

/// Runs `sim` from t = 0 to scene.t_end (steps cut to end exactly there and on the scene's
/// output times, where it shows the state to config.observe), checking the limits before and
/// the stability after every step: a NumericalFailure or a step below limits.min_dt_fraction
/// of the first is status unstable, an exceeded max_steps or wall_seconds is status failed;
/// the reason names `method` and says "at step N, t = T"; a requested stop throws Interrupted
/// (solver/interrupt.hpp) between steps. `sim` supplies start() (the state
/// at t = 0), time_step(), step(t, dt), size() (its elements) and snapshot(t), and may add
/// check_final() (the state at the end, which no further step checks).
template <class Sim>
RunResult run_loop(const RunConfig& config, Sim& sim, std::string_view method) {
  RunResult result;
  const auto start_time = std::chrono::steady_clock::now();
  const std::string prefix = std::string(method) + ": ";
  double t = 0, first_dt = 0;
  long steps = 0;
  std::size_t observed = 0;  // output times shown to config.observe
  try {
    sim.start();
    observe_outputs(config, t, observed, [&] { return sim.snapshot(t); });
    while (t < config.scene.t_end) {
      throw_if_interrupted();
      if (steps >= config.limits.max_steps) {
        stop_run(result, Status::failed,
                 "max_steps " + std::to_string(config.limits.max_steps) + " reached", steps, t);
        break;
      }
      const std::chrono::duration<double> wall = std::chrono::steady_clock::now() - start_time;
      if (wall.count() > config.limits.wall_seconds) {
        stop_run(result, Status::failed,
                 "wall_seconds " + std::to_string(config.limits.wall_seconds) + " exceeded", steps,
                 t);
        break;
      }
      const double dt_cfl = sim.time_step();
      if (steps == 0) {
        first_dt = dt_cfl;
        // t_end / dt predicts the steps: a run that cannot finish within max_steps stops now.
        const double predicted = (config.scene.t_end - t) / dt_cfl;
        if (predicted > static_cast<double>(config.limits.max_steps)) {
          std::ostringstream why;
          why.precision(3);
          why << "needs about " << predicted << " steps (t_end / first dt " << dt_cfl
              << "), more than limits.max_steps = " << config.limits.max_steps;
          stop_run(result, Status::failed, why.str(), steps, t);
          break;
        }
      }
      if (!(dt_cfl >= config.limits.min_dt_fraction * first_dt)) {
        std::ostringstream why;
        why.precision(6);
        why << prefix << "time step collapsed to " << dt_cfl << " (first step " << first_dt << ")";
        stop_run(result, Status::unstable, why.str(), steps, t);
        break;
      }
      const double stop = next_stop(config.scene, t);
      const bool last = dt_cfl >= stop - t;
      const double dt = last ? stop - t : dt_cfl;
      sim.step(t, dt);
      t = last ? stop : t + dt;
      ++steps;
      observe_outputs(config, t, observed, [&] { return sim.snapshot(t); });
    }
    if constexpr (requires { sim.check_final(); })
      if (result.status == Status::ok) sim.check_final();
  } catch (const NumericalFailure& e) {
    stop_run(result, Status::unstable, prefix + e.what(), steps, t);
  }
  result.steps = steps;
  result.element_steps = steps * static_cast<long long>(sim.size());
  result.final = sim.snapshot(t);
  return result;
}

}  // namespace hydro
