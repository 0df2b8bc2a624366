#pragma once
// Where each key of a scenario was given, for error messages (private to
// scenarios/). Messages read "SOURCE:LINE:COL: key.path: what (allowed)",
// 1-based; SOURCE is the file name, or "--set" with LINE the override's
// 1-based position among the overrides.
#include <map>
#include <string>

namespace skyherd {

struct Loc {
  std::string source;
  int line = 1;
  int col = 1;
};

// Key path -> where it was given. Leaves hold the last place that set them;
// sections ("goal", "sheep.limits"; "" the root) the first place they appeared.
// List items appear as "path[i]".
using Locations = std::map<std::string, Loc>;

// The location of path, else of its nearest given ancestor ("a.b[2]" -> "a.b"
// -> "a" -> ""). The root must be present.
Loc locate(const Locations& where, const std::string& path);

// Throws InputError "SOURCE:LINE:COL: path: problem (allowed)".
[[noreturn]] void fail(const Loc& at, const std::string& path, const std::string& problem,
                       const std::string& allowed = "");

std::string format_loc(const Loc& at);

}  // namespace skyherd
