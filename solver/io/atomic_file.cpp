#include "solver/io/atomic_file.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <string>

#include "solver/error.hpp"

namespace hydro::io {

void write_atomic(const std::filesystem::path& path, std::string_view content) {
  const std::filesystem::path tmp = path.string() + ".tmp";
  std::error_code ignored;
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.close();
    if (!out) {
      const std::string reason = std::strerror(errno);
      std::filesystem::remove(tmp, ignored);
      throw EnvironmentError(path.string() + ": cannot write (" + reason + ")");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ignored);
    throw EnvironmentError(path.string() + ": cannot rename " + tmp.string() +
                           " into place: " + ec.message());
  }
}

}  // namespace hydro::io
