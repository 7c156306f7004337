#pragma once
// What every file-reading fuzz target shares: the fuzz input written to one temporary file
// per process (in $TMPDIR or /tmp, folder hydro-fuzz-PID, removed at exit), reused for every
// input, so that a reader under test sees a real path.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

#include <unistd.h>

namespace hydro::fuzz {

/// The per-process folder, created on first use and removed when the process exits (held
/// by a pointer that is never freed, so that the exit handler never sees it destroyed).
inline const std::filesystem::path& scratch_folder() {
  static const std::filesystem::path* const folder = [] {
    const char* tmp = std::getenv("TMPDIR");
    auto* f = new std::filesystem::path((tmp && *tmp) ? tmp : "/tmp");
    *f /= "hydro-fuzz-" + std::to_string(::getpid());
    std::filesystem::create_directories(*f);
    std::atexit([] {
      std::error_code ignored;
      std::filesystem::remove_all(scratch_folder(), ignored);
    });
    return f;
  }();
  return *folder;
}

/// Writes `size` bytes of `data` to the file `name` of scratch_folder() and returns its path.
inline std::filesystem::path write_input(const std::uint8_t* data, std::size_t size,
                                         const std::string& name) {
  const std::filesystem::path path = scratch_folder() / name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out) std::abort();  // the harness itself failed: not a finding of the reader
  return path;
}

}  // namespace hydro::fuzz
