// Fuzz target: the HDF5 snapshot / IC reader. The input is an HDF5 file; hydro::Error (naming
// the file and the dataset) is the expected outcome of a damaged one, anything else is a
// finding. read_snapshot reads in a child process (HDF5 1.10 itself fails on some damaged
// files); on every input that child survived the same read runs here too, under the
// sanitizers, and must give the same outcome.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "solver/error.hpp"
#include "solver/io/snapshot.hpp"
#include "verification/fuzz/fuzz_input.hpp"

namespace {

/// The outcome of a read: its Error's message, or the snapshot's fields as bytes.
template <class Read>
std::string outcome(Read read) {
  try {
    const hydro::Snapshot s = read();
    std::string text = "ok " + std::to_string(s.size()) + " " + std::to_string(s.dimension);
    for (const auto& x : s.coordinates)
      text.append(reinterpret_cast<const char*>(x.data()), sizeof x);
    for (const auto* field : {&s.masses, &s.densities, &s.internal_energies, &s.pressures})
      text.append(reinterpret_cast<const char*>(field->data()), field->size() * sizeof(double));
    return text;
  } catch (const hydro::Error& e) {
    return e.what();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = hydro::fuzz::write_input(data, size, "fuzz.hdf5");
  const std::string guarded = outcome([&] { return hydro::io::read_snapshot(path); });
  if (guarded.find(": the HDF5 library failed on this file (") != std::string::npos) return 0;
  if (outcome([&] { return hydro::io::read_snapshot_in_this_process(path); }) != guarded)
    std::abort();  // the child's snapshot differs from this process's read
  return 0;
}
