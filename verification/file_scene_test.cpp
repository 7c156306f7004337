// initial.type = "file": a SWIFT-layout IC written by an independent writer (h5py) becomes the
// scene's particles; the sweep, the methods and the reference follow from the file; every
// particle method starts from an IC's internal energies at its own kernel density; and a file
// holding the built-in scene's particles gives the built-in runs to the last bit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <string>

#include "solver/families.hpp"
#include "solver/ic/ic.hpp"
#include "solver/io/snapshot.hpp"
#include "verification/case_file.hpp"
#include "verification/load_error.hpp"
#include "verification/measures.hpp"
#include "verification/runner.hpp"
#include "verification/sweep.hpp"

namespace hydro::verification {
namespace {

/// This test's own folder, created: ctest runs the tests of this file at once, in processes
/// of their own, and one writing tube.hdf5 while another reads it fails the reader.
std::filesystem::path dir() {
  const auto d = std::filesystem::path(HYDRO_BINARY_DIR) / "file_scene_test" /
                 testing::UnitTest::GetInstance()->current_test_info()->name();
  std::filesystem::create_directories(d);
  return d;
}

/// Writes a 1D SWIFT-style IC with h5py, as SWIFT's makeIC.py scripts do: no densities, no
/// pressures, specific internal energies; 40 equal-mass particles of a Sod-like tube, dense
/// on the left (spacing 1/64) and thin on the right (spacing 1/16).
std::filesystem::path write_swift_ic() {
  const auto ic = dir() / "tube.hdf5", script = dir() / "write_ic.py";
  std::ofstream(script) << R"(import sys, h5py, numpy as np
x = np.concatenate([(np.arange(32) + 0.5) / 64, 0.5 + (np.arange(8) + 0.5) / 16])
n = len(x)
with h5py.File(sys.argv[1], "w") as f:
    h = f.create_group("Header")
    h.attrs["BoxSize"] = 1.0
    h.attrs["Dimension"] = 1
    h.attrs["NumPart_Total"] = np.array([n, 0, 0, 0, 0, 0], dtype=np.uint32)
    h.attrs["Flag_Entropy_ICs"] = np.zeros(6, dtype=np.uint32)
    p = f.create_group("PartType0")
    c = np.zeros((n, 3)); c[:, 0] = x
    p["Coordinates"] = c
    p["Velocities"] = np.zeros((n, 3))
    p["Masses"] = np.full(n, 1 / 64)
    p["SmoothingLength"] = np.full(n, 2 / 64)
    p["InternalEnergy"] = np.where(x < 0.5, 2.5, 2.0)
    p["ParticleIDs"] = np.arange(1, n + 1, dtype=np.uint64)
)";
  const std::string command = "/usr/bin/python3 " + script.string() + " " + ic.string();
  EXPECT_EQ(std::system(command.c_str()), 0) << command << " (python3-h5py: ci/bootstrap)";
  return ic;
}

/// A case of `ic` (path as written in the file) with an exact-riemann reference.
std::filesystem::path write_case(const std::string& name, const std::string& path,
                                 const std::string& methods = "\"sph\", \"mfm\", \"mfv\"") {
  const auto file = dir() / (name + ".toml");
  std::ofstream(file) << "dimension = 1\ngamma = 1.4\nt_end = 0.05\nbox = [1.0]\n"
                         "boundary = \"transmissive\"\n[initial]\ntype = \"file\"\npath = \""
                      << path
                      << "\"\n[reference]\ntype = \"exact-riemann\"\nx0 = 0.5\n"
                         "left = { rho = 1.0, p = 1.0 }\nright = { rho = 0.25, p = 0.2 }\n"
                         "[sweep]\nmethod = ["
                      << methods << "]\n";
  return file;
}

/// sod's sweep cut to each particle method once (cubic spline at eta 1.2, where sod sweeps two
/// neighbour numbers; HLLC, van Leer), at `resolution` if given.
SweepOverrides each_particle_method_once(int resolution = 0) {
  SweepOverrides o;
  parse_axis_option(o.axes, "--methods", "sph,mfm,mfv");
  parse_axis_option(o.axes, "--kernels", "cubic-spline");
  parse_axis_option(o.axes, "--eta", "1.2");
  parse_axis_option(o.axes, "--riemann", "hllc");
  parse_axis_option(o.axes, "--limiter", "vanleer");
  if (resolution > 0) parse_axis_option(o.axes, "--resolutions", std::to_string(resolution));
  return o;
}

TEST(FileScene, TheFilesParticlesFixTheSceneAndTheResolution) {
  write_swift_ic();
  const Case c = load_case(write_case("tube", "tube.hdf5"));  // beside the case file
  ASSERT_TRUE(c.scene.particles);
  EXPECT_EQ(c.scene.particles->size(), 40u);
  EXPECT_TRUE(c.scene.particles->pressures.empty());  // p from the run's kernel density
  // 40 particles in a box of 1: the resolution of a uniform spacing of 1/40.
  EXPECT_EQ(c.sweep.resolution, std::vector<int>{40});
  bool absolute = false;
  for (const auto& [k, v] : c.resolved)
    if (k == "initial.path") absolute = v == "\"" + (dir() / "tube.hdf5").string() + "\"";
  EXPECT_TRUE(absolute) << "results.json names the file it ran";
  const auto& ref = std::get<reference::ExactRiemannParams>(*c.reference_params);
  EXPECT_DOUBLE_EQ(ref.right->p, 0.2);
  for (const SweepPoint& p : expand(c, {})) EXPECT_EQ(p.choice.resolution, 40);

  // What the file fixes cannot be given otherwise; grid methods have no particles to start from.
  const auto file = write_case("tube", "tube.hdf5");
  EXPECT_NE(load_error(file, {"sweep.resolution=[64]"}).find("fix the resolution at 40"),
            std::string::npos);
  EXPECT_NO_THROW(load_case(file, {"sweep.resolution=[40]"}));
  EXPECT_NE(load_error(write_case("grid", "tube.hdf5", "\"sph\", \"grid-muscl\""))
                .find("'grid-muscl' does not start from particles"),
            std::string::npos);
  SweepOverrides grid;
  parse_axis_option(grid.axes, "--methods", "grid-godunov");
  EXPECT_THROW(expand(c, grid), Error);
  SweepOverrides finer;
  parse_axis_option(finer.axes, "--resolutions", "80");
  EXPECT_THROW(expand(c, finer), Error);
  EXPECT_NE(load_error(file, {"initial.arrangement=\"glass\""}).find("initial.arrangement"),
            std::string::npos);
  // The reference's states: a file scene has none to lend.
  EXPECT_NE(load_error(file, {"reference={type=\"exact-riemann\", x0=0.5}"})
                .find("key 'reference.left': required table missing"),
            std::string::npos);
  // The seed's ASCII particle IC is a file scene too (its rows give pressures).
  std::ofstream(dir() / "four.txt") << "ndim = 1\nnpart = 4\n0.125 0.25 0 1\n0.375 0.25 0 1\n"
                                       "0.625 0.25 0 0.5\n0.875 0.25 0 0.5\n";
  const Case ascii = load_case(write_case("ascii", "four.txt"));
  ASSERT_TRUE(ascii.scene.particles);
  EXPECT_EQ(ascii.scene.particles->pressures, (std::vector<double>{1, 1, 0.5, 0.5}));
  EXPECT_EQ(ascii.sweep.resolution, std::vector<int>{4});
  // A missing file names the key; --set paths are the working folder's.
  EXPECT_NE(load_error(write_case("missing", "no-such.hdf5")).find("key 'initial.path'"),
            std::string::npos);
  const auto here = std::filesystem::current_path();
  std::filesystem::current_path(dir());
  EXPECT_NO_THROW(load_case(file, {"initial.path=tube.hdf5"}));
  std::filesystem::current_path(here);
  EXPECT_NE(load_error(file, {"initial.path=tube.hdf5"}).find("no such IC file"),
            std::string::npos);
}

// At t = 0 each particle keeps the file's u, and its pressure is (gamma - 1) rho u at its own
// kernel density rho: a wrong factor or exponent of the conversion fails by far more than the
// few roundings of p -> A (or E) -> p.
TEST(FileScene, EveryParticleMethodStartsFromTheFilesInternalEnergies) {
  write_swift_ic();
  const Case c = load_case(write_case("start", "tube.hdf5"), {"t_end=0"});
  const Reference ref = make_reference(c);
  const Snapshot& ic = *c.scene.particles;
  int particle_methods = 0;
  for (const SweepPoint& point : expand(c, {})) {
    ++particle_methods;
    Snapshot s;
    const RunRecord r = run_point(c, point, run_method, ref, 1, false, &s);
    ASSERT_EQ(r.status, Status::ok) << point.choice.method << ": " << r.reason;
    ASSERT_EQ(s.size(), ic.size());
    for (std::size_t i = 0; i < s.size(); ++i) {
      EXPECT_NEAR(s.internal_energies[i], ic.internal_energies[i], 1e-14 * ic.internal_energies[i])
          << point.choice.method << " particle " << i;
      const double p = 0.4 * s.densities[i] * ic.internal_energies[i];
      EXPECT_NEAR(s.pressures[i], p, 1e-14 * p) << point.choice.method << " particle " << i;
    }
  }
  EXPECT_EQ(particle_methods, 3);
}

// The built-in sod's own particles, written to a file with their pressures (initial.heat =
// "pressure"), or as SWIFT's makeIC.py writes them, with u and neither densities nor pressures
// ("energy"): the file scene's runs are the built-in runs, bit for bit (the same final state
// hash).
TEST(FileScene, AFileOfTheBuiltInParticlesGivesTheBuiltInRuns) {
  for (const std::string heat : {"pressure", "energy"}) {
    const Case sod = load_case(find_case("sod"), {"initial.heat=" + heat});
    Snapshot particles = ic::from_scene(sod.scene, 64);
    particles.smoothing_lengths.clear();  // not found yet (0)
    if (heat == "energy") {
      particles.densities.clear();
      particles.pressures.clear();
    }
    io::write_snapshot(particles, dir() / ("sod64" + heat + ".hdf5"));
    const Case file =
        load_case(write_case("sod64", "sod64" + heat + ".hdf5"),
                  {"t_end=0.2", "reference.right={rho=0.125, p=0.1}", "compare.region=[0.1, 0.9]"});
    const SweepOverrides one = each_particle_method_once(), at64 = each_particle_method_once(64);
    const auto built_in = expand(sod, at64), from_file = expand(file, one);
    ASSERT_EQ(built_in.size(), 3u);
    ASSERT_EQ(from_file.size(), 3u);
    for (std::size_t k = 0; k < 3; ++k) {
      const RunRecord a = run_point(sod, built_in[k], run_method, make_reference(sod), 1, false);
      const RunRecord b = run_point(file, from_file[k], run_method, make_reference(file), 1, false);
      EXPECT_EQ(a.status, Status::ok);
      EXPECT_EQ(b.state_hash, a.state_hash) << heat << " " << built_in[k].choice.method;
      EXPECT_EQ(b.errors.at(Field::rho).L1, a.errors.at(Field::rho).L1);
    }
  }
}

// initial.heat: at t = 0 each particle keeps its state's pressure ("pressure") or its state's
// u = p / ((gamma - 1) rho_state) with p = (gamma - 1) rho u at its own kernel density
// ("energy"), in every particle method; the two differ where the kernel smooths the jump.
TEST(FileScene, InitialHeatKeepsTheStatesPressureOrItsInternalEnergy) {
  const SweepOverrides at64 = each_particle_method_once(64);
  for (const bool energy : {false, true}) {
    const std::string heat = std::string("initial.heat=") + (energy ? "energy" : "pressure");
    const Case c = load_case(find_case("sod"), {"t_end=0", heat});
    const Snapshot ic = ic::from_scene(c.scene, 64);
    int smoothed = 0, runs = 0;
    for (const SweepPoint& point : expand(c, at64)) {
      ++runs;
      Snapshot s;
      const RunRecord r = run_point(c, point, run_method, make_reference(c), 1, false, &s);
      ASSERT_EQ(r.status, Status::ok) << point.choice.method << ": " << r.reason;
      ASSERT_EQ(s.size(), ic.size());
      for (std::size_t i = 0; i < s.size(); ++i) {
        const double state_rho = ic.pressures[i] / (0.4 * ic.internal_energies[i]);
        if (std::abs(s.densities[i] / state_rho - 1) > 0.01) ++smoothed;
        const double p = energy ? 0.4 * s.densities[i] * ic.internal_energies[i] : ic.pressures[i];
        EXPECT_NEAR(s.pressures[i], p, 1e-14 * p) << point.choice.method << " particle " << i;
      }
    }
    EXPECT_EQ(runs, 3);
    EXPECT_GE(smoothed, 3 * 2) << "the kernel smooths the jump: the heat choice matters there";
  }
}

// initial.arrangement = "file": a tile written by h5py (3 x 3 jittered points in a cube of
// side 2, as a glass from another code) repeated over the box at resolution 6 (2 x 1 copies
// in a box 1 x 0.5), each copy scaled to its cell, and the scene's state on every particle.
TEST(FileScene, ATileFileIsAnArrangement) {
  const auto script = dir() / "write_tile.py";
  std::ofstream(script) << R"(import sys, h5py, numpy as np
g = (np.arange(3) + 0.5) * 2 / 3
x, y = np.meshgrid(g, g, indexing="ij")
c = np.zeros((9, 3)); c[:, 0] = x.ravel() + 0.1; c[:, 1] = y.ravel() - 0.05
with h5py.File(sys.argv[1], "w") as f:
    h = f.create_group("Header")
    h.attrs["BoxSize"] = 2.0
    h.attrs["Dimension"] = 2
    h.attrs["NumPart_Total"] = np.array([9, 0, 0, 0, 0, 0], dtype=np.uint32)
    p = f.create_group("PartType0")
    p["Coordinates"] = c
    p["Velocities"] = np.zeros((9, 3))
    p["Masses"] = np.full(9, 4 / 9)
    p["InternalEnergy"] = np.ones(9)
)";
  const std::string command =
      "/usr/bin/python3 " + script.string() + " " + (dir() / "tile.hdf5").string();
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  const auto file = dir() / "tiled.toml";
  std::ofstream(file)
      << "dimension = 2\ngamma = 1.4\nt_end = 0.01\nbox = [1.0, 0.5]\n"
         "boundary = \"periodic\"\n[initial]\ntype = \"uniform\"\nrho = 2.0\n"
         "p = 1.0\nu = 0.5\narrangement = \"file\"\narrangement_file = \"tile.hdf5\"\n"
         "[sweep]\nresolution = [12]\nmethod = [\"sph\", \"mfm\"]\n";
  const Case c = load_case(file);
  ASSERT_TRUE(c.scene.tile);
  const Snapshot s = ic::from_scene(c.scene, 6);
  ASSERT_EQ(s.size(), 18u);
  const Snapshot& tile = *c.scene.tile;
  double mass = 0;
  for (std::size_t copy = 0; copy < 2; ++copy)
    for (std::size_t i = 0; i < 9; ++i) {
      const std::size_t k = copy * 9 + i;
      EXPECT_DOUBLE_EQ(s.coordinates[k][0],
                       (static_cast<double>(copy) + tile.coordinates[i][0] / 2) * 0.5)
          << k;
      EXPECT_DOUBLE_EQ(s.coordinates[k][1], tile.coordinates[i][1] / 2 * 0.5) << k;
      EXPECT_EQ(s.velocities[k][0], 0.5);
      EXPECT_EQ(s.pressures[k], 1.0);
      mass += s.masses[k];
    }
  EXPECT_NEAR(mass, 2.0 * 0.5, 1e-15);  // rho times the box volume
  // Resolutions are multiples of the tile's 3 particles per axis; a tile is n^dim particles.
  EXPECT_THROW(ic::from_scene(c.scene, 4), Error);
  EXPECT_NE(load_error(file, {"dimension=3", "box=[1.0, 0.5, 0.5]"}).find("a tile of dimension 2"),
            std::string::npos);
  // A uniform flow on the tiles (4 x 2 copies) stays a run like any other.
  for (const SweepPoint& p : expand(c, {})) {
    const RunRecord r = run_point(c, p, run_method, make_reference(c), 1, false);
    EXPECT_EQ(r.status, Status::ok) << r.reason;
    EXPECT_EQ(r.particles, 72u);
  }
}

}  // namespace
}  // namespace hydro::verification
