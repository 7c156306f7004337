#pragma once
// A request to stop (SIGINT, SIGTERM) reaches the runs through a flag that the time loop polls
// between steps: the running runs are abandoned (not recorded, so a rerun does them again),
// the finished ones are kept, and the program exits 128 + the signal's number.
#include <atomic>
#include <stdexcept>
#include <string>

namespace hydro {

/// Thrown out of a run (and the sweep) once a stop was requested.
class Interrupted : public std::runtime_error {
 public:
  explicit Interrupted(int signal_number)
      : std::runtime_error("interrupted by signal " + std::to_string(signal_number)),
        signal(signal_number) {}
  int signal;
};

/// The signal that asked to stop, 0 while none did. Signals are process-wide, so this is the
/// one piece of global state: set only by the handler of install_stop_handlers.
inline std::atomic<int>& stop_signal() {
  static std::atomic<int> s{0};
  return s;
}

/// Throws Interrupted if a stop was requested.
inline void throw_if_interrupted() {
  if (const int s = stop_signal().load(std::memory_order_relaxed)) throw Interrupted(s);
}

/// Installs handlers for SIGINT and SIGTERM that set stop_signal(); a second signal ends the
/// process at once (the default action).
void install_stop_handlers();

}  // namespace hydro
