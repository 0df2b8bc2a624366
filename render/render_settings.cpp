#include "render/render_settings.hpp"

#include <charconv>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/errors.hpp"
#include "core/number_format.hpp"

namespace skyherd {

const char* camera_type_name(CameraType c) {
  switch (c) {
    case CameraType::Fixed: return "fixed";
    case CameraType::Follow: return "follow";
    case CameraType::Orbit: return "orbit";
  }
  return "?";
}

namespace {

enum class Kind { Int, Number, Bool, Camera, Vec3 };

struct Row {
  const char* path;
  Kind kind;
  double lo, hi;      // Int, Number: allowed interval
  bool lo_open, hi_open;
  const char* unit;
  const char* doc;
  int RenderSettings::*i = nullptr;
  double RenderSettings::*d = nullptr;
  bool RenderSettings::*b = nullptr;
  Vec3 RenderSettings::*v = nullptr;
};

constexpr double kInf = std::numeric_limits<double>::infinity();

Row int_row(const char* p, double lo, double hi, const char* unit, const char* doc, int RenderSettings::*m) {
  Row r{p, Kind::Int, lo, hi, false, false, unit, doc};
  r.i = m;
  return r;
}
Row num_row(const char* p, double lo, bool lo_open, double hi, bool hi_open, const char* unit,
            const char* doc, double RenderSettings::*m) {
  Row r{p, Kind::Number, lo, hi, lo_open, hi_open, unit, doc};
  r.d = m;
  return r;
}
Row bool_row(const char* p, const char* doc, bool RenderSettings::*m) {
  Row r{p, Kind::Bool, 0, 0, false, false, "-", doc};
  r.b = m;
  return r;
}
Row vec_row(const char* p, const char* unit, const char* doc, Vec3 RenderSettings::*m) {
  Row r{p, Kind::Vec3, 0, 0, false, false, unit, doc};
  r.v = m;
  return r;
}

const std::vector<Row>& rows() {
  using R = RenderSettings;
  static const std::vector<Row> t = {
      {"render.camera", Kind::Camera, 0, 0, false, false, "-",
       "camera: fixed (position, look_at), follow (tracks the flock's centroid) or orbit"},
      int_row("render.width", 16, 7680, "px", "frame width, even", &R::width),
      int_row("render.height", 16, 4320, "px", "frame height, even", &R::height),
      int_row("render.fps", 1, 240, "1/s", "video frames per second", &R::fps),
      num_row("render.playback", 0, true, kInf, false, "s", "simulated seconds per video second", &R::playback),
      num_row("render.fov", 1, false, 150, false, "deg", "vertical field of view", &R::fov_deg),
      num_row("render.azimuth", -360, false, 360, false, "deg",
              "direction the camera looks from, from +x towards +y (follow, automatic fixed, orbit start)",
              &R::azimuth_deg),
      num_row("render.elevation", -89, false, 89, false, "deg", "height of that direction above the horizon",
              &R::elevation_deg),
      vec_row("render.fixed.position", "m", "fixed camera position; equal to look_at: frame the scene automatically",
              &R::fixed_position_m),
      vec_row("render.fixed.look_at", "m", "point the fixed camera looks at", &R::fixed_look_at_m),
      num_row("render.follow.distance", 0, false, kInf, false, "m",
              "follow camera distance to the flock's centroid; 0: fit the flock and the navigator",
              &R::follow_distance_m),
      vec_row("render.orbit.center", "m", "point the orbit camera circles and looks at", &R::orbit_center_m),
      num_row("render.orbit.radius", 0, false, kInf, false, "m",
              "horizontal orbit radius; 0: centre, radius and height from the scene", &R::orbit_radius_m),
      num_row("render.orbit.height", -kInf, false, kInf, false, "m", "orbit height above the centre",
              &R::orbit_height_m),
      num_row("render.orbit.period", 0, true, kInf, false, "s", "simulated seconds per revolution",
              &R::orbit_period_s),
      num_row("render.trail", 0, false, kInf, false, "s", "length of the fading trails; 0: none", &R::trail_s),
      bool_row("render.halos", "translucent shells at r_safe around every agent", &R::halos),
      bool_row("render.sensing_halo", "the navigator's sensing sphere (R_d) as three rings", &R::sensing_halo),
      bool_row("render.path", "the dwa navigator's chosen predicted path", &R::path),
      bool_row("render.drop_lines", "faint vertical lines from the agents to the ground (at most 101 agents)", &R::drop_lines),
      bool_row("render.overlay", "text overlay: time, navigator mode, sheep in the goal, contacts", &R::overlay),
      num_row("render.grid", 0, true, kInf, false, "m", "ground grid spacing", &R::grid_m),
      num_row("render.min_pixel_radius", 0, false, 64, false, "px",
              "spheres are never drawn smaller than this on screen; 0: always the true radius",
              &R::min_pixel_radius),
  };
  return t;
}

std::string interval(const Row& r) {
  auto num = [](double x) { return std::isinf(x) ? std::string(x < 0 ? "-inf" : "inf") : format_number(x); };
  if (r.kind == Kind::Int) return "an integer from " + num(r.lo) + " to " + num(r.hi);
  if (std::isinf(r.lo) && std::isinf(r.hi)) return "a finite number";
  if (std::isinf(r.hi)) return std::string("a finite number ") + (r.lo_open ? "> " : ">= ") + num(r.lo);
  return "a number in " + std::string(r.lo_open ? "(" : "[") + num(r.lo) + ", " + num(r.hi) +
         (r.hi_open ? ")" : "]");
}

std::string value_text(const Row& r, const RenderSettings& s) {
  switch (r.kind) {
    case Kind::Int: return std::to_string(s.*r.i);
    case Kind::Number: return format_number(s.*r.d);
    case Kind::Bool: return s.*r.b ? "true" : "false";
    case Kind::Camera: return camera_type_name(s.camera);
    case Kind::Vec3: {
      const Vec3& v = s.*r.v;
      return "[" + format_number(v.x()) + ", " + format_number(v.y()) + ", " + format_number(v.z()) + "]";
    }
  }
  return "";
}

std::string trim(const std::string& s) {
  size_t a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t");
  return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

bool parse_double(const std::string& text, double* out) {
  const std::string t = trim(text);
  if (t.empty()) return false;
  const char* first = t.data();
  if (*first == '+') ++first;
  const auto [end, ec] = std::from_chars(first, t.data() + t.size(), *out);
  return ec == std::errc() && end == t.data() + t.size() && std::isfinite(*out);
}

[[noreturn]] void fail(const std::string& path, const std::string& value, const std::string& what) {
  throw InputError("--set " + path + "=" + value + ": " + what);
}

bool in_range(const Row& r, double x) {
  if (r.lo_open ? !(x > r.lo) : !(x >= r.lo)) return false;
  if (r.hi_open ? !(x < r.hi) : !(x <= r.hi)) return false;
  return true;
}

}  // namespace

const std::vector<RenderSettingKey>& render_setting_keys() {
  static const std::vector<RenderSettingKey> keys = [] {
    std::vector<RenderSettingKey> out;
    const RenderSettings defaults;
    for (const Row& r : rows()) {
      RenderSettingKey k;
      k.path = r.path;
      switch (r.kind) {
        case Kind::Int: k.type = "int"; k.allowed = interval(r); break;
        case Kind::Number: k.type = "number"; k.allowed = interval(r); break;
        case Kind::Bool: k.type = "bool"; k.allowed = "true or false"; break;
        case Kind::Camera: k.type = "enum"; k.allowed = "fixed, follow or orbit"; break;
        case Kind::Vec3: k.type = "vec3"; k.allowed = "[x, y, z], finite numbers"; break;
      }
      k.default_value = value_text(r, defaults);
      k.unit = r.unit;
      k.doc = r.doc;
      out.push_back(k);
    }
    return out;
  }();
  return keys;
}

void apply_render_override(RenderSettings* rs, const std::string& assignment) {
  const size_t eq = assignment.find('=');
  if (eq == std::string::npos) throw InputError("--set " + assignment + ": expected key.path=value");
  const std::string path = trim(assignment.substr(0, eq));
  const std::string value = trim(assignment.substr(eq + 1));
  const Row* row = nullptr;
  for (const Row& r : rows())
    if (path == r.path) row = &r;
  if (!row) {
    std::string known;
    for (const Row& r : rows()) known += std::string(known.empty() ? "" : ", ") + r.path;
    fail(path, value, "unknown render key (known: " + known + ")");
  }
  switch (row->kind) {
    case Kind::Int: {
      double x = 0;
      if (!parse_double(value, &x) || x != std::floor(x) || !in_range(*row, x))
        fail(path, value, "expected " + interval(*row));
      rs->*row->i = static_cast<int>(x);
      break;
    }
    case Kind::Number: {
      double x = 0;
      if (!parse_double(value, &x) || !in_range(*row, x)) fail(path, value, "expected " + interval(*row));
      rs->*row->d = x;
      break;
    }
    case Kind::Bool:
      if (value == "true") rs->*row->b = true;
      else if (value == "false") rs->*row->b = false;
      else fail(path, value, "expected true or false");
      break;
    case Kind::Camera:
      if (value == "fixed") rs->camera = CameraType::Fixed;
      else if (value == "follow") rs->camera = CameraType::Follow;
      else if (value == "orbit") rs->camera = CameraType::Orbit;
      else fail(path, value, "expected fixed, follow or orbit");
      break;
    case Kind::Vec3: {
      if (value.size() < 2 || value.front() != '[' || value.back() != ']')
        fail(path, value, "expected [x, y, z]");
      std::stringstream ss(value.substr(1, value.size() - 2));
      std::string part;
      std::vector<double> xs;
      while (std::getline(ss, part, ',')) {
        double x = 0;
        if (!parse_double(part, &x)) fail(path, value, "expected [x, y, z] with finite numbers");
        xs.push_back(x);
      }
      if (xs.size() != 3) fail(path, value, "expected [x, y, z]: three numbers");
      rs->*row->v = Vec3(xs[0], xs[1], xs[2]);
      break;
    }
  }
}

std::vector<std::string> take_render_overrides(std::vector<std::string>* sets) {
  std::vector<std::string> render, rest;
  for (const std::string& s : *sets) (trim(s).rfind("render.", 0) == 0 ? render : rest).push_back(s);
  *sets = rest;
  return render;
}

std::string render_settings_problem(const RenderSettings& rs) {
  if (rs.width % 2 != 0 || rs.height % 2 != 0)
    return "render.width and render.height must be even (H.264 with yuv420p), got " +
           std::to_string(rs.width) + "x" + std::to_string(rs.height);
  return "";
}

RenderSettings render_settings_with(RenderSettings base, const std::vector<std::string>& assignments) {
  for (const std::string& a : assignments) apply_render_override(&base, a);
  const std::string problem = render_settings_problem(base);
  if (!problem.empty()) throw InputError(problem);
  return base;
}

}  // namespace skyherd
