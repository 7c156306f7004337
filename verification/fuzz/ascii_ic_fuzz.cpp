// Fuzz target: the seed's ASCII initial-condition readers. The low bit of the first byte picks
// the reader (0, e.g. '0': io::read_seed_grid_ic, the grid IC; 1, e.g. '1': ic::read_ascii_ic,
// the particle IC), the rest is the file; hydro::Error is the expected outcome of a bad one.
#include <cstddef>
#include <cstdint>

#include "solver/error.hpp"
#include "solver/ic/ic.hpp"
#include "solver/io/seed_grid_ic.hpp"
#include "verification/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const bool particles = (data[0] & 1) != 0;
  const auto path = hydro::fuzz::write_input(data + 1, size - 1, "fuzz.dat");
  try {
    if (particles)
      hydro::ic::read_ascii_ic(path);
    else
      hydro::io::read_seed_grid_ic(path);
  } catch (const hydro::Error&) {
  }
  return 0;
}
