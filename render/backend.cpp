#include "render/backend.hpp"

#include "render/osmesa_backend.hpp"

namespace skyherd {

// The one place a back end is chosen. An EGL back end (GPU or headless
// surfaceless Mesa) would be selected here, e.g. by an environment variable.
std::unique_ptr<RenderBackend> make_render_backend(int width, int height) {
  return std::make_unique<OSMesaBackend>(width, height);
}

}  // namespace skyherd
