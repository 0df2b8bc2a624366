#include "scenarios/locations.hpp"

#include "core/errors.hpp"

namespace skyherd {

Loc locate(const Locations& where, const std::string& path) {
  std::string p = path;
  for (;;) {
    const auto it = where.find(p);
    if (it != where.end()) return it->second;
    if (p.empty()) return Loc{"?", 1, 1};
    const size_t cut = p.find_last_of(".[");
    p = cut == std::string::npos ? "" : p.substr(0, cut);
  }
}

std::string format_loc(const Loc& at) {
  return at.source + ":" + std::to_string(at.line) + ":" + std::to_string(at.col);
}

void fail(const Loc& at, const std::string& path, const std::string& problem,
          const std::string& allowed) {
  throw InputError(at.source, at.line, at.col, path, problem, allowed);
}

}  // namespace skyherd
