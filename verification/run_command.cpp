// `hydro run`: one simulation of a case file, its final snapshot written as HDF5.
#include <iostream>
#include <memory>

#include "solver/families.hpp"
#include "solver/ic/ic.hpp"
#include "solver/io/snapshot.hpp"
#include "verification/case_file.hpp"
#include "verification/commands.hpp"
#include "verification/runner.hpp"

namespace hydro::commands {

void add_run(CLI::App& app, int& status) {
  struct Options {
    std::string file;
    std::vector<std::string> sets;
    std::string out = ".";
    std::string method;
    std::string ic;
  };
  auto opts = std::make_shared<Options>();
  CLI::App* cmd =
      app.add_subcommand("run", "one simulation of a case file (its first sweep point)");
  cmd->add_option("case", opts->file, "case TOML file (or the name of a case in cases/)")
      ->required();
  cmd->add_option("--set", opts->sets, "override a case key: dotted.key=value (repeatable)");
  cmd->add_option("--out", opts->out, "folder of the snapshot (default: .)");
  cmd->add_option("--method", opts->method,
                  "run the first sweep point of this method (default: of the first method)");
  cmd->add_option("--ic", opts->ic,
                  "start from the particles of this IC file (SWIFT / GADGET HDF5 or the seed's "
                  "ASCII format) instead of placing the case's own");
  cmd->callback([opts, &status] {
    using namespace verification;
    if (std::filesystem::exists(opts->out) && !std::filesystem::is_directory(opts->out))
      throw Error("--out '" + opts->out + "': not a folder");
    Case c = load_case(find_case(opts->file), opts->sets);
    if (c.type != CaseType::simulation)
      throw Error(c.file.string() + ": case type '" +
                  std::string(name_of(case_type_names, c.type)) +
                  "' runs no simulation; use verify --case " + c.name);
    SweepOverrides overrides;
    if (!opts->method.empty()) parse_axis_option(overrides.axes, "--method", opts->method);
    const SweepPoint point = expand(c, overrides).front();
    if (!opts->ic.empty()) {
      if (!method_info(point.choice.method).particles)
        throw Error("--ic: method '" + point.choice.method +
                    "' does not start from particles (an IC file holds particles: give "
                    "--method sph, mfm or mfv)");
      c.scene.particles =
          std::make_shared<const Snapshot>(ic::particles_from_file(c.scene, opts->ic));
    }
    Snapshot snap;
    const RunRecord r =
        run_point(c, point, run_method, make_reference(c), threads_per_run(1), true, &snap);
    std::filesystem::create_directories(opts->out);
    const auto path = std::filesystem::path(opts->out) / (c.name + ".hdf5");
    if (snap.size() > 0) io::write_snapshot(snap, path);
    std::cout << name_of(status_names, r.status) << ' ' << label(r.choice) << "  steps " << r.steps
              << "  wall " << r.wall_s << " s";
    for (const auto& [f, n] : r.errors)
      std::cout << "  L1(" << name_of(field_names, f) << ") " << n.L1;
    if (!r.reason.empty()) std::cout << "  (" << r.reason << ')';
    std::cout << '\n';
    if (snap.size() > 0) std::cout << "snapshot: " << path.string() << '\n';
    status = r.status == Status::ok ? 0 : 1;
  });
}

}  // namespace hydro::commands
