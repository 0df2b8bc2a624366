#include "render/render_settings.hpp"

namespace skyherd {

const char* camera_type_name(CameraType c) {
  switch (c) {
    case CameraType::Fixed: return "fixed";
    case CameraType::Follow: return "follow";
    case CameraType::Orbit: return "orbit";
  }
  return "?";
}

}  // namespace skyherd
