#pragma once
// The render-side helpers of RenderSettings (the plain struct is in
// core/render_settings.hpp: the `render:` block of a scenario, read by the
// scenario loader like any other block).
//
// `skyherd render RUN_DIR --set render.key=value` and `--camera` change the
// settings of a recorded run without loading the simulation keys again:
// apply_render_override below. render_setting_keys() lists every key with
// its type, range and default; the scenario schema's render.* rows
// (scenarios/schema.cpp) say the same (tested: RenderSettingsSchema.*).
#include <string>
#include <vector>

#include "core/render_settings.hpp"
#include "core/vec.hpp"

namespace skyherd {

const char* camera_type_name(CameraType c);

// One `render.*` key, for the schema rows and the docs.
struct RenderSettingKey {
  std::string path;        // "render.width"
  std::string type;        // int | number | bool | enum | vec3
  std::string allowed;     // human-readable range
  std::string default_value;
  std::string unit;
  std::string doc;
};
const std::vector<RenderSettingKey>& render_setting_keys();

// Applies one "render.key=value" (value as in YAML: 640, 2.5, true, follow,
// [0,-50,30]). Throws InputError naming the key and what is allowed.
void apply_render_override(RenderSettings* rs, const std::string& assignment);

// Splits `sets` into the render.* assignments (returned) and the others
// (left in *sets), keeping their order.
std::vector<std::string> take_render_overrides(std::vector<std::string>* sets);

// Checks the relations the ranges cannot say (even width and height, ...).
// Returns "" when fine, else the message (without a file position).
std::string render_settings_problem(const RenderSettings& rs);

// apply_render_override for each, then the check; throws InputError.
RenderSettings render_settings_with(RenderSettings base, const std::vector<std::string>& assignments);

}  // namespace skyherd
