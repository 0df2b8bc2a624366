#pragma once
// The version of this build: the project's version and the git revision the
// build was configured from (apps/CMakeLists.txt runs `git rev-parse` at
// configure time; "unknown" outside a git checkout).
namespace skyherd {

const char* skyherd_version();
const char* skyherd_revision();

}  // namespace skyherd
