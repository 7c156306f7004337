// Fuzz target: the HDF5 snapshot / IC reader. The input is an HDF5 file; hydro::Error (naming
// the file and the dataset) is the expected outcome of a damaged one, anything else (a crash
// inside the HDF5 library included) is a finding.
#include <cstddef>
#include <cstdint>

#include "solver/error.hpp"
#include "solver/io/snapshot.hpp"
#include "verification/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = hydro::fuzz::write_input(data, size, "fuzz.hdf5");
  try {
    hydro::io::read_snapshot(path);
  } catch (const hydro::Error&) {
  }
  return 0;
}
