#pragma once
// For the tests of the case loader: the message of loading a case that must fail.
#include <filesystem>
#include <string>
#include <vector>

#include "solver/error.hpp"
#include "verification/case_file.hpp"

namespace hydro::verification {

/// The Error message of load_case(file, sets), or "(no error)" when it loads.
inline std::string load_error(const std::filesystem::path& file,
                              const std::vector<std::string>& sets = {}) {
  try {
    load_case(file, sets);
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace hydro::verification
