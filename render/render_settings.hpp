#pragma once
// How a run is rendered: the `render:` block of a scenario. A plain struct
// with defaults (no YAML, no GL), so the scenario loader can hold it as
// `Scenario::render` and the renderer can be used without a scenario.
//
// Until the scenario schema has `render.*` rows, `skyherd render` and
// `skyherd run --video` read these keys from `--set render.key=value`
// (apply_render_override below); render_setting_keys() lists every key with
// its type, range and default, which is what the schema rows must say.
#include <string>
#include <vector>

#include "core/vec.hpp"

namespace skyherd {

enum class CameraType { Fixed, Follow, Orbit };

struct RenderSettings {
  CameraType camera = CameraType::Follow;
  int width = 1280;             // [px], even (x264 with yuv420p)
  int height = 720;             // [px], even
  int fps = 30;                 // video frames per second
  double playback = 4;          // simulated seconds per video second
  double fov_deg = 45;          // vertical field of view [deg]
  double azimuth_deg = 25;      // direction the camera looks from (follow, automatic fixed, orbit start) [deg]
  double elevation_deg = 30;    // height of that direction above the horizon [deg]
  // fixed: position == look_at (the default) frames the scene automatically.
  Vec3 fixed_position_m = Vec3::Zero();
  Vec3 fixed_look_at_m = Vec3::Zero();
  double follow_distance_m = 0;  // follow: distance to the flock's centroid; 0: fit the flock
  // orbit: radius 0 (default) chooses centre, radius and height from the scene.
  Vec3 orbit_center_m = Vec3::Zero();
  double orbit_radius_m = 0;
  double orbit_height_m = 30;   // above the centre [m]
  double orbit_period_s = 60;   // simulated seconds per revolution
  double trail_s = 4;           // length of the fading trails [s]; 0: none
  bool halos = false;           // translucent shells at r_safe around every agent
  bool sensing_halo = false;    // the navigator's sensing sphere as three rings
  bool path = true;             // the dwa navigator's chosen predicted path
  bool drop_lines = true;       // faint vertical lines from the agents to the ground (<= 101 agents)
  bool overlay = true;          // the text overlay (time, mode, in goal, contacts)
  double grid_m = 10;           // ground grid spacing [m]
  double min_pixel_radius = 2.5;  // spheres never drawn smaller than this [px]; 0: true size always
};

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
