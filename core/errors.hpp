#pragma once
// Error types that carry the exit status the CLI reports.
#include <stdexcept>
#include <string>

namespace skyherd {

// Bad input (scenario, override, CSV): exit status 2. The message is already
// formatted as "FILE:LINE:COL: key.path: what is wrong (what is allowed)".
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Non-finite state during a run: exit status 3.
struct NonFiniteError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A user's controller failed (navigator.type python or plugin; docs/python.md,
// docs/plugins.md): its class or entry point not found, an exception inside
// it (with its traceback, the step and the time), a wrong shape or a
// non-finite acceleration (the step and the value), a plugin of another API
// version. Exit status 6; no run directory is left.
struct ControllerError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace skyherd
