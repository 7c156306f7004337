#include "verification/folder_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ostream>
#include <string>

#include "solver/error.hpp"

namespace hydro::verification {

namespace {

/// The pid the holder wrote into the lock file ("unknown" while it has not yet).
std::string holder(int fd) {
  char buf[32] = {};
  const ssize_t n = pread(fd, buf, sizeof buf - 1, 0);
  std::string pid(buf, n > 0 ? static_cast<std::size_t>(n) : 0);
  while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
  return pid.empty() ? "unknown" : pid;
}

}  // namespace

FolderLock::FolderLock(const std::filesystem::path& folder, bool wait, std::ostream& log) {
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec) throw EnvironmentError(folder.string() + ": cannot create folder: " + ec.message());
  const std::filesystem::path file = folder / ".lock";
  fd_ = open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw EnvironmentError(file.string() + ": cannot open lock file: " + std::strerror(errno));
  if (flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const std::string pid = holder(fd_);
    if (!wait) {
      close(fd_);
      throw Error(folder.string() + ": in use by verify process " + pid +
                  " (--no-wait given; rerun when it has finished)");
    }
    log << "waiting for verify process " << pid << ", which is writing " << folder.string() << '\n'
        << std::flush;
    while (flock(fd_, LOCK_EX) != 0)
      if (errno != EINTR) throw EnvironmentError(file.string() + ": " + std::strerror(errno));
  }
  const std::string pid = std::to_string(getpid()) + "\n";
  const bool noted = ftruncate(fd_, 0) == 0 &&
                     pwrite(fd_, pid.data(), pid.size(), 0) == static_cast<ssize_t>(pid.size());
  (void)noted;  // the pid only serves a second process's message; the lock holds without it
}

FolderLock::~FolderLock() {
  if (fd_ >= 0) close(fd_);  // releases the flock
}

}  // namespace hydro::verification
