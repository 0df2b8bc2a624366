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

}  // namespace skyherd
