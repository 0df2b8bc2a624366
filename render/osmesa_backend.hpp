#pragma once
// The OSMesa back end: a GL 3.3 core context (llvmpipe gives 4.5 core)
// rendering into a buffer in memory. Spheres are ray-cast impostors (one
// quad per sphere, the sphere's surface and depth found in the fragment
// shader), lines are GL_LINES, text is textured quads from the embedded
// bitmap font. No GL or OSMesa type appears in this header.
#include <memory>

#include "render/backend.hpp"

namespace skyherd {

class OSMesaBackend : public RenderBackend {
 public:
  OSMesaBackend(int width, int height);
  ~OSMesaBackend() override;
  OSMesaBackend(const OSMesaBackend&) = delete;
  OSMesaBackend& operator=(const OSMesaBackend&) = delete;

  const char* name() const override { return "osmesa"; }
  std::string description() const override;
  ImageView draw(const Scene& scene) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace skyherd
