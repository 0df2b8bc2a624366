#pragma once
// The GL back end behind one interface: it draws a Scene (scene.hpp) and
// hands back the pixels. OSMesa (llvmpipe, no display, no GPU) is the only
// one today; make_render_backend() is the one place another (EGL) would be
// chosen.
#include <memory>
#include <string>

#include "render/image.hpp"
#include "render/scene.hpp"

namespace skyherd {

class RenderBackend {
 public:
  virtual ~RenderBackend() = default;
  virtual const char* name() const = 0;
  // GL_RENDERER and GL_VERSION of the context, for logs and docs.
  virtual std::string description() const = 0;
  // Draws the scene (its width and height must be the back end's). The
  // returned pixels stay valid until the next draw() or the back end dies.
  virtual ImageView draw(const Scene& scene) = 0;
};

// An off-screen back end for width x height frames. Throws RenderError when
// no GL context can be made.
std::unique_ptr<RenderBackend> make_render_backend(int width, int height);

}  // namespace skyherd
