#pragma once
// The ways a program or a run can stop early. Error: the software or its input is wrong (the
// programs print it on one line and exit 2). EnvironmentError: the machine refused (a folder
// not writable, a full disk; exit 3). NumericalFailure: the numbers went bad inside a run (the
// harness records the run as `unstable` with this reason); never shown to a user as a crash.
#include <stdexcept>
#include <string>

namespace hydro {

/// Bad input or misuse; the message says what was wrong and where (file, line, key).
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The environment failed: a file that cannot be created or written, a full disk, no memory.
class EnvironmentError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A run whose state went unphysical; the message says what, where and when.
class NumericalFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace hydro
