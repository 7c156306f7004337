#include "solver/interrupt.hpp"

#include <signal.h>

#include <csignal>

namespace hydro {

namespace {

extern "C" void on_stop_signal(int number) {
  stop_signal().store(number, std::memory_order_relaxed);
  std::signal(number, SIG_DFL);  // a second one ends the process
}

}  // namespace

void install_stop_handlers() {
  static_assert(std::atomic<int>::is_always_lock_free, "set from a signal handler");
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

}  // namespace hydro
