// HDF5 snapshots through the HDF5 C API (serial library). Layout: DESIGN.md, "HDF5 snapshots".
#include "solver/io/snapshot.hpp"

#include <hdf5.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <mutex>
#include <new>
#include <optional>
#include <string>
#include <system_error>
#include <type_traits>
#include <utility>
#include <vector>

#include "solver/child_process.hpp"
#include "solver/error.hpp"
#include "solver/io/atomic_file.hpp"

namespace hydro::io {
namespace {

/// The serial HDF5 library is not thread safe; the harness may write snapshots of several
/// runs at once, so every HDF5 call of this file is serialised by this lock.
std::mutex& hdf5_lock() {
  static std::mutex m;
  return m;
}

/// Owns one HDF5 identifier and closes it with the matching H5?close.
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() {
    if (id_ >= 0) closer_(id_);
  }
  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }

 private:
  hid_t id_;
  Closer closer_;
};

/// Error message prefix naming the file.
std::string where(const std::filesystem::path& path) {
  return path.string();
}

void check(herr_t status, const std::filesystem::path& path, const std::string& what) {
  if (status < 0) throw Error(where(path) + ": cannot write " + what);
}

void write_attribute(hid_t group, const char* name, hid_t type, const void* data, hsize_t count,
                     const std::filesystem::path& path) {
  Handle space(count == 1 ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &count, nullptr), H5Sclose);
  Handle attr(H5Acreate2(group, name, type, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (!attr.valid()) throw Error(where(path) + ": cannot create attribute " + name);
  check(H5Awrite(attr.get(), type, data), path, std::string("attribute ") + name);
}

/// A fixed-length string attribute (what h5py reads back as bytes, as SWIFT writes them).
void write_text_attribute(hid_t group, const char* name, const std::string& text,
                          const std::filesystem::path& path) {
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type.get(), std::max<std::size_t>(text.size(), 1));
  write_attribute(group, name, type.get(), text.c_str(), 1, path);
}

