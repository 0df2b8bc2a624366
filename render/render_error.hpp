#pragma once
// The error every part of the renderer throws: a missing tool (ffmpeg,
// gnuplot), a failed GL context, an unreadable run directory. The message
// says what failed and, for a missing tool, how to install it.
#include <stdexcept>

namespace skyherd {

struct RenderError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace skyherd
