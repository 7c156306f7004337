// Case validation in the library: defaults, method tables, --set validated like the file, the
// limits on size and nesting. The bad inputs of testdata/ run through the programs in
// tests/check_bad_inputs.py.
#include "verification/case_file.hpp"
#include "solver/families.hpp"
#include "verification/load_error.hpp"
#include "verification/sweep.hpp"

#include <gtest/gtest.h>

#include <fstream>

namespace hydro::verification {
namespace {

const std::filesystem::path testdata =
    std::filesystem::path(HYDRO_SOURCE_DIR) / "verification/testdata";

TEST(CaseFile, ValidCaseResolvesDefaults) {
  const Case c = load_case(testdata / "valid.toml");
  EXPECT_EQ(c.name, "valid");
  EXPECT_EQ(c.scene.dimension, 1);
  EXPECT_DOUBLE_EQ(c.scene.gamma, 1.4);
  EXPECT_EQ(c.scene.boundary[0][1], Boundary::transmissive);
  const auto& ic = std::get<RiemannIC>(c.scene.initial);
  EXPECT_DOUBLE_EQ(ic.x0, 0.5);  // default
  EXPECT_DOUBLE_EQ(ic.right.rho, 0.125);
  EXPECT_EQ(c.compare.fields, (std::vector<Field>{Field::rho, Field::u, Field::p}));
  EXPECT_EQ(c.sweep.riemann, (std::vector<std::string>{"hllc"}));
  EXPECT_TRUE(c.sweep.cfl.empty());  // not given: each method's default (sweep_test)
  EXPECT_DOUBLE_EQ(c.compare.region[1], 1.0);
  // --show lists every resolved key, defaults included, and the key table.
  const std::string shown = show_case(c);
  EXPECT_NE(shown.find("initial.x0 = 0.5\n"), std::string::npos);
  EXPECT_NE(shown.find("sweep.limiter = [\"vanleer\"]\n"), std::string::npos);
  EXPECT_NE(shown.find("# limits.wall_seconds = 600.0"), std::string::npos);
}

TEST(CaseFile, MethodTablesGiveOneMethodItsOwnAxes) {
  const Case c =
      load_case(testdata / "valid.toml",
                {"sweep.method=[\"grid-godunov\", \"sph\"]", "sweep.sph.resolution=[8, 12]",
                 "sweep.sph.kernel=[\"wendland-c4\"]", "quick.sph.resolution=[4]"});
  ASSERT_EQ(c.sweep_of.count("sph"), 1u);
  EXPECT_EQ(c.sweep_of.at("sph").resolution, (std::vector<int>{8, 12}));
  EXPECT_EQ(c.sweep_of.at("sph").kernel, (std::vector<std::string>{"wendland-c4"}));
  EXPECT_TRUE(c.sweep_of.at("sph").cfl.empty());  // not given: the general axis
  EXPECT_EQ(c.quick_of.at("sph").resolution, (std::vector<int>{4}));
  EXPECT_EQ(c.sweep_of.count("grid-godunov"), 0u);
  const std::string shown = show_case(c);
  EXPECT_NE(shown.find("sweep.sph.resolution = [8, 12]\n"), std::string::npos);
  EXPECT_NE(shown.find("quick.sph.resolution = [4]\n"), std::string::npos);
}

TEST(CaseFile, SetOverridesAndIsValidated) {
  const auto file = testdata / "valid.toml";
  const Case c = load_case(file, {"initial.left.rho=2", "sweep.method=grid-waf", "sweep.cfl=0.5"});
  EXPECT_DOUBLE_EQ(std::get<RiemannIC>(c.scene.initial).left.rho, 2.0);
  EXPECT_EQ(c.sweep.method, (std::vector<std::string>{"grid-waf"}));  // bare word = string
  EXPECT_EQ(c.sweep.cfl, (std::vector<double>{0.5}));
  EXPECT_EQ(load_error(file, {"initial.left.rho=-2"}),
            "--set: key 'initial.left.rho': value -2 out of range (must be > 0.0)");
  EXPECT_EQ(load_error(file, {"sweep.limiter=bad"}),
            "--set: key 'sweep.limiter': unknown limiter 'bad' (known: none, minmod, superbee, "
            "vanleer, mc)");
  EXPECT_EQ(load_error(file, {"initial.colour=1"}), "--set: key 'initial.colour': unknown key");
  EXPECT_EQ(load_error(file, {"novalue"}), "--set 'novalue': expected dotted.key=value");
}

TEST(CaseFile, OversizedFileIsRefusedBeforeParsing) {
  const auto file = std::filesystem::path(HYDRO_BINARY_DIR) / "case_file_test_large.toml";
  std::ofstream(file) << "# " << std::string(1 << 20, 'x') << '\n';
  EXPECT_EQ(load_error(file), file.string() + ": larger than 1048576 bytes");
}

TEST(CaseFile, MethodListFromSetDropsTheTablesOfTheMethodsItLeavesOut) {
  const auto file = std::filesystem::path(HYDRO_BINARY_DIR) / "case_file_test_tables.toml";
  std::ofstream(file) << "dimension = 1\nt_end = 0.1\nboundary = \"transmissive\"\n"
                         "[initial]\ntype = \"riemann\"\nleft = { rho = 1.0, p = 1.0 }\n"
                         "right = { rho = 0.125, p = 0.1 }\n[reference]\ntype = \"exact-riemann\"\n"
                         "[sweep]\nresolution = [16]\nmethod = [\"sph\", \"mfv\"]\n"
                         "[sweep.mfv]\nresolution = [8]\n";
  const Case c = load_case(file, {R"(sweep.method=["sph", "mfm"])"});
  EXPECT_EQ(c.sweep.method, (std::vector<std::string>{"sph", "mfm"}));
  EXPECT_EQ(c.sweep_of.count("mfv"), 0u);
  // The dropped table is still checked against its method.
  std::ofstream(file, std::ios::app) << "kernel = [\"gaussian\"]\n";
  EXPECT_NE(load_error(file, {"sweep.method=sph"}).find("key 'sweep.mfv.kernel': unknown kernel"),
            std::string::npos);
}

TEST(CaseFile, FactoryReferenceTakesTheSceneAndTheInitialConditionsParameters) {
  const auto file = std::filesystem::path(HYDRO_BINARY_DIR) / "case_file_test_sedov.toml";
  std::ofstream(file) << "dimension = 2\ngamma = 1.4\nt_end = 0.1\nboundary = \"reflective\"\n"
                         "[initial]\ntype = \"sedov\"\nenergy = 0.5\ncentre = [0.0, 0.0]\n"
                         "[reference]\ntype = \"sedov\"\nrho0 = 2.0\n"
                         "[compare]\nexclude_jump_width = 0.05\n"
                         "[sweep]\nresolution = [16]\nmethod = [\"grid-muscl\"]\n";
  const Case c = load_case(file);
  ASSERT_TRUE(c.reference_params);
  const auto& p = std::get<reference::SedovParams>(*c.reference_params);
  EXPECT_EQ(p.dimension, 2);
  EXPECT_DOUBLE_EQ(p.gamma, 1.4);
  EXPECT_DOUBLE_EQ(p.energy, 0.5);  // from initial.energy
  EXPECT_DOUBLE_EQ(p.rho0, 2.0);    // given
  EXPECT_DOUBLE_EQ(c.compare.exclude_jump_width, 0.05);
  EXPECT_EQ(c.compare.centre, (std::array<double, 3>{0, 0, 0}));  // the reference's centre
  // exact-riemann keeps taking its states from the initial condition.
  const Case sod = load_case(testdata / "valid.toml");
  const auto& r = std::get<reference::ExactRiemannParams>(*sod.reference_params);
  EXPECT_DOUBLE_EQ(r.right->rho, 0.125);
  EXPECT_DOUBLE_EQ(r.x0, 0.5);
}

TEST(CaseFile, ArrangementAndSeedAreValidatedAndShown) {
  const auto file = std::filesystem::path(HYDRO_BINARY_DIR) / "case_file_test_uniform.toml";
  std::ofstream(file) << "dimension = 2\nt_end = 0.1\n"
                         "[initial]\ntype = \"uniform\"\nrho = 1.0\np = 1.0\n"
                         "[sweep]\nresolution = [16]\nmethod = [\"grid-muscl\"]\n";
  const Case c = load_case(file);
  EXPECT_EQ(c.scene.arrangement, Arrangement::cubic);
  EXPECT_NE(show_case(c).find("initial.arrangement = \"cubic\"\n"), std::string::npos);
  const Case r = load_case(file, {"initial.arrangement=random", "initial.seed=7"});
  EXPECT_EQ(r.scene.arrangement, Arrangement::random);
  EXPECT_EQ(r.scene.seed, 7u);
  EXPECT_NE(show_case(r).find("initial.seed = 7\n"), std::string::npos);
  EXPECT_EQ(load_case(file, {"initial.arrangement=random"}).scene.seed, 1u);  // default
  EXPECT_EQ(load_error(file, {"initial.arrangement=glas"}),
            "--set: key 'initial.arrangement': unknown arrangement 'glas' (known: cubic, "
            "hexagonal, random, glass, file)");
  // A glass is relaxed in a periodic box (this case's default boundary); walls are an error.
  EXPECT_EQ(load_case(file, {"initial.arrangement=glass"}).scene.arrangement, Arrangement::glass);
  const std::string walled = load_error(file, {"initial.arrangement=glass", "boundary=reflective"});
  EXPECT_NE(walled.find("key 'initial.arrangement': glass is relaxed in a periodic box"),
            std::string::npos)
      << walled;
  EXPECT_TRUE(load_error(file, {"initial.arrangement=random", "initial.seed=-1"})
                  .starts_with("--set: key 'initial.seed': value -1 out of range (must be >= 0.0)"))
      << load_error(file, {"initial.arrangement=random", "initial.seed=-1"});
  EXPECT_EQ(load_error(file, {"initial.arrangement=random", "initial.seed=1.5"}),
            "--set: key 'initial.seed': expected an integer, got floating");
  // A seed without the random arrangement is named, not silently ignored.
  EXPECT_NE(load_error(file, {"initial.seed=3"}).find("key 'initial.seed': not used"),
            std::string::npos)
      << load_error(file, {"initial.seed=3"});
  // Riemann places a cubic lattice per state, or for a sharp planar jump a glass per state
  // (relaxed in a periodic box of its region: walls along the jump's axis are allowed).
  const std::string riemann_only =
      "--set: key 'initial.arrangement': riemann places a cubic lattice per state, or a glass "
      "per state for a sharp planar jump: \"cubic\", or \"glass\" with circular = false and "
      "smoothing = 0";
  EXPECT_EQ(load_error(testdata / "valid.toml", {"initial.arrangement=hexagonal"}), riemann_only);
  EXPECT_EQ(load_case(testdata / "valid.toml", {"initial.arrangement=glass"}).scene.arrangement,
            Arrangement::glass);
  EXPECT_EQ(
      load_error(testdata / "valid.toml", {"initial.arrangement=glass", "initial.smoothing=2"}),
      riemann_only);
  EXPECT_EQ(
      load_error(testdata / "valid.toml", {"initial.arrangement=glass", "initial.circular=true"}),
      riemann_only);
}

/// A 1D uniform-gas case file in the build tree, named `name`, ending with `tail` (its sweep
/// and option tables).
MeshlessOptions meshless_of(const Case& c) {
  return std::any_cast<MeshlessOptions>(c.options.at("meshless"));
}
SphOptions sph_of(const Case& c) {
  return std::any_cast<SphOptions>(c.options.at("sph"));
}

std::filesystem::path uniform_case(const std::string& name, const std::string& tail) {
  const auto file = std::filesystem::path(HYDRO_BINARY_DIR) / name;
  std::ofstream(file) << "dimension = 1\nt_end = 0.1\n"
                         "[initial]\ntype = \"uniform\"\nrho = 1.0\np = 1.0\n"
                      << tail;
  return file;
}

TEST(CaseFile, MeshlessTableReachesEverySweepPointAndIsValidated) {
  const auto file = uniform_case("case_file_test_meshless.toml",
                                 "[sweep]\nresolution = [16]\nmethod = [\"mfm\", \"mfv\"]\n"
                                 "[meshless]\npairwise_limiter = false\n");
  const Case c = load_case(file);
  EXPECT_FALSE(meshless_of(c).pairwise_limiter);
  EXPECT_DOUBLE_EQ(meshless_of(c).condition_limit, 1e3);  // default
  EXPECT_NE(show_case(c).find("meshless.pairwise_limiter = false\n"), std::string::npos);
  const auto points = expand(c);
  ASSERT_EQ(points.size(), 2u);
  for (const auto& p : points)
    EXPECT_FALSE(family_options<MeshlessOptions>(p.choice).pairwise_limiter);
  // The option is part of what a run computes, so of its id.
  EXPECT_NE(points[0].id, expand(load_case(file, {"meshless.pairwise_limiter=true"}))[0].id);
  EXPECT_EQ(load_error(file, {"meshless.pairwise_limiter=1"}),
            "--set: key 'meshless.pairwise_limiter': expected a boolean, got integer");
  EXPECT_EQ(load_error(file, {"meshless.degenerate_limit=10"}),
            "--set: key 'meshless.degenerate_limit': must be >= meshless.condition_limit");
  // face_closure: off by default, a name, shown, settable, part of the run id.
  EXPECT_EQ(meshless_of(c).face_closure, FaceClosure::none);
  EXPECT_NE(show_case(c).find("meshless.face_closure = \"none\"\n"), std::string::npos);
  const Case closed = load_case(file, {"meshless.face_closure=\"laplacian\""});
  EXPECT_EQ(meshless_of(closed).face_closure, FaceClosure::laplacian);
  EXPECT_EQ(family_options<MeshlessOptions>(expand(closed)[0].choice).face_closure,
            FaceClosure::laplacian);
  EXPECT_NE(points[0].id, expand(closed)[0].id);
  EXPECT_EQ(load_error(file, {"meshless.face_closure=exact"}),
            "--set: key 'meshless.face_closure': unknown face closure 'exact' (known: none, "
            "laplacian)");
  // dual_energy: off (0) by default, a fraction in [0, 1), shown, settable, part of the run id.
  EXPECT_EQ(meshless_of(c).dual_energy, 0.0);
  EXPECT_NE(show_case(c).find("meshless.dual_energy = 0.0\n"), std::string::npos);
  const Case dual = load_case(file, {"meshless.dual_energy=1e-3"});
  EXPECT_DOUBLE_EQ(family_options<MeshlessOptions>(expand(dual)[0].choice).dual_energy, 1e-3);
  EXPECT_NE(points[0].id, expand(dual)[0].id);
  EXPECT_EQ(load_error(file, {"meshless.dual_energy=1.0"}),
            "--set: key 'meshless.dual_energy': value 1.0 out of range (must be [0.0, 1.0))");
}

TEST(CaseFile, SphTableReachesEverySweepPointAndIsValidated) {
  const auto file = uniform_case("case_file_test_sph.toml",
                                 "[sweep]\nresolution = [16, 32]\nmethod = [\"sph\"]\n"
                                 "[sph]\nalpha = 0.5\nalpha_switch = \"morris-monaghan\"\n");
  const Case c = load_case(file);
  EXPECT_DOUBLE_EQ(sph_of(c).alpha, 0.5);
  EXPECT_DOUBLE_EQ(sph_of(c).beta, 2.0);  // default
  EXPECT_NE(show_case(c).find("sph.alpha = 0.5\n"), std::string::npos);
  const auto points = expand(c);
  ASSERT_EQ(points.size(), 2u);
  for (const auto& p : points) {
    EXPECT_DOUBLE_EQ(family_options<SphOptions>(p.choice).alpha, 0.5);
    EXPECT_EQ(family_options<SphOptions>(p.choice).alpha_switch, ViscositySwitch::morris_monaghan);
  }
  EXPECT_NE(points[0].id, expand(load_case(file, {"sph.beta=1.0"}))[0].id);
  EXPECT_EQ(
      load_error(file, {"sph.alpha_switch=\"cullen\""}).rfind("--set: key 'sph.alpha_switch': ", 0),
      0u);
  EXPECT_EQ(load_error(file, {"sph.alpha_min=0.7"}).rfind("--set: key 'sph.alpha_min': ", 0), 0u);
  EXPECT_EQ(load_error(file, {"sph.alpha_decay=0.0"}).rfind("--set: key 'sph.alpha_decay': ", 0),
            0u);
}

TEST(CaseFile, FamilyPrefixFindsEveryMember) {
  const auto family = find_cases("extremes");
  EXPECT_GE(family.size(), 6u);
  for (const auto& f : family) EXPECT_TRUE(f.stem().string().starts_with("extremes-")) << f;
  EXPECT_EQ(find_cases("sod").size(), 1u);  // sod.toml itself, not sod-2d
  EXPECT_THROW(find_cases("no-such-family"), Error);
}

TEST(CaseFile, ShippedCasesAllLoad) {
  const auto files = list_cases();
  EXPECT_GE(files.size(), 5u);
  for (const auto& f : files) EXPECT_NO_THROW(load_case(f)) << f;
  EXPECT_EQ(find_case("sod").filename(), "sod.toml");
  EXPECT_THROW(find_case("no-such-case"), Error);
}

}  // namespace
}  // namespace hydro::verification