/// The groups SWIFT's snapshots carry besides Header and PartType0, with what yt's SWIFT
/// frontend reads from them: code units of 1 cgs unit each, no periodic wrap, no cosmology.
void write_swift_metadata(hid_t file, const std::filesystem::path& path) {
  auto group = [&](const char* name) {
    return Handle(H5Gcreate2(file, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
  };
  const double one = 1;
  const int zero = 0;
  {
    const Handle units = group("Units");
    for (const char* u :
         {"Unit length in cgs (U_L)", "Unit mass in cgs (U_M)", "Unit time in cgs (U_t)",
          "Unit current in cgs (U_I)", "Unit temperature in cgs (U_T)"})
      write_attribute(units.get(), u, H5T_NATIVE_DOUBLE, &one, 1, path);
  }
  write_attribute(group("RuntimePars").get(), "PeriodicBoundariesOn", H5T_NATIVE_INT, &zero, 1,
                  path);
  write_attribute(group("Policy").get(), "cosmological integration", H5T_NATIVE_INT, &zero, 1,
                  path);
  write_attribute(group("Cosmology").get(), "Cosmological run", H5T_NATIVE_INT, &zero, 1, path);
  write_text_attribute(group("Code").get(), "Code", "hydro-verify", path);
  for (const char* empty : {"Parameters", "HydroScheme", "SubgridScheme"}) group(empty);
}

/// Writes `rows` x `columns` values of `type` as dataset `name` of `group`.
void write_dataset(hid_t group, const char* name, hid_t type, const void* data, hsize_t rows,
                   hsize_t columns, const std::filesystem::path& path) {
  const hsize_t dims[2] = {rows, columns};
  Handle space(H5Screate_simple(columns == 1 ? 1 : 2, dims, nullptr), H5Sclose);
  Handle set(H5Dcreate2(group, name, type, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
             H5Dclose);
  if (!set.valid()) throw Error(where(path) + ": cannot create dataset PartType0/" + name);
  if (rows > 0) check(H5Dwrite(set.get(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), path, name);
}

/// A per-particle field is either absent (empty) or holds one value per particle.
template <class T>
void write_field(hid_t group, const char* name, hid_t type, const std::vector<T>& values,
                 std::size_t n, hsize_t columns, const std::filesystem::path& path) {
  if (values.empty() && n > 0) return;
  if (values.size() != n)
    throw Error(where(path) + ": field " + name + " has " + std::to_string(values.size()) +
                " entries for " + std::to_string(n) + " particles");
  write_dataset(group, name, type, values.data(), n, columns, path);
}

void write_contents(const Snapshot& s, hid_t file, const std::filesystem::path& path) {
  const std::size_t n = s.size();
  {
    Handle header(H5Gcreate2(file, "Header", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
    // GADGET convention: six particle types, gas is type 0.
    const unsigned long long counts[6] = {n, 0, 0, 0, 0, 0};
    const unsigned int counts32[6] = {static_cast<unsigned int>(n & 0xffffffffULL), 0, 0, 0, 0, 0};
    const unsigned int high[6] = {static_cast<unsigned int>(n >> 32), 0, 0, 0, 0, 0};
    const double mass_table[6] = {0, 0, 0, 0, 0, 0};
    const int one = 1, zero = 0;
    const hid_t h = header.get();
    write_attribute(h, "BoxSize", H5T_NATIVE_DOUBLE, s.box.data(), 3, path);
    write_attribute(h, "Time", H5T_NATIVE_DOUBLE, &s.time, 1, path);
    write_attribute(h, "Dimension", H5T_NATIVE_INT, &s.dimension, 1, path);
    write_attribute(h, "NumPart_ThisFile", H5T_NATIVE_ULLONG, counts, 6, path);
    write_attribute(h, "NumPart_Total", H5T_NATIVE_UINT, counts32, 6, path);
    write_attribute(h, "NumPart_Total_HighWord", H5T_NATIVE_UINT, high, 6, path);
    write_attribute(h, "MassTable", H5T_NATIVE_DOUBLE, mass_table, 6, path);
    write_attribute(h, "NumFilesPerSnapshot", H5T_NATIVE_INT, &one, 1, path);
    write_attribute(h, "Flag_Entropy_ICs", H5T_NATIVE_INT, &zero, 1, path);
    // The layout's name, which yt reads to choose its SWIFT frontend (group Code names us).
    write_text_attribute(h, "Code", "SWIFT", path);
  }
  write_swift_metadata(file, path);
  {
    Handle part(H5Gcreate2(file, "PartType0", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
    const hid_t g = part.get();
    if (s.velocities.size() != n)
      throw Error(where(path) + ": field Velocities has " + std::to_string(s.velocities.size()) +
                  " entries for " + std::to_string(n) + " particles");
    write_dataset(g, "Coordinates", H5T_NATIVE_DOUBLE, s.coordinates.data(), n, 3, path);
    write_dataset(g, "Velocities", H5T_NATIVE_DOUBLE, s.velocities.data(), n, 3, path);
    write_field(g, "Masses", H5T_NATIVE_DOUBLE, s.masses, n, 1, path);
    write_field(g, "Densities", H5T_NATIVE_DOUBLE, s.densities, n, 1, path);
    write_field(g, "InternalEnergies", H5T_NATIVE_DOUBLE, s.internal_energies, n, 1, path);
    write_field(g, "Pressures", H5T_NATIVE_DOUBLE, s.pressures, n, 1, path);
    write_field(g, "SmoothingLengths", H5T_NATIVE_DOUBLE, s.smoothing_lengths, n, 1, path);
    write_field(g, "ParticleIDs", H5T_NATIVE_LLONG, s.ids, n, 1, path);
    // SWIFT's older singular names, which yt 4.1's SWIFT frontend reads: links, no copies.
    for (const auto& [plural, singular] : {std::pair{"Densities", "Density"},
                                           {"SmoothingLengths", "SmoothingLength"},
                                           {"InternalEnergies", "InternalEnergy"}})
      if (H5Lexists(g, plural, H5P_DEFAULT) > 0 &&
          H5Lcreate_soft(plural, g, singular, H5P_DEFAULT, H5P_DEFAULT) < 0)
        throw Error(where(path) + ": cannot link PartType0/" + singular);
  }
  if (s.grid_shape != std::array<int, 3>{0, 0, 0}) {
    Handle grid(H5Gcreate2(file, "Grid", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
    write_attribute(grid.get(), "Shape", H5T_NATIVE_INT, s.grid_shape.data(), 3, path);
  }
}

/// The bytes of the HDF5 file of `s`, built in memory (HDF5's core driver): HDF5 itself never
/// touches the disk, so a full disk cannot leave its library with a half-closed file.
std::string file_image(const Snapshot& s, const std::filesystem::path& path) {
  Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  if (H5Pset_fapl_core(fapl.get(), 1 << 20, false) < 0)
    throw Error(where(path) + ": cannot set up HDF5's in-memory driver");
  Handle f(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get()), H5Fclose);
  if (!f.valid()) throw Error(where(path) + ": cannot create the HDF5 file in memory");
  write_contents(s, f.get(), path);
  if (H5Fflush(f.get(), H5F_SCOPE_GLOBAL) < 0) throw Error(where(path) + ": cannot flush");
  const ssize_t size = H5Fget_file_image(f.get(), nullptr, 0);
  std::string image(size > 0 ? static_cast<std::size_t>(size) : 0, '\0');
  if (size <= 0 || H5Fget_file_image(f.get(), image.data(), image.size()) != size)
    throw Error(where(path) + ": cannot take the HDF5 file image");
  return image;
}

[[noreturn]] void dataset_error(const std::filesystem::path& path, const std::string& name,
                                const std::string& what) {
  throw Error(where(path) + ": dataset 'PartType0/" + name + "': " + what);
}

[[noreturn]] void attribute_error(const std::filesystem::path& path, const std::string& name,
                                  const std::string& what) {
  throw Error(where(path) + ": attribute '" + name + "': " + what);
}

/// Why a stored type does not convert to a number, or nullopt when it does: an integer or
/// floating-point type of at most 16 bytes (a damaged type can claim any size, and HDF5
/// allocates its conversion buffer by that size: gigabytes for a small file).
std::optional<std::string> not_a_number_type(hid_t type_of_object) {
  Handle type(type_of_object, H5Tclose);
  const H5T_class_t c = H5Tget_class(type.get());
  if (c != H5T_INTEGER && c != H5T_FLOAT) return "not numbers";
  const std::size_t bytes = H5Tget_size(type.get()), bits = H5Tget_precision(type.get());
  if (bytes < 1 || bytes > 16 || bits < 1 || bits > 8 * bytes)
    return "a stored number type of " + std::to_string(bytes) + " bytes and " +
           std::to_string(bits) + " bits (at most 16 bytes)";
  return std::nullopt;
}

/// Reads attribute `name` of `obj` (in group `group`) as `count` values of `type`; nullopt
/// when absent. A scalar attribute where `count` values are expected is broadcast (SWIFT ICs
/// may give BoxSize as one number for a cube).
template <class T>
std::optional<std::vector<T>> read_attribute(hid_t obj, const char* group, const char* name,
                                             hid_t type, std::size_t count,
                                             const std::filesystem::path& path) {
  const std::string full = std::string(group) + "/" + name;
  if (H5Aexists(obj, name) <= 0) return std::nullopt;
  Handle attr(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose);
  if (!attr.valid()) attribute_error(path, full, "cannot open");
  if (const auto why = not_a_number_type(H5Aget_type(attr.get())))
    attribute_error(path, full, *why == "not numbers" ? "not a number" : *why);
  Handle space(H5Aget_space(attr.get()), H5Sclose);
  const hssize_t stored = H5Sget_simple_extent_npoints(space.get());
  if (stored != 1 && stored != static_cast<hssize_t>(count))
    attribute_error(path, full,
                    std::to_string(stored) + " values, expected " + std::to_string(count));
  std::vector<T> values(static_cast<std::size_t>(stored));
  if (H5Aread(attr.get(), type, values.data()) < 0) attribute_error(path, full, "cannot read");
  values.resize(count, values.front());
  if constexpr (std::is_floating_point_v<T>)
    for (T x : values)
      if (!std::isfinite(x)) attribute_error(path, full, "not finite");
  return values;
}

/// The extent (rows, columns) of an open dataset of rank 1 or 2 (a rank-1 one has 1 column).
std::array<hsize_t, 2> extent(hid_t set, const std::filesystem::path& path, const char* name) {
  Handle space(H5Dget_space(set), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank < 1 || rank > 2) dataset_error(path, name, "rank " + std::to_string(rank));
  std::array<hsize_t, 2> dims{0, 1};
  if (H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr) < 0)
    dataset_error(path, name, "no extent");
  return dims;
}

/// Deflate, HDF5's usual filter, compresses at most about 1032:1: a dataset that claims more
/// values than its storage can hold is damaged (and is not allocated).
constexpr double max_compression = 1032;

/// Reads the first of `names` that exists in `group` as an n x columns array; nullopt when
/// none exists. A dataset of another type or shape is an Error naming it.
template <class T>
std::optional<std::vector<T>> read_dataset(hid_t group, std::initializer_list<const char*> names,
                                           hid_t type, std::size_t n, std::size_t columns,
                                           const std::filesystem::path& path) {
  for (const char* name : names) {
    // (A soft link to a dataset that is gone, e.g. Density to a deleted Densities: absent.)
    if (H5Lexists(group, name, H5P_DEFAULT) <= 0 ||
        H5Oexists_by_name(group, name, H5P_DEFAULT) <= 0)
      continue;
    Handle set(H5Dopen2(group, name, H5P_DEFAULT), H5Dclose);
    if (!set.valid()) dataset_error(path, name, "cannot open");
    if (const auto why = not_a_number_type(H5Dget_type(set.get()))) dataset_error(path, name, *why);
    const auto dims = extent(set.get(), path, name);
    if (dims[0] != n || dims[1] != columns)
      dataset_error(path, name,
                    "shape " + std::to_string(dims[0]) + " x " + std::to_string(dims[1]) +
                        ", expected " + std::to_string(n) + " x " + std::to_string(columns));
    // The storage size is the file's own claim (a damaged one claimed 19 GB: found by
    // fuzzing), so at most the file's size counts.
    double storage = static_cast<double>(H5Dget_storage_size(set.get()));
    std::error_code no_size;
    const auto file_bytes = std::filesystem::file_size(path, no_size);
    if (!no_size) storage = std::min(storage, static_cast<double>(file_bytes));
    const double bytes = static_cast<double>(n) * static_cast<double>(columns) * sizeof(T);
    if (bytes > max_compression * storage + 4096)
      dataset_error(path, name, "its storage holds fewer values than its shape");
    std::vector<T> values(n * columns);
    if (n > 0 && H5Dread(set.get(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0)
      dataset_error(path, name, "cannot read");
    return values;
  }
  return std::nullopt;
}

/// The number of rows of dataset `name`; an Error if it is missing.
std::size_t dataset_rows(hid_t group, const char* name, const std::filesystem::path& path) {
  if (H5Lexists(group, name, H5P_DEFAULT) <= 0) dataset_error(path, name, "missing");
  Handle set(H5Dopen2(group, name, H5P_DEFAULT), H5Dclose);
  if (!set.valid()) dataset_error(path, name, "cannot open");
  return static_cast<std::size_t>(extent(set.get(), path, name)[0]);
}

std::vector<std::array<double, 3>> to_rows(const std::vector<double>& flat) {
  std::vector<std::array<double, 3>> rows(flat.size() / 3);
  for (std::size_t i = 0; i < rows.size(); ++i)
    rows[i] = {flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]};
  return rows;
}

/// Every value of a per-particle field finite and, when `positive` (else non-negative),
/// above zero; an empty (absent optional) field passes.
void check_field(const std::vector<double>& values, const char* name, bool positive,
                 const std::filesystem::path& path) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double x = values[i];
    if (!std::isfinite(x) || (positive ? !(x > 0) : x < 0))
      dataset_error(path, name,
                    "row " + std::to_string(i) + " is " + std::to_string(x) + ", must be " +
                        (std::isfinite(x) ? (positive ? "> 0" : ">= 0") : "finite"));
  }
}

/// The physical checks of a read snapshot (see read_snapshot).
void check_physical(const Snapshot& s, const std::filesystem::path& path) {
  for (int d = 0; d < s.dimension; ++d)
    if (!(s.box[static_cast<std::size_t>(d)] > 0) && s.size() > 0)
      attribute_error(path, "Header/BoxSize", "must be > 0 in each of the dimensions");
  for (std::size_t i = 0; i < s.size(); ++i)
    for (int d = 0; d < 3; ++d) {
      const auto k = static_cast<std::size_t>(d);
      const double x = s.coordinates[i][k], v = s.velocities[i][k];
      if (!std::isfinite(x))
        dataset_error(path, "Coordinates", "row " + std::to_string(i) + " is not finite");
      if (d < s.dimension && (x < 0 || x > s.box[k]))
        dataset_error(path, "Coordinates",
                      "row " + std::to_string(i) + " lies outside the box (coordinate " +
                          std::to_string(d) + " = " + std::to_string(x) + ", box " +
                          std::to_string(s.box[k]) + ")");
      if (!std::isfinite(v))
        dataset_error(path, "Velocities", "row " + std::to_string(i) + " is not finite");
    }
  check_field(s.masses, "Masses", true, path);
  check_field(s.densities, "Densities", true, path);
  check_field(s.internal_energies, "InternalEnergies", false, path);
  check_field(s.pressures, "Pressures", false, path);
  check_field(s.smoothing_lengths, "SmoothingLengths", true, path);
  if (!(s.time >= 0)) attribute_error(path, "Header/Time", "must be >= 0");
}

Snapshot read_file(const std::filesystem::path& path, Needs needs) {
  if (!std::filesystem::exists(path)) throw Error(where(path) + ": no such file");
  if (H5Fis_hdf5(path.c_str()) <= 0) throw Error(where(path) + ": not an HDF5 file");
  Handle f(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!f.valid()) throw Error(where(path) + ": cannot open (truncated or damaged HDF5 file)");
  if (H5Lexists(f.get(), "Header", H5P_DEFAULT) <= 0)
    throw Error(where(path) + ": missing group 'Header'");
  if (H5Lexists(f.get(), "PartType0", H5P_DEFAULT) <= 0)
    throw Error(where(path) + ": missing group 'PartType0'");
  Snapshot s;
  Handle header(H5Gopen2(f.get(), "Header", H5P_DEFAULT), H5Gclose);
  Handle part(H5Gopen2(f.get(), "PartType0", H5P_DEFAULT), H5Gclose);
  if (!header.valid() || !part.valid())
    throw Error(where(path) + ": 'Header' and 'PartType0' must be groups");
  const hid_t h = header.get();
  const auto box = read_attribute<double>(h, "Header", "BoxSize", H5T_NATIVE_DOUBLE, 3, path);
  if (!box) attribute_error(path, "Header/BoxSize", "missing");
  s.box = {(*box)[0], (*box)[1], (*box)[2]};
  if (const auto t = read_attribute<double>(h, "Header", "Time", H5T_NATIVE_DOUBLE, 1, path))
    s.time = (*t)[0];
  // SWIFT ICs without Dimension are 3D (SWIFT's default build).
  if (const auto d = read_attribute<int>(h, "Header", "Dimension", H5T_NATIVE_INT, 1, path))
    s.dimension = (*d)[0];
  else
    s.dimension = 3;
  if (s.dimension < 1 || s.dimension > 3)
    attribute_error(path, "Header/Dimension", std::to_string(s.dimension) + ", must be 1, 2 or 3");

  const hid_t g = part.get();
  const std::size_t n = dataset_rows(g, "Coordinates", path);
  if (const auto total = read_attribute<unsigned long long>(h, "Header", "NumPart_Total",
                                                            H5T_NATIVE_ULLONG, 6, path)) {
    unsigned long long count = (*total)[0];
    if (const auto hw = read_attribute<unsigned long long>(h, "Header", "NumPart_Total_HighWord",
                                                           H5T_NATIVE_ULLONG, 6, path))
      count += (*hw)[0] << 32;
    if (count != n)
      attribute_error(path, "Header/NumPart_Total",
                      "[0] = " + std::to_string(count) +
                          " but dataset 'PartType0/Coordinates' has " + std::to_string(n) +
                          " rows");
  }
  // GADGET's entropy ICs store A = p / rho^gamma in InternalEnergy (one flag, or one per type).
  if (const auto flag =
          read_attribute<int>(h, "Header", "Flag_Entropy_ICs", H5T_NATIVE_INT, 6, path);
      flag && (*flag)[0] != 0)
    attribute_error(path, "Header/Flag_Entropy_ICs",
                    "entropy ICs are not read (give specific internal energies, flag 0)");
  auto required = [&](std::initializer_list<const char*> names, std::size_t columns) {
    auto v = read_dataset<double>(g, names, H5T_NATIVE_DOUBLE, n, columns, path);
    if (!v) dataset_error(path, *names.begin(), "missing");
    return std::move(*v);
  };
  // Our names first, then the singular names of SWIFT's IC files.
  auto field = [&](std::initializer_list<const char*> names) {
    if (needs == Needs::state) return required(names, 1);
    return read_dataset<double>(g, names, H5T_NATIVE_DOUBLE, n, 1, path)
        .value_or(std::vector<double>{});
  };
  s.coordinates = to_rows(required({"Coordinates"}, 3));
  s.velocities = to_rows(required({"Velocities"}, 3));
  if (auto masses = read_dataset<double>(g, {"Masses"}, H5T_NATIVE_DOUBLE, n, 1, path)) {
    s.masses = std::move(*masses);
  } else {
    // GADGET ICs may give one mass per type in Header/MassTable instead of a dataset.
    const auto table = read_attribute<double>(h, "Header", "MassTable", H5T_NATIVE_DOUBLE, 6, path);
    if (!table || !((*table)[0] > 0))
      dataset_error(path, "Masses", "missing (and no Header/MassTable)");
    s.masses.assign(n, (*table)[0]);
  }
  s.densities = field({"Densities", "Density"});
  s.internal_energies = field({"InternalEnergies", "InternalEnergy"});
  s.pressures = field({"Pressures", "Pressure"});
  s.smoothing_lengths = read_dataset<double>(g, {"SmoothingLengths", "SmoothingLength"},
                                             H5T_NATIVE_DOUBLE, n, 1, path)
                            .value_or(std::vector<double>{});
  if (auto ids = read_dataset<long long>(g, {"ParticleIDs"}, H5T_NATIVE_LLONG, n, 1, path)) {
    s.ids = std::move(*ids);
  } else {
    s.ids.resize(n);  // IDs are labels only: number the particles in file order.
    for (std::size_t i = 0; i < n; ++i) s.ids[i] = static_cast<long long>(i);
  }
  if (H5Lexists(f.get(), "Grid", H5P_DEFAULT) > 0) {
    Handle grid(H5Gopen2(f.get(), "Grid", H5P_DEFAULT), H5Gclose);
    if (!grid.valid()) throw Error(where(path) + ": 'Grid' must be a group");
    const auto shape = read_attribute<int>(grid.get(), "Grid", "Shape", H5T_NATIVE_INT, 3, path);
    if (!shape) attribute_error(path, "Grid/Shape", "missing");
    s.grid_shape = {(*shape)[0], (*shape)[1], (*shape)[2]};
    std::size_t cells = 1;  // the shape's unused dimensions are 0 (or 1)
    for (int d = 0; d < s.dimension; ++d) {
      const int m = s.grid_shape[static_cast<std::size_t>(d)];
      if (m < 1 || m > 1 << 24) attribute_error(path, "Grid/Shape", "entries must be in [1, 2^24]");
      // Three entries of 2^24 overflow 64 bits (found by fuzzing): compare before multiplying.
      if (cells > n / static_cast<std::size_t>(m))
        attribute_error(path, "Grid/Shape",
                        "more cells than the " + std::to_string(n) + " rows of Coordinates");
      cells *= static_cast<std::size_t>(m);
    }
    if (cells != n)
      attribute_error(
          path, "Grid/Shape",
          std::to_string(cells) + " cells for " + std::to_string(n) + " rows of Coordinates");
  }
  check_physical(s, path);
  return s;
}

/// read_file with HDF5's own error printing off (its errors become Error).
Snapshot read_quietly(const std::filesystem::path& path, Needs needs) {
  H5E_auto2_t func = nullptr;
  void* data = nullptr;
  H5Eget_auto2(H5E_DEFAULT, &func, &data);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  try {
    Snapshot s = read_file(path, needs);
    H5Eset_auto2(H5E_DEFAULT, func, data);
    return s;
  } catch (...) {
    H5Eset_auto2(H5E_DEFAULT, func, data);
    throw;
  }
}

/// A snapshot as bytes, member by member (what a reading child sends its parent).
struct Bytes {
  std::string text;
  std::size_t at = 0;  ///< where get() reads next

  template <class T>
  void put(const T& value) {
    if constexpr (requires(T & v) { v.resize(0); }) {  // a vector: its length, then its elements
      put(value.size());
      if (!value.empty())  // (an empty vector's data() may be null)
        text.append(reinterpret_cast<const char*>(value.data()), value.size() * sizeof(value[0]));
    } else {
      text.append(reinterpret_cast<const char*>(&value), sizeof value);
    }
  }
  template <class T>
  void get(T& value) {
    if constexpr (requires(T & v) { v.resize(0); }) {
      std::size_t n = 0;
      get(n);
      if (n > (text.size() - at) / sizeof(value[0])) throw Error("snapshot transfer: truncated");
      value.resize(n);
      take(value.data(), n * sizeof(value[0]));
    } else {
      take(&value, sizeof value);
    }
  }

 private:
  void take(void* to, std::size_t bytes) {
    if (bytes == 0) return;
    if (bytes > text.size() - at) throw Error("snapshot transfer: truncated");
    std::memcpy(to, text.data() + at, bytes);
    at += bytes;
  }
};

/// Calls f on every member of a snapshot, in one fixed order (that of the transfer).
template <class S, class F>
void for_each_member(S& s, F f) {
  f(s.dimension), f(s.time), f(s.box), f(s.grid_shape), f(s.coordinates), f(s.velocities);
  f(s.masses), f(s.densities), f(s.internal_energies), f(s.pressures), f(s.smoothing_lengths);
  f(s.ids);
}

}  // namespace

std::string snapshot_image(const Snapshot& snapshot, const std::filesystem::path& path) {
  std::lock_guard lock(hdf5_lock());
  H5E_auto2_t func = nullptr;
  void* data = nullptr;
  H5Eget_auto2(H5E_DEFAULT, &func, &data);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors become Error, not stderr noise
  try {
    std::string image = file_image(snapshot, path);
    H5Eset_auto2(H5E_DEFAULT, func, data);
    return image;
  } catch (...) {
    H5Eset_auto2(H5E_DEFAULT, func, data);
    throw;
  }
}

void write_snapshot(const Snapshot& snapshot, const std::filesystem::path& path) {
  write_atomic(path, snapshot_image(snapshot, path));
}

Snapshot read_snapshot(const std::filesystem::path& path, Needs needs) {
  std::lock_guard lock(hdf5_lock());  // and no other thread is inside HDF5 when the child forks
  std::error_code no_size;
  const auto size = std::filesystem::file_size(path, no_size);
  const double seconds = 60 + (no_size ? 0 : static_cast<double>(size) / 20e6);  // 20 MB/s
  const ChildOutcome read = in_child_process(
      [&] {
        Bytes b;
        try {
          const Snapshot s = read_quietly(path, needs);
          b.put('s');
          for_each_member(s, [&](const auto& m) { b.put(m); });
        } catch (const Error& e) {
          b.text = std::string("e") + e.what();
        } catch (const std::bad_alloc&) {
          b.text = "m";
        } catch (const std::exception& e) {
          b.text = where(path) + ": cannot read: " + e.what();
          b.text.insert(0, "e");
        }
        return b.text;
      },
      seconds);
  if (!read.bytes) {
    throw Error(where(path) + ": the HDF5 library failed on this file (its reading process " +
                read.why + "): the file is damaged or not HDF5");
  }
  const std::string& bytes = *read.bytes;
  if (bytes[0] == 'e') throw Error(bytes.substr(1));
  if (bytes[0] == 'm') throw std::bad_alloc();
  Bytes b{bytes, 1};
  Snapshot s;
  for_each_member(s, [&](auto& m) { b.get(m); });
  return s;
}

Snapshot read_snapshot_in_this_process(const std::filesystem::path& path, Needs needs) {
  std::lock_guard lock(hdf5_lock());
  return read_quietly(path, needs);
}

}  // namespace hydro::io
