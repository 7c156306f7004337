#pragma once
// The one place where the programs turn errors into exit statuses: 0 success, 1 a run or an
// expectation failed (returned by the command), 2 bad usage or bad input, 3 the environment
// failed (a folder not writable, a full disk, no memory), 128 + N stopped by signal N (130
// SIGINT, 143 SIGTERM); all but 0 and 1 with one line on stderr. Nothing escapes as an abort.
#include <CLI/CLI.hpp>

namespace hydro::program {

/// OpenMP threads that wait spin by default, which on a loaded machine burns the CPU a run
/// reports as its cost: unless the user set OMP_WAIT_POLICY, the program runs itself again
/// with OMP_WAIT_POLICY=passive (libgomp reads it when it loads, before main). Call first.
void wait_passively(char** argv);

/// Parses argv into `app`, runs the chosen callback, and maps errors to exit statuses.
/// Callbacks report their own status through `status`.
int run(CLI::App& app, int argc, char** argv, const int& status);

}  // namespace hydro::program
