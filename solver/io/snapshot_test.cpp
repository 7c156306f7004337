#include "solver/io/snapshot.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>

#include <cstdlib>
#include <fstream>
#include <random>
#include <string>

#include "solver/error.hpp"

namespace hydro::io {
namespace {

std::filesystem::path temp_file(const std::string& name) {
  const auto dir = std::filesystem::path(testing::TempDir()) / "hydro_snapshot_test";
  std::filesystem::create_directories(dir);
  return dir / name;
}

/// A snapshot with random values in every field (bit patterns that a lossy path would change).
Snapshot random_snapshot(std::size_t n, int dimension) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-1, 1), positive(0.01, 1);
  Snapshot s;
  s.dimension = dimension;
  s.time = positive(rng);
  s.box = {1.5, 2.0 / 3.0, 0.1};
  for (std::size_t i = 0; i < n; ++i) {
    s.coordinates.push_back(
        {s.box[0] * positive(rng), s.box[1] * positive(rng), s.box[2] * positive(rng)});
    s.velocities.push_back({u(rng), u(rng), u(rng)});
    s.masses.push_back(positive(rng));
    s.densities.push_back(positive(rng));
    s.internal_energies.push_back(positive(rng));
    s.pressures.push_back(positive(rng));
    s.smoothing_lengths.push_back(positive(rng));
    s.ids.push_back(static_cast<long long>(rng() >> 1));
  }
  return s;
}

void expect_equal(const Snapshot& a, const Snapshot& b) {
  EXPECT_EQ(a.dimension, b.dimension);
  EXPECT_EQ(a.time, b.time);
  EXPECT_EQ(a.box, b.box);
  EXPECT_EQ(a.coordinates, b.coordinates);
  EXPECT_EQ(a.velocities, b.velocities);
  EXPECT_EQ(a.masses, b.masses);
  EXPECT_EQ(a.densities, b.densities);
  EXPECT_EQ(a.internal_energies, b.internal_energies);
  EXPECT_EQ(a.pressures, b.pressures);
  EXPECT_EQ(a.smoothing_lengths, b.smoothing_lengths);
  EXPECT_EQ(a.ids, b.ids);
  EXPECT_EQ(a.grid_shape, b.grid_shape);
}

TEST(Snapshot, RoundTripIsBitExact) {
  const auto path = temp_file("round_trip.hdf5");
  Snapshot s = random_snapshot(1000, 2);
  write_snapshot(s, path);
  EXPECT_FALSE(std::filesystem::exists(path.string() + ".tmp"));
  expect_equal(s, read_snapshot(path));
}

TEST(Snapshot, GridShapeAndEmptySnapshotRoundTrip) {
  const auto path = temp_file("grid.hdf5");
  Snapshot s = random_snapshot(12, 2);
  s.grid_shape = {4, 3, 1};
  write_snapshot(s, path);
  expect_equal(s, read_snapshot(path));
  Snapshot empty;
  write_snapshot(empty, path);
  expect_equal(empty, read_snapshot(path));
}

TEST(Snapshot, FieldOfWrongLengthIsAnError) {
  Snapshot s = random_snapshot(10, 1);
  s.pressures.pop_back();
  EXPECT_THROW(write_snapshot(s, temp_file("bad.hdf5")), Error);
}

TEST(Snapshot, TruncatedOrGarbageFileIsAnErrorNamingTheFile) {
  const auto good = temp_file("full.hdf5");
  write_snapshot(random_snapshot(5000, 3), good);
  const auto size = std::filesystem::file_size(good);
  const auto truncated = temp_file("truncated.hdf5");
  std::filesystem::copy_file(good, truncated, std::filesystem::copy_options::overwrite_existing);
  std::filesystem::resize_file(truncated, size / 2);
  const auto garbage = temp_file("garbage.hdf5");
  std::ofstream(garbage) << "this is not an HDF5 file\n";
  for (const auto& path : {truncated, garbage, temp_file("does_not_exist.hdf5")}) {
    try {
      read_snapshot(path);
      ADD_FAILURE() << "no error for " << path;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
    }
  }
}

