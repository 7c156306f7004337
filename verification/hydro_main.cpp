// `hydro`: runs one thing (a Riemann problem, the kernel table, one simulation).
#include <gsl/gsl_errno.h>

#include <CLI/CLI.hpp>

#include "verification/commands.hpp"
#include "verification/program.hpp"

int main(int argc, char** argv) {
  hydro::program::wait_passively(argv);
  // GSL's default handler aborts and is not thread-safe to toggle: off once, for the whole
  // process; every GSL call checks its returned status.
  gsl_set_error_handler_off();
  CLI::App app{"hydro: one Riemann problem, the kernel table, or one simulation", "hydro"};
  app.require_subcommand(1);
  int status = 0;
  hydro::commands::add_riemann(app, status);
  hydro::commands::add_kernels(app, status);
  hydro::commands::add_run(app, status);
  return hydro::program::run(app, argc, argv, status);
}
