#include "render/backend.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "render/osmesa_module.hpp"
#include "render/render_error.hpp"

namespace skyherd {

namespace {

std::string dir_of(const std::string& path) {
  const auto slash = path.rfind('/');
  return slash == std::string::npos ? "." : path.substr(0, slash);
}

// Where the module may be, in order: $SKYHERD_RENDER_MODULE (a path), then
// beside the binary or shared object that holds this code and in its
// ../lib/skyherd/ (an installed tree moved elsewhere), then the install
// and build-tree paths fixed at configure time.
std::vector<std::string> module_candidates() {
  std::vector<std::string> out;
  if (const char* env = std::getenv("SKYHERD_RENDER_MODULE"); env && *env) return {env};
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&module_candidates), &info) && info.dli_fname) {
    const std::string here = dir_of(info.dli_fname);
    out.push_back(here + "/" SKYHERD_OSMESA_MODULE_FILE);
    out.push_back(here + "/../" SKYHERD_LIBDIR_NAME "/skyherd/" SKYHERD_OSMESA_MODULE_FILE);
  }
  out.push_back(SKYHERD_OSMESA_MODULE_INSTALLED);
  out.push_back(SKYHERD_OSMESA_MODULE_BUILT);
  return out;
}

SkyherdOsmesaMake load_module() {
  std::string tried;
  for (const std::string& path : module_candidates()) {
    void* h = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!h) {
      tried += "\n  " + path + ": " + dlerror();
      continue;
    }
    const auto version = reinterpret_cast<SkyherdOsmesaVersion>(dlsym(h, SKYHERD_OSMESA_VERSION_SYMBOL));
    const auto make = reinterpret_cast<SkyherdOsmesaMake>(dlsym(h, SKYHERD_OSMESA_MAKE_SYMBOL));
    if (!version || !make) {
      tried += "\n  " + path + ": not a skyherd render module";
      continue;
    }
    if (version() != SKYHERD_OSMESA_MODULE_VERSION) {
      tried += "\n  " + path + ": module version " + std::to_string(version()) + ", this build needs " +
               std::to_string(SKYHERD_OSMESA_MODULE_VERSION);
      continue;
    }
    return make;  // never closed: its back ends' code must outlive them
  }
  throw RenderError("OSMesa back end: cannot load the render module " SKYHERD_OSMESA_MODULE_FILE
                    " (set SKYHERD_RENDER_MODULE to its path); tried:" + tried);
}

}  // namespace

// The one place a back end is chosen. An EGL back end (GPU or headless
// surfaceless Mesa) would be selected here, e.g. by an environment variable.
std::unique_ptr<RenderBackend> make_render_backend(int width, int height) {
  static const SkyherdOsmesaMake make = load_module();  // thread-safe, once per process
  char err[1024] = "";
  RenderBackend* b = make(width, height, err, sizeof err);
  if (!b) throw RenderError(err);
  return std::unique_ptr<RenderBackend>(b);
}

}  // namespace skyherd
