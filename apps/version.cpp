#include "apps/version.hpp"

namespace skyherd {

// Defined for this file only (apps/CMakeLists.txt), so a new revision
// recompiles nothing else.
const char* skyherd_version() { return SKYHERD_VERSION; }
const char* skyherd_revision() { return SKYHERD_GIT_REVISION; }

}  // namespace skyherd