/// Writes a SWIFT-style IC file with the singular dataset names of SWIFT's examples and
/// without Densities/Pressures; `drop` leaves out one dataset, `short_ids` gives IDs one row
/// too few.
void write_swift_ic(const std::filesystem::path& path, std::size_t n, const std::string& drop,
                    bool short_ids) {
  hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  hid_t header = H5Gcreate2(f, "Header", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  auto attr = [&](const char* name, hid_t type, const void* data, hsize_t count) {
    hid_t space = H5Screate_simple(1, &count, nullptr);
    hid_t a = H5Acreate2(header, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a, type, data);
    H5Aclose(a);
    H5Sclose(space);
  };
  const double box = 100.0;  // scalar BoxSize, as in several SWIFT examples
  const int counts[6] = {static_cast<int>(n), 0, 0, 0, 0, 0};
  attr("BoxSize", H5T_NATIVE_DOUBLE, &box, 1);
  attr("NumPart_Total", H5T_NATIVE_INT, counts, 6);
  H5Gclose(header);
  hid_t part = H5Gcreate2(f, "PartType0", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  std::vector<double> values(3 * n);
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = 0.5 + static_cast<double>(i);
  std::vector<long long> ids(n);
  for (std::size_t i = 0; i < n; ++i) ids[i] = static_cast<long long>(100 + i);
  auto set = [&](const char* name, hid_t type, const void* data, hsize_t rows, hsize_t cols) {
    if (drop == name) return;
    const hsize_t dims[2] = {rows, cols};
    hid_t space = H5Screate_simple(cols == 1 ? 1 : 2, dims, nullptr);
    hid_t d = H5Dcreate2(part, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data);
    H5Dclose(d);
    H5Sclose(space);
  };
  set("Coordinates", H5T_NATIVE_DOUBLE, values.data(), n, 3);
  set("Velocities", H5T_NATIVE_DOUBLE, values.data(), n, 3);
  set("Masses", H5T_NATIVE_DOUBLE, values.data(), n, 1);
  set("SmoothingLength", H5T_NATIVE_DOUBLE, values.data(), n, 1);
  set("InternalEnergy", H5T_NATIVE_DOUBLE, values.data(), n, 1);
  set("ParticleIDs", H5T_NATIVE_LLONG, ids.data(), short_ids ? n - 1 : n, 1);
  H5Gclose(part);
  H5Fclose(f);
}

TEST(Snapshot, ReadsSwiftStyleInitialConditions) {
  const auto path = temp_file("swift_ic.hdf5");
  write_swift_ic(path, 7, "", false);
  const Snapshot s = read_snapshot(path);
  EXPECT_EQ(s.dimension, 3);
  EXPECT_EQ(s.box, (std::array<double, 3>{100.0, 100.0, 100.0}));
  ASSERT_EQ(s.size(), 7u);
  EXPECT_EQ(s.coordinates[1], (std::array<double, 3>{3.5, 4.5, 5.5}));
  EXPECT_EQ(s.masses[2], 2.5);
  EXPECT_EQ(s.smoothing_lengths[3], 3.5);
  EXPECT_EQ(s.internal_energies[4], 4.5);
  EXPECT_EQ(s.ids[6], 106);
  EXPECT_TRUE(s.densities.empty());  // not derivable without a density sum
  EXPECT_TRUE(s.pressures.empty());  // not derivable without the density and gamma
}

TEST(Snapshot, MissingOrInconsistentDatasetIsAnErrorNamingIt) {
  const auto path = temp_file("swift_bad.hdf5");
  auto message = [&]() -> std::string {
    try {
      read_snapshot(path);
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  };
  write_swift_ic(path, 7, "Velocities", false);
  EXPECT_NE(message().find("PartType0/Velocities"), std::string::npos) << message();
  write_swift_ic(path, 7, "", true);
  const std::string m = message();
  EXPECT_NE(m.find("PartType0/ParticleIDs"), std::string::npos) << m;
  EXPECT_NE(m.find(path.string()), std::string::npos) << m;
}

/// How replace_dataset stores its values: doubles, 8-byte strings, or floats padded to 64 bytes
/// (a legal HDF5 type no reader should convert).
enum class Stored { doubles, strings, wide_floats };

/// Rewrites dataset PartType0/`name` of `path` with extent `dims` as `values` stored as
/// `stored`; no `dims` deletes it, no `values` declares the extent without storing anything.
void replace_dataset(const std::filesystem::path& path, const char* name,
                     const std::vector<hsize_t>& dims, const std::vector<double>& values,
                     Stored stored = Stored::doubles) {
  hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  hid_t part = H5Gopen2(f, "PartType0", H5P_DEFAULT);
  if (H5Lexists(part, name, H5P_DEFAULT) > 0) H5Ldelete(part, name, H5P_DEFAULT);
  if (!dims.empty()) {
    hid_t space = H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr);
    hid_t type = H5Tcopy(stored == Stored::strings ? H5T_C_S1 : H5T_NATIVE_DOUBLE);
    if (stored != Stored::doubles) H5Tset_size(type, stored == Stored::strings ? 8 : 64);
    hid_t d = H5Dcreate2(part, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    if (!values.empty()) {
      hsize_t count = 1;
      for (hsize_t e : dims) count *= e;
      ASSERT_EQ(values.size(), count) << name;
      H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
    }
    H5Dclose(d);
    H5Tclose(type);
    H5Sclose(space);
  }
  H5Gclose(part);
  H5Fclose(f);
}

// The damaged files that once crashed verify or passed silently: each is an Error
// "FILE: dataset 'PartType0/X': ..." naming the first problem.
TEST(Snapshot, DamagedDatasetsAreErrorsNamingThem) {
  const auto path = temp_file("damaged.hdf5");
  const std::size_t n = 4;
  const Snapshot good = random_snapshot(n, 2);
  auto message = [&](auto&& damage, Needs needs = Needs::particles) -> std::string {
    write_snapshot(good, path);
    damage();
    try {
      read_snapshot(path, needs);
    } catch (const Error& e) {
      return e.what();
    }
    return "(no error)";
  };
  auto column = [&](double bad_value, std::size_t row) {
    std::vector<double> v(n, 0.5);
    v[row] = bad_value;
    return v;
  };
  auto coordinates = [&](double x) {
    std::vector<double> v;
    for (const auto& c : good.coordinates) v.insert(v.end(), c.begin(), c.end());
    v[3 * 2 + 1] = x;  // row 2, y
    return v;
  };
  const std::string file = path.string() + ": dataset 'PartType0/";
  EXPECT_EQ(message([&] { replace_dataset(path, "Densities", {}, {}); }, Needs::state),
            file + "Densities': missing");
  EXPECT_EQ(message([&] { replace_dataset(path, "Densities", {}, {}); }), "(no error)");
  EXPECT_EQ(message([&] {
              replace_dataset(path, "Coordinates", {n, 3}, coordinates(NAN));
            }),
            file + "Coordinates': row 2 is not finite");
  EXPECT_EQ(message([&] {
              replace_dataset(path, "Coordinates", {n, 3}, coordinates(0.7));
            }),
            file +
                "Coordinates': row 2 lies outside the box (coordinate 1 = 0.700000, box "
                "0.666667)");
  EXPECT_EQ(message([&] { replace_dataset(path, "Masses", {n}, column(-0.5, 3)); }),
            file + "Masses': row 3 is -0.500000, must be > 0");
  EXPECT_EQ(message([&] { replace_dataset(path, "Densities", {n}, column(INFINITY, 1)); }),
            file + "Densities': row 1 is inf, must be finite");
  EXPECT_EQ(message([&] { replace_dataset(path, "Pressures", {n}, column(-1e-3, 0)); }),
            file + "Pressures': row 0 is -0.001000, must be >= 0");
  EXPECT_EQ(message([&] { replace_dataset(path, "SmoothingLengths", {n}, column(0, 0)); }),
            file + "SmoothingLengths': row 0 is 0.000000, must be > 0");
  EXPECT_EQ(message([&] { replace_dataset(path, "Masses", {n}, {}, Stored::strings); }),
            file + "Masses': not numbers");
  EXPECT_EQ(message([&] { replace_dataset(path, "Masses", {n}, {}, Stored::wide_floats); }),
            file + "Masses': a stored number type of 64 bytes and 64 bits (at most 16 bytes)");
  EXPECT_EQ(message([&] {
              replace_dataset(path, "Masses", {n, 1, 1}, {});
            }),
            file + "Masses': rank 3");
  EXPECT_EQ(message([&] { replace_dataset(path, "Masses", {n + 1}, std::vector(n + 1, 0.5)); }),
            file + "Masses': shape 5 x 1, expected 4 x 1");
  // Declared but never written: HDF5 would return fill values for a billion rows.
  EXPECT_EQ(message([&] {
              replace_dataset(path, "Coordinates", {1'000'000'000, 3}, {});
              hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
              for (const char* a : {"NumPart_Total", "NumPart_Total_HighWord"})
                H5Adelete_by_name(f, "Header", a, H5P_DEFAULT);
              H5Fclose(f);
            }),
            file + "Coordinates': its storage holds fewer values than its shape");
  // A grid of 2^24 cells per axis in 3D: 2^72 cells overflowed the count (found by fuzzing).
  Snapshot grid = random_snapshot(n, 3);
  grid.grid_shape = {1 << 24, 1 << 24, 1 << 24};
  write_snapshot(grid, path);
  try {
    read_snapshot(path);
    ADD_FAILURE() << "no error for a grid of 2^72 cells";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), path.string() +
                                         ": attribute 'Grid/Shape': more cells than the 4 rows "
                                         "of Coordinates");
  }
}

// Damaged files found by fuzzing on which our reader failed (in process, HDF5 survives them):
// a grid shape whose cell count overflowed 64 bits (UBSan), and a dataset whose storage claim
// of 19 GB let a 19 TB read through (an allocation failure). Each is an Error naming it.
TEST(Snapshot, FilesThatBrokeOurReaderAreErrorsNamingThem) {
  const auto folder =
      std::filesystem::path(HYDRO_SOURCE_DIR) / "verification/fuzz/regressions/snapshot_in_process";
  for (const auto& [file, what] :
       {std::pair{"grid-shape-cells-overflow", ": attribute 'Grid/Shape': more cells than the "},
        {"dataset-storage-claim-19gb",
         ": dataset 'PartType0/Coordinates': its storage holds fewer values than its shape"}}) {
    const auto path = folder / file;
    try {
      read_snapshot_in_this_process(path);
      ADD_FAILURE() << "no error for " << path;
    } catch (const Error& e) {
      EXPECT_EQ(std::string(e.what()).find(path.string() + what), 0u) << e.what();
    }
  }
}

// Damaged files found by fuzzing on which HDF5 1.10 itself reads or writes out of bounds
// (SIGSEGV or heap overflow inside the library): each ends as an Error naming the file, and
// this process lives on. (A release build crashes on four of the five when read in process.)
TEST(Snapshot, FilesThatCrashTheHdf5LibraryAreErrorsNamingThem) {
  const auto folder =
      std::filesystem::path(HYDRO_SOURCE_DIR) / "verification/fuzz/regressions/snapshot";
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    const std::string name = entry.path().filename().string();
    if (!name.starts_with("hdf5-segv-") && !name.starts_with("hdf5-heap-overflow-")) continue;
    ++files;
    try {
      read_snapshot(entry.path());
      ADD_FAILURE() << name << ": read without an error";
    } catch (const Error& e) {
      EXPECT_TRUE(std::string(e.what()).starts_with(entry.path().string() + ": ")) << e.what();
    }
  }
  EXPECT_EQ(files, 5);
  // The good file after them reads as ever (no state of the library was damaged here).
  const auto path = temp_file("after_crashes.hdf5");
  const Snapshot s = random_snapshot(9, 1);
  write_snapshot(s, path);
  expect_equal(s, read_snapshot(path));
}

TEST(Snapshot, H5pyReadsTheLayout) {
  // python3-h5py is a declared dependency (ci/bootstrap installs it), so its absence fails.
  const std::string python = "/usr/bin/python3";
  ASSERT_EQ(std::system((python + " -c 'import h5py' 2>/dev/null").c_str()), 0)
      << "h5py does not import in " << python << ": install python3-h5py (ci/bootstrap)";
  const auto path = temp_file("for_h5py.hdf5");
  Snapshot s = random_snapshot(17, 3);
  write_snapshot(s, path);
  const auto script = temp_file("check.py");
  std::ofstream(script) << R"(import sys, h5py
f = h5py.File(sys.argv[1], "r")
h = f["Header"].attrs
assert list(h["BoxSize"]) == [1.5, 2.0 / 3.0, 0.1], h["BoxSize"]
assert int(h["Dimension"]) == 3
assert list(h["NumPart_ThisFile"]) == [17, 0, 0, 0, 0, 0]
assert list(h["NumPart_Total"]) == [17, 0, 0, 0, 0, 0]
p = f["PartType0"]
assert p["Coordinates"].shape == (17, 3) and p["Velocities"].shape == (17, 3)
for name in ["Masses", "Densities", "InternalEnergies", "Pressures", "SmoothingLengths",
             "ParticleIDs"]:
    assert p[name].shape == (17,), name
assert float(p["Masses"][3]) == float.fromhex(sys.argv[2])
assert "Grid" not in f
)";
  char hex[64];
  std::snprintf(hex, sizeof hex, "%a", s.masses[3]);
  const std::string command = python + " " + script.string() + " " + path.string() + " " + hex;
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
}

// yt (python3-yt, ci/bootstrap) opens our snapshots with its SWIFT frontend: the dataset
// type, dimension, time, box, particle count and every density as written. 3D only: yt 4.1's
// SWIFT frontend sizes its periodicity by Header/Dimension and then fails to index a 1D or 2D
// file (IndexError in ParticleBitmap), SWIFT's own included (docs/external-codes.md).
TEST(Snapshot, YtOpensItWithItsSwiftFrontendAndOurDensities) {
  const std::string python = "/usr/bin/python3";
  ASSERT_EQ(std::system((python + " -c 'import yt' 2>/dev/null").c_str()), 0)
      << "yt does not import in " << python << ": install python3-yt (ci/bootstrap)";
  const auto path = temp_file("for_yt.hdf5");
  const Snapshot s = random_snapshot(50, 3);
  write_snapshot(s, path);
  const auto values = temp_file("densities.txt");
  {
    std::ofstream out(values);
    out.precision(17);
    for (double rho : s.densities) out << rho << '\n';
    out << s.time << '\n' << s.box[0] << ' ' << s.box[1] << ' ' << s.box[2] << '\n';
  }
  const auto script = temp_file("check_yt.py");
  std::ofstream(script) << R"(import sys, numpy as np, yt
yt.set_log_level(50)
ds = yt.load(sys.argv[1])
v = np.loadtxt(sys.argv[2], max_rows=50)
with open(sys.argv[2]) as f:
    rest = f.read().split()[50:]
assert type(ds).__name__ == "SwiftDataset", type(ds)
assert ds.dimensionality == 3
assert float(ds.current_time.v) == float(rest[0])
assert list(ds.domain_right_edge.v) == [float(x) for x in rest[1:4]]
rho = ds.all_data()["PartType0", "Density"].v
assert len(rho) == 50
assert np.array_equal(np.sort(rho), np.sort(v)), (rho, v)
)";
  const std::string command =
      python + " " + script.string() + " " + path.string() + " " + values.string();
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
}

}  // namespace
}  // namespace hydro::io
