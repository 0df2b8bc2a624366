#pragma once
// The C entry point of the OSMesa render module (libskyherd_osmesa.so).
// OSMesa pulls in llvmpipe and LLVM, whose loading and static constructors
// cost a process more than a short run itself (docs/performance.md,
// "Start-up"); so the back end lives in a module that backend.cpp opens
// with dlopen the first time a frame is asked for, and a run without
// video, frames or stills never maps LLVM.
#include <cstddef>

namespace skyherd {
class RenderBackend;
}

// Bumped whenever RenderBackend or the entry's signature changes: a module
// of another version is refused with a message naming both.
#define SKYHERD_OSMESA_MODULE_VERSION 1

extern "C" {
// Returns a new back end of width x height, or null with a message in
// err (at most err_size bytes, NUL-terminated). The caller owns the back
// end (its virtual destructor runs in the module).
typedef skyherd::RenderBackend* (*SkyherdOsmesaMake)(int width, int height, char* err,
                                                       std::size_t err_size);
typedef int (*SkyherdOsmesaVersion)();
}

#define SKYHERD_OSMESA_MAKE_SYMBOL "skyherd_osmesa_make_backend"
#define SKYHERD_OSMESA_VERSION_SYMBOL "skyherd_osmesa_module_version"
