// The exported entry of libskyherd_osmesa.so (render/osmesa_module.hpp):
// builds an OSMesaBackend and turns its exceptions into a message, so that
// no exception crosses the dlopen boundary at construction.
#include "render/osmesa_module.hpp"

#include <cstdio>
#include <exception>

#include "render/osmesa_backend.hpp"

extern "C" __attribute__((visibility("default"))) int skyherd_osmesa_module_version() {
  return SKYHERD_OSMESA_MODULE_VERSION;
}

extern "C" __attribute__((visibility("default"))) skyherd::RenderBackend* skyherd_osmesa_make_backend(
    int width, int height, char* err, std::size_t err_size) {
  try {
    return new skyherd::OSMesaBackend(width, height);
  } catch (const std::exception& e) {
    if (err && err_size > 0) std::snprintf(err, err_size, "%s", e.what());
  }
  return nullptr;
}
