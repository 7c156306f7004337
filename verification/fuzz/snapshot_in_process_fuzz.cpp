// Fuzz target: the HDF5 snapshot / IC reader in this process, without the child of
// read_snapshot (fuzz_snapshot pays a fork per input: about 20 executions per second under
// ASan, against hundreds here). HDF5 1.10 itself crashes on some damaged files, so this target
// is fuzzed in libFuzzer's fork mode, which goes on after a crash, and run_target.sh accepts a
// crash only when its faulting frame is inside libhdf5 and fuzz_snapshot (the child read) turns
// that input into an Error; a crash anywhere in our code is a finding.
#include <cstddef>
#include <cstdint>

#include "solver/error.hpp"
#include "solver/io/snapshot.hpp"
#include "verification/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = hydro::fuzz::write_input(data, size, "fuzz.hdf5");
  try {
    hydro::io::read_snapshot_in_this_process(path);
  } catch (const hydro::Error&) {
    // A damaged file, reported: the expected outcome.
  }
  return 0;
}
