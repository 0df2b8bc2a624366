#pragma once
// How a run is rendered: the `render:` block of a scenario (Scenario::render).
// Plain data with the defaults of the schema rows (scenarios/schema.cpp), no
// YAML and no GL: the scenario loader fills it, the renderer (render/) reads
// it, and the renderer can be used without a scenario. The render-side
// helpers (--set render.k=v on a recorded run, the relation checks) are in
// render/render_settings.hpp.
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

}  // namespace skyherd
