// Writes the seed corpus of the snapshot fuzz target into the folder given as argument: small
// valid snapshots of each kind the reader takes (1D particles with every field, a 2D grid with
// its Grid group, 3D particles with the required fields only, no particles), written by
// io::write_snapshot, and a SWIFT-style IC file (singular dataset names, scalar BoxSize, no
// Dimension, masses in Header/MassTable) written through the HDF5 C API.
#include <hdf5.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "solver/io/snapshot.hpp"
#include "solver/snapshot.hpp"

namespace {

hydro::Snapshot particles(int dim, std::size_t n, bool every_field) {
  hydro::Snapshot s;
  s.dimension = dim;
  s.time = 0.125;
  s.box = {1, dim > 1 ? 0.5 : 1, 1};
  for (std::size_t i = 0; i < n; ++i) {
    const double x = (static_cast<double>(i) + 0.5) / static_cast<double>(n);
    s.coordinates.push_back({x, dim > 1 ? 0.25 : 0, dim > 2 ? 0.5 : 0});
    s.velocities.push_back({0.1 * x, 0, 0});
    s.masses.push_back(1.0 / static_cast<double>(n));
    if (every_field) {
      s.densities.push_back(1 + x);
      s.internal_energies.push_back(2.5 / (1 + x));
      s.pressures.push_back(1);
      s.smoothing_lengths.push_back(0.2);
      s.ids.push_back(static_cast<long long>(i));
    }
  }
  return s;
}

/// Writes `values` (rows x columns doubles, or long longs) as dataset `name` of `group`.
template <class T>
void dataset(hid_t group, const char* name, hid_t type, const std::vector<T>& values,
             hsize_t columns) {
  const hsize_t dims[2] = {values.size() / columns, columns};
  const hid_t space = H5Screate_simple(columns == 1 ? 1 : 2, dims, nullptr);
  const hid_t set = H5Dcreate2(group, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
  H5Dclose(set);
  H5Sclose(space);
}

template <class T>
void attribute(hid_t obj, const char* name, hid_t type, const std::vector<T>& values) {
  const hsize_t n = values.size();
  const hid_t space = n == 1 ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &n, nullptr);
  const hid_t attr = H5Acreate2(obj, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(attr, type, values.data());
  H5Aclose(attr);
  H5Sclose(space);
}

/// A SWIFT-style 3D IC file of four particles.
void swift_ic(const std::filesystem::path& path) {
  const hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  const hid_t header = H5Gcreate2(f, "Header", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  attribute(header, "BoxSize", H5T_NATIVE_DOUBLE, std::vector<double>{1.0});
  attribute(header, "NumPart_Total", H5T_NATIVE_UINT, std::vector<unsigned>{4, 0, 0, 0, 0, 0});
  attribute(header, "NumPart_Total_HighWord", H5T_NATIVE_UINT,
            std::vector<unsigned>{0, 0, 0, 0, 0, 0});
  attribute(header, "MassTable", H5T_NATIVE_DOUBLE, std::vector<double>{0.25, 0, 0, 0, 0, 0});
  H5Gclose(header);
  const hid_t part = H5Gcreate2(f, "PartType0", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  dataset(
      part, "Coordinates", H5T_NATIVE_DOUBLE,
      std::vector<double>{0.25, 0.25, 0.25, 0.75, 0.25, 0.25, 0.25, 0.75, 0.75, 0.75, 0.75, 0.75},
      3);
  dataset(part, "Velocities", H5T_NATIVE_DOUBLE, std::vector<double>(12, 0.0), 3);
  dataset(part, "Density", H5T_NATIVE_DOUBLE, std::vector<double>(4, 1.0), 1);
  dataset(part, "InternalEnergy", H5T_NATIVE_DOUBLE, std::vector<double>(4, 1.5), 1);
  dataset(part, "SmoothingLength", H5T_NATIVE_DOUBLE, std::vector<double>(4, 0.6), 1);
  dataset(part, "ParticleIDs", H5T_NATIVE_LLONG, std::vector<long long>{1, 2, 3, 4}, 1);
  H5Gclose(part);
  H5Fclose(f);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s FOLDER\n", argv[0]);
    return 2;
  }
  const std::filesystem::path out = argv[1];
  std::filesystem::create_directories(out);
  hydro::io::write_snapshot(particles(1, 8, true), out / "particles-1d.hdf5");
  hydro::Snapshot grid = particles(2, 16, true);
  for (std::size_t i = 0; i < grid.size(); ++i)
    grid.coordinates[i] = {(static_cast<double>(i % 4) + 0.5) / 4,
                           (static_cast<double>(i / 4) + 0.5) / 8, 0};
  grid.grid_shape = {4, 4, 1};
  hydro::io::write_snapshot(grid, out / "grid-2d.hdf5");
  hydro::io::write_snapshot(particles(3, 5, false), out / "particles-3d-required.hdf5");
  hydro::io::write_snapshot(particles(2, 0, true), out / "empty.hdf5");
  swift_ic(out / "swift-ic.hdf5");
  return 0;
}
