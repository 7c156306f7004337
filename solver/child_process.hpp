#pragma once
// Work that may crash, hang or be killed, done in a forked child process: the snapshot reader
// (HDF5 trusts the sizes a damaged file stores) and the runs of an MPI worker rank (a run
// that dies of a signal or exceeds its wall limit ends that run, not the sweep). The child
// answers requests through a socket and leaves with _exit, so it runs no exit handler of the
// parent (MPI, sanitizers) and flushes none of its buffers.
#include <sys/types.h>

#include <functional>
#include <optional>
#include <string>

namespace hydro {

struct ChildOutcome {
  std::optional<std::string> bytes;  ///< the answer, if the child gave one
  std::string why;   ///< else: "died of signal 9", "was still running after 60 s", ...
  double cpu_s = 0;  ///< the child's CPU seconds (user + system) for this request
};

/// A forked process that answers requests one at a time with `serve`, in its own copy of
/// the parent's memory as it was at the fork. It is forked at the first call and again after
/// it died or was killed, so a process that lives on keeps what it built (libraries set up,
/// files read) from one request to the next.
/// A process that has run OpenMP regions must not fork a child that runs them (GNU libgomp's
/// thread pool does not survive fork).
class ChildProcess {
 public:
  using Serve = std::function<std::string(const std::string& request)>;
  explicit ChildProcess(Serve serve) : serve_(std::move(serve)) {}
  ~ChildProcess();  ///< kills the child
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  /// Sends `request` and returns the answer. The child is killed (and the answer is nullopt
  /// with `why`) when it dies, after `seconds`, or as soon as `abandon` (polled every 20 ms,
  /// may be empty) returns true; a stop request (solver/interrupt.hpp) kills it and throws
  /// Interrupted. The child dies of any signal itself (the parent's handlers and a
  /// sanitizer's death callback are reset). Throws EnvironmentError when it cannot fork.
  ChildOutcome call(const std::string& request, double seconds,
                    const std::function<bool()>& abandon = {});

 private:
  void start();
  double cpu_seconds() const;  ///< of the live child
  /// Kills the child, waits for it; its status and CPU seconds.
  std::pair<int, double> end();

  Serve serve_;
  pid_t pid_ = -1;
  int socket_ = -1;  ///< the parent's end
};

/// `child` in a child process of its own (ChildProcess, one request).
ChildOutcome in_child_process(const std::function<std::string()>& child, double seconds,
                              const std::function<bool()>& abandon = {});

}  // namespace hydro
