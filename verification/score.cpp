#include "verification/score.hpp"

#include <cmath>
#include <map>

#include "solver/error.hpp"
#include "solver/families.hpp"
#include "solver/ic/ic.hpp"
#include "solver/io/snapshot.hpp"
#include "solver/methods.hpp"

namespace hydro::verification {

int resolution_of(const Case& c, std::size_t particles, const std::string& file) {
  if (c.scene.particles) {  // initial.type = file: the run's particles are the file's
    if (particles == c.scene.particles->size())
      return ic::equivalent_resolution(*c.scene.particles);
    throw Error(file + ": " + std::to_string(particles) + " particles, the IC file of case '" +
                c.name + "' has " + std::to_string(c.scene.particles->size()));
  }
  const auto count = [&](int n) { return ic::from_scene(c.scene, n).size(); };
  const int n0 = 64;
  const double guess =
      n0 * std::pow(static_cast<double>(particles) / static_cast<double>(count(n0)),
                    1.0 / c.scene.dimension);
  if (guess >= 2 && guess < 1e7)
    for (int d = 0; d <= 3; ++d)
      for (const int n :
           {static_cast<int>(std::lround(guess)) + d, static_cast<int>(std::lround(guess)) - d})
        if (n >= 2 && count(n) == particles) return n;
  throw Error(file + ": " + std::to_string(particles) + " particles is no resolution of case '" +
              c.name + "' (give --resolutions)");
}

namespace {

/// A scored snapshot's gas state: its densities and, of pressures and internal energies, the
/// one it lacks from p = (gamma - 1) rho u (GIZMO and GADGET write no pressures).
Snapshot read_state(const std::filesystem::path& path, double gamma) {
  Snapshot s = io::read_snapshot(path);
  const std::string file = path.string();
  if (s.densities.empty())
    throw Error(file + ": dataset 'PartType0/Densities': missing (a scored snapshot needs it)");
  if (s.pressures.empty() && s.internal_energies.empty())
    throw Error(file +
                ": dataset 'PartType0/Pressures': missing, and no InternalEnergies to derive "
                "it from");
  const bool derive_p = s.pressures.empty(), derive_u = s.internal_energies.empty();
  s.pressures.resize(s.size());
  s.internal_energies.resize(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (derive_p) s.pressures[i] = (gamma - 1) * s.densities[i] * s.internal_energies[i];
    if (derive_u) s.internal_energies[i] = s.pressures[i] / ((gamma - 1) * s.densities[i]);
  }
  return s;
}

}  // namespace

VerifyOutcome score_snapshots(const Case& c, const std::vector<std::filesystem::path>& snapshots,
                              std::vector<int> resolutions, const std::string& label,
                              VerifyOptions options, std::ostream& log) {
  if (snapshots.empty()) throw Error("verify score: give the snapshots to score");
  if (!resolutions.empty() && resolutions.size() != snapshots.size())
    throw Error("--resolutions: " + std::to_string(resolutions.size()) + " for " +
                std::to_string(snapshots.size()) + " snapshots");
  if (resolutions.empty())
    for (const auto& path : snapshots)
      resolutions.push_back(resolution_of(c, io::read_snapshot(path).size(), path.string()));
  std::map<int, std::filesystem::path> at;
  for (std::size_t i = 0; i < snapshots.size(); ++i) {
    const std::string file = snapshots[i].string();
    if (!at.emplace(resolutions[i], snapshots[i]).second)
      throw Error(file + ": a second snapshot at resolution " + std::to_string(resolutions[i]) +
                  " (after " + at[resolutions[i]].string() + ")");
  }
  bool known = false;
  for (std::string_view m : method_names()) known = known || m == label;
  if (!known) add_method({label, "score", "snapshots scored as they are (verify score)", {}});
  options.overrides.axes.method = {label};
  options.overrides.axes.resolution = resolutions;
  if (!c.sweep.cfl.empty())
    options.overrides.axes.cfl = {c.sweep.cfl.front()};  // one point per snapshot
  options.fresh = true;                                  // the files may have changed since
  options.snapshots = false;                             // they are the user's, where they are
  const Scheme read = [&](const RunConfig& config) {
    if (config.choice.method != label) return run_method(config);  // a converged reference
    RunResult r;
    r.final = read_state(at.at(config.choice.resolution), c.scene.gamma);
    if (r.final.dimension != c.scene.dimension)
      throw Error(at.at(config.choice.resolution).string() + ": dimension " +
                  std::to_string(r.final.dimension) + ", the case's is " +
                  std::to_string(c.scene.dimension));
    r.formulation = "scored snapshot";
    return r;
  };
  return verify_case(c, options, log, read);
}

}  // namespace hydro::verification
