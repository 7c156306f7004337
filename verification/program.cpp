#include "verification/program.hpp"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <new>

#include "solver/error.hpp"
#include "solver/interrupt.hpp"

namespace hydro::program {

namespace {

constexpr int bad_input = 2, environment = 3;

int fail(const CLI::App& app, const std::string& message, int status) {
  const std::string line = message.substr(0, message.find('\n'));
  std::cerr << app.get_name() << ": " << line << '\n';
  return status;
}

}  // namespace

void wait_passively(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") != nullptr) return;
  setenv("OMP_WAIT_POLICY", "passive", 1);
  execv("/proc/self/exe", argv);  // returns only on failure: then run as we are
}

int run(CLI::App& app, int argc, char** argv, const int& status) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return fail(app, e.what(), bad_input);
  } catch (const Interrupted& e) {
    return fail(app, e.what(), 128 + e.signal);
  } catch (const Error& e) {
    return fail(app, e.what(), bad_input);
  } catch (const NumericalFailure& e) {  // outside a run: the input cannot be computed
    return fail(app, std::string("cannot compute: ") + e.what(), bad_input);
  } catch (const EnvironmentError& e) {
    return fail(app, e.what(), environment);
  } catch (const std::filesystem::filesystem_error& e) {
    return fail(app, e.what(), environment);
  } catch (const std::bad_alloc&) {
    return fail(app, "out of memory", environment);
  } catch (const std::exception& e) {
    return fail(app, std::string("internal error: ") + e.what(), bad_input);
  } catch (...) {
    return fail(app, "internal error: unknown exception", bad_input);
  }
  return status;
}

}  // namespace hydro::program
