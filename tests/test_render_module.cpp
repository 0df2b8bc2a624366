// The OSMesa back end is a module opened on the first frame
// (render/osmesa_module.hpp): a process that never renders never maps
// OSMesa or LLVM, and a module that cannot be found is a RenderError that
// names where it looked. ctest runs each test in a process of its own, so
// each starts with the module unloaded.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "render/backend.hpp"
#include "render/render_error.hpp"

namespace {

std::string own_maps() {
  std::ifstream in("/proc/self/maps");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

bool mapped(const std::string& library) { return own_maps().find(library) != std::string::npos; }

}  // namespace

TEST(RenderModule, OSMesaIsMappedOnlyOnceAFrameIsAskedFor) {
  if (std::getenv("SKYHERD_RENDER_MODULE")) GTEST_SKIP() << "SKYHERD_RENDER_MODULE is set";
  ASSERT_FALSE(mapped("libOSMesa")) << "OSMesa mapped before any rendering";
  ASSERT_FALSE(mapped("libLLVM")) << "LLVM mapped before any rendering";
  auto backend = skyherd::make_render_backend(16, 16);
  EXPECT_STREQ(backend->name(), "osmesa");
  EXPECT_TRUE(mapped("libskyherd_osmesa"));
  EXPECT_TRUE(mapped("libOSMesa"));
}

TEST(RenderModule, AMissingModuleIsARenderErrorNamingThePath) {
  ::setenv("SKYHERD_RENDER_MODULE", "/nonexistent/libskyherd_osmesa.so", 1);
  try {
    skyherd::make_render_backend(16, 16);
    ADD_FAILURE() << "no error for a missing module";
  } catch (const skyherd::RenderError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("/nonexistent/libskyherd_osmesa.so"), std::string::npos) << what;
    EXPECT_NE(what.find("SKYHERD_RENDER_MODULE"), std::string::npos) << what;
  }
  ::unsetenv("SKYHERD_RENDER_MODULE");
  EXPECT_FALSE(mapped("libOSMesa"));
}

TEST(RenderModule, ALibraryThatIsNotTheModuleIsRefused) {
  // libm is a shared object without the module's entry points.
  ::setenv("SKYHERD_RENDER_MODULE", "libm.so.6", 1);
  try {
    skyherd::make_render_backend(16, 16);
    ADD_FAILURE() << "no error for a library without the entry points";
  } catch (const skyherd::RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("not a skyherd render module"), std::string::npos) << e.what();
  }
  ::unsetenv("SKYHERD_RENDER_MODULE");
}
