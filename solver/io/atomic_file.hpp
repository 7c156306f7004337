#pragma once
// Every file the programs write appears whole or not at all: it is written to PATH.tmp and
// renamed into place, and a failed write (a full disk) removes the temporary file.
#include <filesystem>
#include <string_view>

namespace hydro::io {

/// Writes `content` to `path` atomically. Throws EnvironmentError naming the file (and the
/// system's reason) when it cannot be written; nothing is left behind then.
void write_atomic(const std::filesystem::path& path, std::string_view content);

}  // namespace hydro::io
