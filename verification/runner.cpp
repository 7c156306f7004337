#include "verification/runner.hpp"

#include "solver/interrupt.hpp"
#include "verification/converged.hpp"
#include "verification/fnv1a.hpp"

#include <omp.h>
#include <sys/resource.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <ctime>
#include <limits>
#include <mutex>
#include <thread>

namespace hydro::verification {

int hardware_cores() {
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

int threads_per_run(int jobs) {
  return jobs > 1 ? 1 : std::max(1, omp_get_max_threads());
}

namespace {

double cpu_seconds(bool process) {
  timespec ts{};
  clock_gettime(process ? CLOCK_PROCESS_CPUTIME_ID : CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;  // ru_maxrss is in kilobytes on Linux
}

std::size_t state_bytes(const Snapshot& s) {
  return s.coordinates.size() * sizeof(s.coordinates[0]) +
         s.velocities.size() * sizeof(s.velocities[0]) +
         (s.masses.size() + s.densities.size() + s.internal_energies.size() + s.pressures.size() +
          s.smoothing_lengths.size()) *
             sizeof(double) +
         s.ids.size() * sizeof(long long);
}

template <class T>
void add(Fnv1a& hash, const std::vector<T>& data) {
  hash.add({reinterpret_cast<const unsigned char*>(data.data()), data.size() * sizeof(T)});
}

}  // namespace

std::string state_hash(const Snapshot& s) {
  Fnv1a h;
  add(h, s.coordinates);
  add(h, s.velocities);
  add(h, s.masses);
  add(h, s.densities);
  add(h, s.internal_energies);
  add(h, s.pressures);
  add(h, s.smoothing_lengths);
  add(h, s.ids);
  return h.hex();
}

RunRecord run_point(const Case& c, const SweepPoint& point, const Scheme& scheme,
                    const Reference& reference, int threads, bool process_cpu, Snapshot* snapshot) {
  RunRecord rec;
  rec.choice = point.choice;
  rec.id = point.id;
  RunConfig config{c.scene, point.choice, c.limits, threads, {}};
  if (c.series)
    config.observe = [&](const Snapshot& s) {
      rec.series.emplace_back(s.time, series_measure(c, s));
    };
  RunResult result;
  const auto t0 = std::chrono::steady_clock::now();
  const double cpu0 = cpu_seconds(process_cpu);
  try {
    result = scheme(config);
  } catch (const NumericalFailure& e) {
    result.status = Status::unstable;
    result.reason = e.what();
  } catch (const Interrupted&) {
    throw;  // abandoned, not a result
  } catch (const std::exception& e) {
    result.status = Status::failed;
    result.reason = e.what();
  }
  rec.cpu_s = cpu_seconds(process_cpu) - cpu0 + result.child_cpu_s;
  rec.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  rec.peak_rss_mb = peak_rss_mb();
  rec.status = result.status;
  rec.reason = result.reason;
  rec.steps = result.steps;
  rec.element_steps = result.element_steps;
  rec.formulation = result.formulation;
  rec.parameters = result.parameters;
  rec.particles = result.final.size();
  rec.state_bytes = state_bytes(result.final);
  rec.state_hash = state_hash(result.final);
  if (rec.status == Status::ok && rec.wall_s > c.limits.wall_seconds) {
    rec.status = Status::failed;
    rec.reason = "timed out after " + std::to_string(rec.wall_s) +
                 " s (limits.wall_seconds = " + std::to_string(c.limits.wall_seconds) + ")";
  }
  const bool growth = std::find(c.compare.fields.begin(), c.compare.fields.end(), Field::growth) !=
                      c.compare.fields.end();
  // NaN without one (a std::optional here trips GCC 12's -Wmaybe-uninitialized).
  const double reference_rate = c.converged && c.converged->growth_rate
                                    ? *c.converged->growth_rate
                                    : std::numeric_limits<double>::quiet_NaN();
  if (rec.status == Status::ok && (reference || growth)) {
    try {
      if (c.series) rec.growth_rate = growth_rate(rec.series, c.series->fit);
      if (reference) {
        rec.errors = error_norms(c, result.final, reference);
        rec.front_offset_cells = front_offset(c, result.final, reference, point.choice.resolution);
      }
      if (growth && rec.growth_rate && std::isfinite(reference_rate)) {
        const double e = std::abs(*rec.growth_rate - reference_rate);
        rec.errors[Field::growth] = {e, e, e};
      }
      for (const auto& [f, n] : rec.errors)
        if (!std::isfinite(n.L1) || !std::isfinite(n.Linf)) {
          rec.status = Status::unstable;
          rec.reason = "non-finite " + std::string(name_of(field_names, f)) +
                       " in the final state at t = " + std::to_string(result.final.time);
          break;
        }
    } catch (const std::exception& e) {
      rec.status = Status::failed;
      rec.reason = std::string("measuring errors: ") + e.what();
      rec.errors.clear();
    }
  }
  if (snapshot) *snapshot = std::move(result.final);
  return rec;
}

double estimated_cost(const Case& c, const SweepPoint& point) {
  const RunConfig config{c.scene, point.choice, c.limits, 1, {}};
  return estimated_elements(config) * point.choice.resolution / point.choice.cfl;
}

std::vector<RunRecord> run_points(const Case& c, std::span<const SweepPoint> points,
                                  const Scheme& scheme, int jobs, int threads,
                                  const OnFinished& on_finished) {
  if (jobs <= 0) jobs = hardware_cores();
  const int workers = std::max(1, std::min<int>(jobs, static_cast<int>(points.size())));
  if (threads <= 0) threads = threads_per_run(jobs);
  const Reference reference = make_reference(c);
  std::vector<RunRecord> records(points.size());
  std::atomic<std::size_t> next{0};  // work distribution only; results go to fixed slots
  std::mutex report;
  std::exception_ptr callback_error;  // e.g. a results file that cannot be written
  std::exception_ptr interrupted;     // a stop request: the other workers stop too
  auto work = [&] {
    for (std::size_t i = next++; i < points.size(); i = next++) {
      {
        const std::lock_guard lock(report);
        if (callback_error) return;  // results cannot be kept (a full disk): stop
      }
      Snapshot snap;
      RunRecord rec;
      try {
        throw_if_interrupted();
        rec = run_point(c, points[i], scheme, reference, threads, jobs == 1, &snap);
      } catch (const Interrupted&) {
        const std::lock_guard lock(report);
        interrupted = std::current_exception();
        return;
      }
      const std::lock_guard lock(report);
      try {
        if (on_finished && !callback_error) on_finished(i, rec, snap);
      } catch (...) {
        callback_error = std::current_exception();
      }
      records[i] = std::move(rec);
    }
  };
  std::vector<std::jthread> pool;
  for (int w = 1; w < workers; ++w) pool.emplace_back(work);
  work();
  pool.clear();  // joins
  if (callback_error) std::rethrow_exception(callback_error);
  if (interrupted) std::rethrow_exception(interrupted);
  return records;
}

}  // namespace hydro::verification
