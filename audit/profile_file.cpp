#include "audit/profile_file.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>

#include "scenarios/yaml_tree.hpp"

namespace skyherd {

namespace {

using Type = YamlTree::Type;

std::string listing(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

[[noreturn]] void fail_at(const YamlTree& n, const std::string& path, const std::string& what) {
  yaml_tree_fail(n.file, n.line, n.col, path, what);
}

// A finite number (plain scalar, std::from_chars on the whole text).
double read_number(const YamlTree& n, const std::string& path, const std::string& allowed) {
  std::string t = n.type == Type::Scalar && n.plain ? n.scalar : "";
  if (!t.empty() && t[0] == '+') t.erase(0, 1);
  double x = 0;
  const auto r = std::from_chars(t.data(), t.data() + t.size(), x);
  if (t.empty() || r.ec != std::errc() || r.ptr != t.data() + t.size())
    fail_at(n, path, "expected a number, got " + n.describe() + " (" + allowed + ")");
  if (!std::isfinite(x)) fail_at(n, path, n.scalar + " is not a finite number (" + allowed + ")");
  return x;
}

double read_positive(const YamlTree& n, const std::string& path, const std::string& unit) {
  const std::string allowed = "a finite number > 0, in " + unit;
  const double x = read_number(n, path, allowed);
  if (!(x > 0)) fail_at(n, path, n.scalar + " is out of range (" + allowed + ")");
  return x;
}

double read_non_negative(const YamlTree& n, const std::string& path, const std::string& unit) {
  const std::string allowed = "a finite number >= 0, in " + unit;
  const double x = read_number(n, path, allowed);
  if (!(x >= 0)) fail_at(n, path, n.scalar + " is out of range (" + allowed + ")");
  return x;
}

int read_int(const YamlTree& n, const std::string& path, const std::string& allowed) {
  int x = 0;
  const std::string& t = n.scalar;
  const auto r = std::from_chars(t.data(), t.data() + t.size(), x);
  if (n.type != Type::Scalar || !n.plain || t.empty() || r.ec != std::errc() || r.ptr != t.data() + t.size())
    fail_at(n, path, "expected an integer, got " + n.describe() + " (" + allowed + ")");
  return x;
}

void expect_map(const YamlTree& n, const std::string& path, const std::string& allowed) {
  if (n.type != Type::Map) fail_at(n, path, "expected a map, got " + n.describe() + " (" + allowed + ")");
}

// The keys each kind takes, after `kind`.
std::vector<std::string> keys_of(VolumeKind k) {
  std::vector<std::string> keys = {"kind"};
  if (k == VolumeKind::Sphere) {
    keys.push_back("distance");
  } else {
    keys.push_back("horizontal");
    keys.push_back("vertical");
    if (k == VolumeKind::WellClear) keys.push_back("tau");
  }
  keys.push_back("min_altitude");
  keys.push_back("persistence");
  return keys;
}

std::string kinds() {
  std::vector<std::string> names;
  for (int i = 0; i < kVolumeKinds; ++i) names.push_back(volume_kind_name(static_cast<VolumeKind>(i)));
  return listing(names);
}

SeparationProfile read_profile(const YamlTree& n, const std::string& name, const std::string& path, int line,
                               int col) {
  SeparationProfile p;
  p.name = name;
  p.origin = n.file + ":" + std::to_string(line) + ":" + std::to_string(col);
  p.counts_as_violation = true;
  try {
    SeparationProfile probe;
    probe.name = name;
    probe.distance_m = probe.vertical_m = 1;
    validate(probe);
  } catch (const std::invalid_argument&) {
    yaml_tree_fail(n.file, line, col, path, "not a profile name (a-z, 0-9 and _, starting with a letter)");
  }
  expect_map(n, path, "a map with kind and the kind's thresholds");
  const auto kind_at = std::find(n.keys.begin(), n.keys.end(), "kind");
  if (kind_at == n.keys.end()) fail_at(n, path, "missing key 'kind' (" + kinds() + ")");
  const YamlTree& kind = n.items[kind_at - n.keys.begin()];
  bool known = false;
  for (int i = 0; i < kVolumeKinds; ++i)
    if (kind.type == Type::Scalar && kind.scalar == volume_kind_name(static_cast<VolumeKind>(i))) {
      p.kind = static_cast<VolumeKind>(i);
      known = true;
    }
  if (!known) fail_at(kind, path + ".kind", "expected a kind, got " + kind.describe() + " (" + kinds() + ")");
  const std::vector<std::string> allowed = keys_of(p.kind);
  for (std::size_t i = 0; i < n.keys.size(); ++i) {
    const std::string& key = n.keys[i];
    const YamlTree& v = n.items[i];
    const std::string at = path + "." + key;
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
      yaml_tree_fail(n.file, n.key_lines[i], n.key_cols[i], at,
                     std::string("unknown key for a ") + volume_kind_name(p.kind) + " profile (" + listing(allowed) + ")");
    if (key == "distance" || key == "horizontal") {
      p.distance_m = read_positive(v, at, "m");
    } else if (key == "vertical") {
      p.vertical_m = read_positive(v, at, "m");
    } else if (key == "tau") {
      p.tau_s = read_non_negative(v, at, "s");
    } else if (key == "min_altitude") {
      p.min_altitude_m = read_number(v, at, "a finite number, in m");
    } else if (key == "persistence") {
      const std::string range = "[m, n], integers with 1 <= m <= n <= " + std::to_string(kMaxPersistenceN);
      if (v.type != Type::Sequence || v.items.size() != 2)
        fail_at(v, at, "expected a list of 2, got " + v.describe() + " (" + range + ")");
      p.persistence_m = read_int(v.items[0], at + "[0]", range);
      p.persistence_n = read_int(v.items[1], at + "[1]", range);
      if (!(p.persistence_n >= 1 && p.persistence_n <= kMaxPersistenceN && p.persistence_m >= 1 &&
            p.persistence_m <= p.persistence_n))
        fail_at(v, at, "[" + v.items[0].scalar + ", " + v.items[1].scalar + "] is out of range (" + range + ")");
    }
  }
  for (const std::string& key : allowed) {
    if (key == "min_altitude" || key == "persistence" || key == "kind") continue;
    if (std::find(n.keys.begin(), n.keys.end(), key) == n.keys.end())
      fail_at(n, path, "missing key '" + key + "' (a " + volume_kind_name(p.kind) + " profile needs " +
                           listing(std::vector<std::string>(allowed.begin() + 1, allowed.end() - 2)) + ")");
  }
  return p;
}

DroneShowCaps read_caps(const YamlTree& n) {
  const std::vector<std::string> allowed = {"max_velocity_xy", "max_velocity_z", "max_velocity_z_up",
                                            "max_acceleration", "max_altitude"};
  expect_map(n, "caps", "a map of " + listing(allowed));
  DroneShowCaps c;
  c.counts_as_violation = true;
  bool up_given = false;
  for (std::size_t i = 0; i < n.keys.size(); ++i) {
    const std::string& key = n.keys[i];
    const YamlTree& v = n.items[i];
    const std::string at = "caps." + key;
    if (key == "max_velocity_xy") {
      c.max_velocity_xy_mps = read_non_negative(v, at, "m/s");
    } else if (key == "max_velocity_z") {
      c.max_velocity_z_down_mps = read_non_negative(v, at, "m/s");
    } else if (key == "max_velocity_z_up") {
      c.max_velocity_z_up_mps = read_non_negative(v, at, "m/s");
      up_given = true;
    } else if (key == "max_acceleration") {
      c.max_acceleration_mps2 = read_non_negative(v, at, "m/s^2");
    } else if (key == "max_altitude") {
      c.max_altitude_m = read_number(v, at, "a finite number, in m");
    } else {
      yaml_tree_fail(n.file, n.key_lines[i], n.key_cols[i], at, "unknown key (" + listing(allowed) + ")");
    }
  }
  // Skybrush: the Z threshold holds both ways unless a separate one is set upwards.
  if (!up_given) c.max_velocity_z_up_mps = c.max_velocity_z_down_mps;
  return c;
}

ProfileFile read_root(const YamlTree& root) {
  expect_map(root, "(root)", "a map with separation and/or caps");
  ProfileFile out;
  if (root.keys.empty()) fail_at(root, "(root)", "nothing to check (separation and/or caps)");
  for (std::size_t i = 0; i < root.keys.size(); ++i) {
    const std::string& key = root.keys[i];
    const YamlTree& v = root.items[i];
    if (key == "separation") {
      expect_map(v, key, "a map from profile names to profiles");
      for (std::size_t k = 0; k < v.keys.size(); ++k)
        out.profiles.push_back(
            read_profile(v.items[k], v.keys[k], key + "." + v.keys[k], v.key_lines[k], v.key_cols[k]));
    } else if (key == "caps") {
      out.caps = read_caps(v);
    } else {
      yaml_tree_fail(root.file, root.key_lines[i], root.key_cols[i], key, "unknown key (separation, caps)");
    }
  }
  return out;
}

}  // namespace

ProfileFile parse_profile_file(const std::string& text, const std::string& name) {
  return read_root(parse_yaml_tree(text, name));
}

ProfileFile load_profile_file(const std::string& path) { return read_root(load_yaml_tree(path)); }

}  // namespace skyherd
