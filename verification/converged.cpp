#include "verification/converged.hpp"

#include <algorithm>
#include <fstream>
#include <ostream>

#include "solver/io/snapshot.hpp"
#include "verification/results.hpp"

namespace hydro::verification {

using nlohmann::json;

namespace {

json series_json(const std::vector<std::pair<double, double>>& series) {
  json t = json::array(), v = json::array();
  for (const auto& [time, value] : series) {
    t.push_back(time);
    v.push_back(value);
  }
  return {{"t", t}, {"value", v}};
}

std::vector<std::pair<double, double>> series_of(const json& j) {
  std::vector<std::pair<double, double>> out;
  const auto& t = j.at("t");
  const auto& v = j.at("value");
  for (std::size_t i = 0; i < t.size(); ++i)
    out.emplace_back(t.at(i).get<double>(), v.at(i).get<double>());
  return out;
}

bool compares_fields(const Case& c) {
  return std::any_of(c.compare.fields.begin(), c.compare.fields.end(), per_element);
}

/// The reference's case: the scene and compared fields of `c`, default limits (a fine run
/// may take longer than the sweep's runs are allowed), no reference yet.
Case reference_case(const Case& c) {
  Case r = c;
  r.limits = RunLimits{};
  r.converged = nullptr;
  return r;
}

}  // namespace

json to_json(const ConvergedRun& r) {
  json errors = json::object();
  for (const auto& [f, n] : r.error_estimate)
    errors[std::string(name_of(field_names, f))] = {{"L1", n.L1}, {"L2", n.L2}, {"Linf", n.Linf}};
  json j = {{"type", "converged-grid"},
            {"id", r.id},
            {"method", r.choice.method},
            {"riemann", r.choice.riemann},
            {"limiter", r.choice.limiter},
            {"cfl", r.choice.cfl},
            {"resolution", r.choice.resolution},
            {"steps", r.steps},
            {"cpu_s", r.cpu_s},
            {"half_resolution", r.half_resolution},
            {"half_cpu_s", r.half_cpu_s},
            {"error_estimate", errors},
            {"series", series_json(r.series)},
            {"growth_rate", r.growth_rate ? json(*r.growth_rate) : json(nullptr)},
            {"file", r.final.size() > 0 ? json("reference/" + r.id + ".hdf5") : json(nullptr)},
            {"cached", r.cached}};
  return j;
}

std::shared_ptr<const ConvergedRun> converged_reference(const Case& c,
                                                        const std::filesystem::path& folder,
                                                        const Scheme& scheme, std::ostream& log) {
  const Case rc = reference_case(c);
  auto run = std::make_shared<ConvergedRun>();
  run->choice = c.reference_run;
  run->id = run_id(rc, run->choice);
  const std::filesystem::path dir = folder / "reference";
  const std::filesystem::path meta = dir / (run->id + ".json");
  const std::filesystem::path state = dir / (run->id + ".hdf5");
  const bool keep_final = compares_fields(c);

  if (std::filesystem::is_regular_file(meta) &&
      (!keep_final || std::filesystem::is_regular_file(state))) {
    try {
      std::ifstream in(meta);
      const json j = json::parse(in);
      run->steps = j.at("steps").get<long>();
      run->cpu_s = j.at("cpu_s").get<double>();
      run->half_resolution = j.at("half_resolution").get<int>();
      run->half_cpu_s = j.at("half_cpu_s").get<double>();
      for (const auto& [f, n] : j.at("error_estimate").items())
        run->error_estimate[parse_name(field_names, f, "field")] = {
            n.at("L1").get<double>(), n.at("L2").get<double>(), n.at("Linf").get<double>()};
      run->series = series_of(j.at("series"));
      if (j.at("growth_rate").is_number()) run->growth_rate = j.at("growth_rate").get<double>();
      if (keep_final) run->final = io::read_snapshot(state, io::Needs::state);
      run->cached = true;
      log << "reference: " << label(run->choice) << " from " << meta.string() << '\n';
      return run;
    } catch (const std::exception& e) {
      log << "reference: cache " << meta.string() << " unreadable (" << e.what()
          << "), running again\n";
      run->error_estimate.clear();
      run->series.clear();
      run->growth_rate.reset();
    }
  }

  log << "reference: running " << label(run->choice) << " and at half resolution (cached in "
      << dir.string() << ")\n"
      << std::flush;
  const int threads = 1;  // OpenMP's barriers cost more than a 1D line gains on a busy machine
  Snapshot snap;
  const RunRecord fine = run_point(rc, {run->choice, run->id}, scheme, {}, threads, true, &snap);
  if (fine.status != Status::ok)
    throw Error("converged-grid reference " + label(run->choice) + " ended " +
                std::string(name_of(status_names, fine.status)) + ": " + fine.reason);
  if (keep_final) run->final = std::move(snap);
  run->series = fine.series;
  run->growth_rate = fine.growth_rate;
  run->steps = fine.steps;
  run->cpu_s = fine.cpu_s;

  Case hc = rc;
  hc.converged = run;
  MethodChoice half = run->choice;
  half.resolution = run->choice.resolution / 2;
  const RunRecord coarse =
      run_point(hc, {half, run_id(hc, half)}, scheme, make_reference(hc), threads, true);
  if (coarse.status != Status::ok)
    throw Error("converged-grid reference: the half-resolution run " + label(half) + " ended " +
                std::string(name_of(status_names, coarse.status)) + ": " + coarse.reason);
  run->half_resolution = half.resolution;
  run->half_cpu_s = coarse.cpu_s;
  run->error_estimate = coarse.errors;

  std::filesystem::create_directories(dir);
  if (keep_final) io::write_snapshot(run->final, state);
  io::write_atomic(meta, to_json(*run).dump(1) + "\n");  // last: its presence means complete
  log << "reference: " << fine.cpu_s << " + " << coarse.cpu_s << " CPU s\n";
  return run;
}

}  // namespace hydro::verification
