// Strict reading of scenario YAML and --set overrides, driven by the schema
// (the node-level checks are scenarios/yaml_read.hpp's): keys by iterating
// each map's pairs, scalars by the YAML 1.2 core schema (plain scalars only
// for numbers and bools; 14.0 is not an integer; only true/false are bools).
#include <algorithm>
#include <filesystem>
#include <cctype>
#include <map>

#include "core/errors.hpp"
#include "core/number_parse.hpp"
#include "scenarios/checks.hpp"
#include "scenarios/controller_keys.hpp"
#include "scenarios/locations.hpp"
#include "scenarios/scenario_io.hpp"
#include "scenarios/schema.hpp"
#include "scenarios/yaml_read.hpp"

namespace skyherd {
namespace {

using schema::Entry;
using schema::Kind;
using schema::Value;
using yaml::Source;

// A position: every coordinate within schema::kCoordinate (or the row's
// own range: a wind velocity).
Vec3 read_vec3(const YAML::Node& n, const std::string& path, const Loc& at, const Source& src,
               const std::string& allowed, const schema::Range& range = schema::kCoordinate) {
  if (!n.IsSequence() || n.size() != 3) yaml::expected(at, path, "3 numbers [x, y, z]", n, allowed);
  Vec3 v;
  int i = 0;
  for (const yaml::Item& item : yaml::items_of(n, path, at, src, allowed)) {
    v[i] = yaml::read_number(item.value, item.path, item.at, allowed);
    if (!schema::in_range(range, v[i]))
      yaml::out_of_range(item.value, item.path, item.at, allowed);
    ++i;
  }
  return v;
}

// A file path as given in src: relative to a scenario file's folder, or for
// an override to the current directory; absolute and normalised ("" stays).
std::string absolute_path(const std::string& path, const Source& src) {
  if (path.empty()) return path;
  std::filesystem::path p(path);
  if (p.is_relative() && src.override_index == 0) p = std::filesystem::path(src.name).parent_path() / p;
  return std::filesystem::absolute(p).lexically_normal().string();
}

// "unknown key" with a suggestion: the closest key of the same map, else the
// same name elsewhere in the schema, else the list of this map's keys.
[[noreturn]] void unknown_key(const Loc& at, const std::string& path, const std::string& name,
                              const std::vector<std::string>& siblings) {
  const std::string near = schema::closest(name, siblings);
  if (!near.empty()) fail(at, path, "unknown key", "did you mean '" + near + "'?");
  for (const std::string& p : schema::all_paths())
    if (p.substr(p.rfind('.') + 1) == name)  // npos + 1 == 0: a root key
      fail(at, path, "unknown key here", "did you mean '" + p + "'?");
  fail(at, path, "unknown key", "keys here: " + yaml::listing(siblings));
}

// Calls f(name, key path, value, value location) for each pair of a map,
// rejecting non-scalar, duplicate and unknown keys and wrong tags.
template <class F>
void for_each_key(const YAML::Node& map, const std::string& path, const Loc& at, const Source& src,
                  const std::vector<std::string>& names, F&& f) {
  yaml::for_each_pair(map, path, at, src, "a map with the keys " + yaml::listing(names),
                      [&](const yaml::Pair& p) {
                        if (std::find(names.begin(), names.end(), p.name) == names.end())
                          unknown_key(p.key_at, p.path, p.name, names);
                        yaml::check_tag(p.value, p.value_at, p.path);
                        f(p.name, p.path, p.value, p.value_at);
                      });
}

ClusterSpec read_cluster(const YAML::Node& n, const std::string& path, const Loc& at,
                         const Source& src) {
  const std::string center_allowed = schema::allowed_point("m");
  const std::string spread_allowed = schema::allowed_length(schema::kSpread);
  ClusterSpec c;
  bool has_center = false, has_spread = false;
  for_each_key(
      n, path, at, src, {"center", "spread"},
      [&](const std::string& name, const std::string& full, const YAML::Node& v, const Loc& v_at) {
        if (name == "center") {
          c.center_m = read_vec3(v, full, v_at, src, center_allowed);
          has_center = true;
        } else {
          c.spread_m = yaml::read_number(v, full, v_at, spread_allowed);
          if (!schema::in_range(schema::kSpread, c.spread_m))
            yaml::out_of_range(v, full, v_at, spread_allowed);
          has_spread = true;
        }
      });
  if (!has_center) fail(at, path + ".center", "missing required key", center_allowed);
  if (!has_spread) fail(at, path + ".spread", "missing required key", spread_allowed);
  return c;
}

// ---- obstacles (issue 14, docs/world.md) ------------------------------------------

// A name events.csv and the resolved file can hold as they are.
bool valid_obstacle_name(const std::string& name) {
  if (name.empty() || name.size() > 64) return false;
  if (!std::isalpha(static_cast<unsigned char>(name[0])) && name[0] != '_') return false;
  for (const char c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-' && c != '.')
      return false;
  return true;
}

// The keys of each obstacle type, required ones first; yaw is optional.
struct ObstacleKeys {
  const char* type;
  ObstacleKind kind;
  std::vector<std::string> keys;
};
const std::vector<ObstacleKeys>& obstacle_types() {
  static const std::vector<ObstacleKeys> types = {
      {"box", ObstacleKind::Box, {"center", "half_extents", "yaw"}},
      {"cylinder", ObstacleKind::Cylinder, {"base", "radius", "height"}},
      {"sphere", ObstacleKind::Sphere, {"center", "radius"}}};
  return types;
}

// One entry of `obstacles:`; errors name "obstacles[k].key" and point at it.
ObstacleSpec read_obstacle(const YAML::Node& n, const std::string& path, const Loc& at,
                           const Source& src, Locations* where) {
  const std::vector<std::string> names = {"name",   "type",   "center", "base",
                                          "half_extents", "yaw", "radius", "height"};
  struct Given {
    YAML::Node value;
    Loc at;
  };
  std::map<std::string, Given> given;
  for_each_key(n, path, at, src, names,
               [&](const std::string& name, const std::string& full, const YAML::Node& v,
                   const Loc& v_at) {
                 given[name] = Given{v, v_at};
                 (*where)[full] = v_at;
               });
  const std::string type_allowed = "one of: box, cylinder, sphere";
  if (!given.count("type")) fail(at, path + ".type", "missing required key", type_allowed);
  const Given& type = given.at("type");
  const ObstacleKeys* kind = nullptr;
  for (const ObstacleKeys& t : obstacle_types())
    if (type.value.IsScalar() && type.value.Scalar() == t.type) kind = &t;
  if (!kind) fail(type.at, path + ".type", yaml::describe(type.value) + " is not allowed", type_allowed);
  const std::string keys_text = "keys of a " + std::string(kind->type) + ": name, type, " +
                                yaml::listing(kind->keys);
  for (const auto& [name, g] : given)
    if (name != "name" && name != "type" &&
        std::find(kind->keys.begin(), kind->keys.end(), name) == kind->keys.end())
      fail(g.at, path + "." + name, "not a key of a " + std::string(kind->type), keys_text);
  for (const std::string& k : kind->keys)
    if (k != "yaw" && !given.count(k))
      fail(at, path + "." + k, "missing required key", keys_text);

  const schema::Range size{0, true, schema::kMaxLength_m, false};  // (0, 1e6] m
  const std::string size_allowed = "a finite number > 0 and <= 1000000, in m";
  auto length = [&](const std::string& k) {
    const Given& g = given.at(k);
    const double x = yaml::read_number(g.value, path + "." + k, g.at, size_allowed);
    if (!schema::in_range(size, x)) yaml::out_of_range(g.value, path + "." + k, g.at, size_allowed);
    return x;
  };
  ObstacleSpec o;
  o.kind = kind->kind;
  if (given.count("name")) {
    const Given& g = given.at("name");
    const std::string name_allowed =
        "a unique name of letters, digits, '_', '-' and '.', starting with a letter or '_', "
        "at most 64 characters";
    if (!g.value.IsScalar() || !valid_obstacle_name(g.value.Scalar()))
      fail(g.at, path + ".name", yaml::describe(g.value) + " is not allowed", name_allowed);
    o.name = g.value.Scalar();
  }
  const std::string centre_key = o.kind == ObstacleKind::Cylinder ? "base" : "center";
  o.center_m = read_vec3(given.at(centre_key).value, path + "." + centre_key,
                         given.at(centre_key).at, src, schema::allowed_point("m"));
  if (o.kind == ObstacleKind::Box) {
    const Given& g = given.at("half_extents");
    const std::string allowed = "3 finite numbers [hx, hy, hz], each > 0 and <= 1000000, in m";
    if (!g.value.IsSequence() || g.value.size() != 3)
      yaml::expected(g.at, path + ".half_extents", "3 numbers [hx, hy, hz]", g.value, allowed);
    int a = 0;
    for (const yaml::Item& item : yaml::items_of(g.value, path + ".half_extents", g.at, src, allowed)) {
      o.half_extents_m[a] = yaml::read_number(item.value, item.path, item.at, allowed);
      if (!schema::in_range(size, o.half_extents_m[a]))
        yaml::out_of_range(item.value, item.path, item.at, allowed);
      ++a;
    }
    if (given.count("yaw")) {
      const Given& y = given.at("yaw");
      const std::string allowed_yaw = "a finite number from -360 to 360, in deg";
      o.yaw_deg = yaml::read_number(y.value, path + ".yaw", y.at, allowed_yaw);
      if (!schema::in_range(schema::Range{-360, false, 360, false}, o.yaw_deg))
        yaml::out_of_range(y.value, path + ".yaw", y.at, allowed_yaw);
    }
  } else {
    o.radius_m = length("radius");
    if (o.kind == ObstacleKind::Cylinder) o.height_m = length("height");
  }
  return o;
}

// ---- the reader ----------------------------------------------------------------

class Reader {
 public:
  Reader(Scenario* s, Locations* where) : s_(s), where_(where) {}

  // A map of keys at `path` ("" the root). Sections keep their first location.
  void section(const YAML::Node& map, const std::string& path, const Loc& at, const Source& src) {
    where_->emplace(path, at);
    for_each_key(map, path, at, src, schema::child_names(path),
                 [&](const std::string&, const std::string& full, const YAML::Node& v,
                     const Loc& v_at) { key(full, v, v_at, src); });
  }

  // A key of the schema: a leaf, a section, or one parameter of a ParamMap
  // ("navigator.python.params.gain", from an override).
  void key(const std::string& path, const YAML::Node& n, const Loc& at, const Source& src) {
    yaml::check_tag(n, at, path);
    const Entry* e = schema::find(path);
    std::string name;
    if (!e) {
      if (const Entry* map = schema::param_map_of(path, &name)) return param(*map, name, n, at, src);
      return section(n, path, at, src);
    }
    (*where_)[path] = at;
    e->set(*s_, value(*e, n, at, src));
  }

 private:
  // One controller parameter, merged into its map (an override replaces one
  // value and keeps the others).
  void param(const Entry& map, const std::string& name, const YAML::Node& n, const Loc& at,
             const Source& src) {
    const std::string path = schema::join(map.path, name);
    if (!schema::is_param_name(name))
      fail(at, path, "'" + name + "' is not a parameter name", schema::allowed(map));
    ControllerParams params = std::get<ControllerParams>(map.get(*s_));
    params[name] = param_value(map, path, n, at, src);
    (*where_)[path] = at;
    where_->emplace(map.path, at);  // the map is given (finish_scenario defaults only absent keys)
    map.set(*s_, params);
  }

  // A parameter's value by its YAML spelling: an integer, a real, true/false,
  // a list of numbers, else a string.
  ControllerParam param_value(const Entry& map, const std::string& path, const YAML::Node& n,
                              const Loc& at, const Source& src) {
    const std::string allowed = schema::allowed(map);
    ControllerParam p;
    if (n.IsSequence()) {
      p.type = ControllerParam::Type::NumberList;
      for (const yaml::Item& item : yaml::items_of(n, path, at, src, "a list of finite numbers"))
        p.list.push_back(yaml::read_number(item.value, item.path, item.at, "a list of finite numbers"));
      return p;
    }
    if (!n.IsScalar())
      yaml::expected(at, path, "a number, integer, true/false, string or list of numbers", n, allowed);
    const NumberSyntax kind =
        yaml::is_plain_scalar(n) ? number_syntax(n.Scalar()) : NumberSyntax::None;
    if (kind == NumberSyntax::Integer) {
      p.type = ControllerParam::Type::Int;
      p.i = yaml::read_int(n, path, at, "an integer from -2^63 to 2^63-1");
    } else if (kind != NumberSyntax::None) {
      p.type = ControllerParam::Type::Number;
      p.x = yaml::read_number(n, path, at, allowed);
    } else if (yaml::is_plain_scalar(n) && (n.Scalar() == "true" || n.Scalar() == "false")) {
      p.type = ControllerParam::Type::Bool;
      p.b = n.Scalar() == "true";
    } else {
      p.type = ControllerParam::Type::String;
      p.s = n.Scalar();
    }
    return p;
  }

  ControllerParams param_map(const Entry& e, const YAML::Node& n, const Loc& at, const Source& src) {
    yaml::for_each_pair(n, e.path, at, src, schema::allowed(e), [&](const yaml::Pair& p) {
      if (!schema::is_param_name(p.name))
        fail(p.key_at, p.path, "'" + p.name + "' is not a parameter name", schema::allowed(e));
      yaml::check_tag(p.value, p.value_at, p.path);
      param(e, p.name, p.value, p.value_at, src);
    });
    return std::get<ControllerParams>(e.get(*s_));
  }

  Value value(const Entry& e, const YAML::Node& n, const Loc& at, const Source& src) {
    const std::string allowed = schema::allowed(e);
    switch (e.kind) {
      case Kind::Uint:
        return yaml::read_uint(n, e.path, at, allowed);
      case Kind::Int: {
        const std::int64_t x = yaml::read_int(n, e.path, at, allowed);
        if (!schema::in_range(e, static_cast<double>(x))) yaml::out_of_range(n, e.path, at, allowed);
        return x;
      }
      case Kind::Double: {
        const double x = yaml::read_number(n, e.path, at, allowed);
        if (!schema::in_range(e, x)) yaml::out_of_range(n, e.path, at, allowed);
        return x;
      }
      case Kind::Bool:
        return yaml::read_bool(n, e.path, at);
      case Kind::Enum: {
        const auto v = n.IsScalar() ? schema::choice_value(e, n.Scalar()) : std::nullopt;
        if (!v) fail(at, e.path, yaml::describe(n) + " is not allowed", allowed);
        return schema::EnumValue{*v};
      }
      case Kind::Vec3:
        return read_vec3(n, e.path, at, src, allowed, schema::vec3_range(e));
      case Kind::Vec3List:
        return vec3_list(e, n, at, src);
      case Kind::ClusterList:
        return cluster_list(e, n, at, src);
      case Kind::DoubleList:
        return number_list(e, n, at, src);
      case Kind::String:
        if (!n.IsScalar()) yaml::expected(at, e.path, "a string", n, allowed);
        return e.file_path ? absolute_path(n.Scalar(), src) : n.Scalar();
      case Kind::ParamMap:
        return param_map(e, n, at, src);
      case Kind::ObstacleList:
        return obstacle_list(e, n, at, src);
    }
    return {};
  }

  void check_length(const Entry& e, const YAML::Node& n, const Loc& at) {
    if (e.non_empty && n.size() == 0) fail(at, e.path, "the list is empty", schema::allowed(e));
  }

  // Each element a finite number in the row's range; errors name "path[i]"
  // and point at the element.
  std::vector<double> number_list(const Entry& e, const YAML::Node& n, const Loc& at,
                                  const Source& src) {
    const std::string allowed = schema::allowed(e);
    if (!n.IsSequence()) yaml::expected(at, e.path, "a list", n, allowed);
    check_length(e, n, at);
    std::vector<double> out;
    for (const yaml::Item& item : yaml::items_of(n, e.path, at, src, allowed)) {
      (*where_)[item.path] = item.at;
      const double x = yaml::read_number(item.value, item.path, item.at, allowed);
      if (!schema::in_range(e, x)) yaml::out_of_range(item.value, item.path, item.at, allowed);
      out.push_back(x);
    }
    return out;
  }

  std::vector<Vec3> vec3_list(const Entry& e, const YAML::Node& n, const Loc& at,
                              const Source& src) {
    if (!n.IsSequence()) yaml::expected(at, e.path, "a list", n, schema::allowed(e));
    check_length(e, n, at);
    std::vector<Vec3> out;
    for (const yaml::Item& item : yaml::items_of(n, e.path, at, src, schema::allowed(e))) {
      (*where_)[item.path] = item.at;
      out.push_back(read_vec3(item.value, item.path, item.at, src, schema::allowed_point(e.unit)));
    }
    return out;
  }

  std::vector<ClusterSpec> cluster_list(const Entry& e, const YAML::Node& n, const Loc& at,
                                        const Source& src) {
    if (!n.IsSequence()) yaml::expected(at, e.path, "a list", n, schema::allowed(e));
    check_length(e, n, at);
    std::vector<ClusterSpec> out;
    for (const yaml::Item& item : yaml::items_of(n, e.path, at, src, schema::allowed(e)))
      out.push_back(read_cluster(item.value, item.path, item.at, src));
    return out;
  }

  // Names unique; an unnamed obstacle is "obstacle<k>" in the outputs.
  std::vector<ObstacleSpec> obstacle_list(const Entry& e, const YAML::Node& n, const Loc& at,
                                          const Source& src) {
    if (!n.IsSequence()) yaml::expected(at, e.path, "a list", n, schema::allowed(e));
    std::vector<ObstacleSpec> out;
    for (const yaml::Item& item : yaml::items_of(n, e.path, at, src, schema::allowed(e))) {
      (*where_)[item.path] = item.at;
      out.push_back(read_obstacle(item.value, item.path, item.at, src, where_));
      for (size_t k = 0; k + 1 < out.size(); ++k)
        if (!out.back().name.empty() && out[k].name == out.back().name)
          fail(locate(*where_, item.path + ".name"), item.path + ".name",
               "'" + out.back().name + "' is already the name of " + e.path + "[" +
                   std::to_string(k) + "]",
               "a unique name");
    }
    return out;
  }

  Scenario* s_;
  Locations* where_;
};

// ---- documents and overrides ------------------------------------------------------

std::string required_sections() {
  std::vector<std::string> names;
  for (const Entry& e : schema::entries()) {
    const std::string top = e.path.substr(0, e.path.find('.'));
    if (e.required() && !e.conditional() &&
        std::find(names.begin(), names.end(), top) == names.end())
      names.push_back(top);
  }
  return yaml::listing(names);
}

YAML::Node load_root(const std::string& text, const Source& src) {
  yaml::DocumentRules rules;
  rules.one_document = "one scenario per file";
  const YAML::Node root = yaml::load_one_document(text, src, rules);
  if (root.IsNull())
    fail({src.name, 1, 1}, "(root)", "the document is empty",
         "a map with at least the keys " + required_sections());
  return root;
}

std::string trim(const std::string& s) {
  const size_t b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

// "key.path=value", applied to a leaf (any value) or a section (a map merged in).
void apply_override(const std::string& text, int index, Reader* reader) {
  const Loc start{"--set", index, 1};
  const size_t eq = text.find('=');
  if (eq == std::string::npos)
    fail(start, trim(text).empty() ? "(override)" : trim(text), "not an override",
         "key.path=value, e.g. sheep.count=30");
  const std::string path = trim(text.substr(0, eq));
  if (path.empty()) fail(start, "(override)", "no key before '='", "key.path=value, e.g. seed=3");
  std::string param;
  const schema::Entry* param_map = schema::find(path) ? nullptr : schema::param_map_of(path, &param);
  if (param_map && !schema::is_param_name(param))
    fail(start, path, "'" + param + "' is not a parameter name", schema::allowed(*param_map));
  if (!schema::find(path) && !schema::is_section(path) && !param_map) {
    const std::string near = schema::closest(path, schema::all_paths());
    fail(start, path, "unknown key",
         near.empty() ? "the keys are listed in docs/scenario_format.md"
                      : "did you mean '" + near + "'?");
  }
  const Source src{"--set", index, static_cast<int>(eq) + 1};
  yaml::DocumentRules rules;
  rules.key = path;
  rules.syntax_prefix = "cannot parse the value: ";
  rules.allowed = "a YAML scalar, [list] or {map}";
  rules.one_document = "one value: a YAML scalar, [list] or {map}";
  const YAML::Node node = yaml::load_one_document(text.substr(eq + 1), src, rules);
  reader->key(path, node, yaml::loc_of(src, node, Loc{"--set", index, src.col_offset + 1}), src);
}

}  // namespace

Scenario parse_scenario(const std::string& yaml_text, const std::string& name,
                        const std::vector<std::string>& overrides) {
  Scenario s;
  Locations where;
  Reader reader(&s, &where);
  const Source file{name};
  reader.section(load_root(yaml_text, file), "", Loc{name, 1, 1}, file);
  for (size_t i = 0; i < overrides.size(); ++i)
    apply_override(overrides[i], static_cast<int>(i) + 1, &reader);
  finish_scenario(&s, where);
  check_controller_keys(s, where);
  s.source_path = name;
  return s;
}

Scenario load_scenario(const std::string& path, const std::vector<std::string>& overrides) {
  const std::string text = yaml::read_input_file(path, Loc{path, 1, 1}, "(file)", "a readable YAML file");
  return parse_scenario(text, path, overrides);
}

}  // namespace skyherd
