// Fuzz target: the case-file loader. The input is a case file; hydro::Error (a message naming
// file, line and key) is the expected outcome of a bad one, anything else is a finding.
#include <cstddef>
#include <cstdint>

#include "solver/error.hpp"
#include "verification/case_file.hpp"
#include "verification/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = hydro::fuzz::write_input(data, size, "fuzz.toml");
  try {
    hydro::verification::load_case(path);
  } catch (const hydro::Error&) {
  }
  return 0;
}
