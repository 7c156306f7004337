// Fuzz target: the `--set key=value` parser. The input is one --set string applied to
// verification/testdata/valid.toml; hydro::Error is the expected outcome of a bad one.
#include <cstddef>
#include <cstdint>
#include <string>

#include "solver/error.hpp"
#include "verification/case_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path valid =
      std::filesystem::path(HYDRO_SOURCE_DIR) / "verification/testdata/valid.toml";
  const std::string set(reinterpret_cast<const char*>(data), size);
  try {
    hydro::verification::load_case(valid, {set});
  } catch (const hydro::Error&) {
  }
  return 0;
}
