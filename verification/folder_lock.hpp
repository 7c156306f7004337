#pragma once
// One verify process per case folder: two processes writing one folder's runs and summary
// would lose each other's results. The lock is flock(2) on FOLDER/.lock, released by the
// kernel when the process ends however it ends (kill -9 included), so it never goes stale.
#include <filesystem>
#include <iosfwd>

namespace hydro::verification {

class FolderLock {
 public:
  /// Locks `folder` (created if needed). If another process holds it: with `wait`, says so on
  /// `log` (naming its pid) and waits; without, throws Error naming the holder's pid.
  FolderLock(const std::filesystem::path& folder, bool wait, std::ostream& log);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace hydro::verification
