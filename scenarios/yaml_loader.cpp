// Strict reading of scenario YAML and --set overrides, driven by the schema.
// yaml-cpp detects no unknown, missing or duplicate keys and is lenient about
// types, so every node is checked here: keys by iterating each map's pairs,
// scalars by the YAML 1.2 core schema (plain scalars only for numbers and
// bools; 14.0 is not an integer; only true/false are bools).
#include <yaml-cpp/yaml.h>

#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/errors.hpp"
#include "scenarios/checks.hpp"
#include "scenarios/controller_keys.hpp"
#include "scenarios/locations.hpp"
#include "scenarios/scenario_io.hpp"
#include "scenarios/schema.hpp"

namespace skyherd {
namespace {

using schema::Entry;
using schema::Kind;
using schema::Value;

// Where the nodes being read come from: a file, or the value text of the
// override_index-th --set (whose marks are shifted by col_offset columns).
struct Source {
  std::string name;
  int override_index = 0;
  int col_offset = 0;
};

Loc loc_of(const Source& src, const YAML::Mark& mark) {
  const int line = std::max(mark.line, 0), col = std::max(mark.column, 0);
  if (src.override_index > 0) return {"--set", src.override_index, src.col_offset + col + 1};
  return {src.name, line + 1, col + 1};
}

std::string describe(const YAML::Node& n) {
  if (n.IsNull()) return "nothing";
  if (n.IsSequence()) return "a list of " + std::to_string(n.size());
  if (n.IsMap()) return "a map";
  if (n.Tag() == "!") return "the quoted string \"" + n.Scalar() + "\"";
  if (n.Tag() != "?") return "'" + n.Scalar() + "' tagged " + n.Tag();
  return "'" + n.Scalar() + "'";
}

std::string listing(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// ---- scalars ---------------------------------------------------------------

// Number classes of a plain scalar under the YAML 1.2 core schema (decimal only).
enum class Number { None, Integer, Real, Infinite, NaN };

size_t skip_digits(const std::string& t, size_t i) {
  while (i < t.size() && std::isdigit(static_cast<unsigned char>(t[i]))) ++i;
  return i;
}

Number classify(const std::string& t) {
  if (t == ".nan" || t == ".NaN" || t == ".NAN") return Number::NaN;
  size_t i = (!t.empty() && (t[0] == '+' || t[0] == '-')) ? 1 : 0;
  const std::string rest = t.substr(i);
  if (rest == ".inf" || rest == ".Inf" || rest == ".INF") return Number::Infinite;
  const size_t int_end = skip_digits(t, i);
  size_t frac_end = int_end;
  const bool has_dot = int_end < t.size() && t[int_end] == '.';
  if (has_dot) frac_end = skip_digits(t, int_end + 1);
  if (int_end == i && frac_end <= int_end + 1) return Number::None;  // no digit at all
  size_t end = frac_end;
  const bool has_exp = end < t.size() && (t[end] == 'e' || t[end] == 'E');
  if (has_exp) {
    size_t j = end + 1;
    if (j < t.size() && (t[j] == '+' || t[j] == '-')) ++j;
    end = skip_digits(t, j);
    if (end == j) return Number::None;
  }
  if (end != t.size()) return Number::None;
  return has_dot || has_exp ? Number::Real : Number::Integer;
}

// A scalar that may hold a number or a bool: plain, or tagged !!int, !!float
// or !!bool. Quoted scalars ("5", '5') and other tags are strings.
bool is_plain_scalar(const YAML::Node& n) {
  if (!n.IsScalar()) return false;
  const std::string& tag = n.Tag();
  return tag == "?" || tag == "tag:yaml.org,2002:int" || tag == "tag:yaml.org,2002:float" ||
         tag == "tag:yaml.org,2002:bool";
}

std::string without_plus(const std::string& t) {
  return !t.empty() && t[0] == '+' ? t.substr(1) : t;
}

[[noreturn]] void expected(const Loc& at, const std::string& path, const std::string& what,
                           const YAML::Node& n, const std::string& allowed) {
  fail(at, path, "expected " + what + ", got " + describe(n) + " (" + allowed + ")");
}

// Any finite number (integers included).
double read_number(const YAML::Node& n, const std::string& path, const Loc& at,
                   const std::string& allowed) {
  const Number kind = is_plain_scalar(n) ? classify(n.Scalar()) : Number::None;
  if (kind == Number::None) expected(at, path, "a number", n, allowed);
  if (kind == Number::NaN || kind == Number::Infinite)
    fail(at, path, n.Scalar() + " is not a finite number (" + allowed + ")");
  const std::string t = without_plus(n.Scalar());
  double x = 0;
  const auto res = std::from_chars(t.data(), t.data() + t.size(), x);
  if (res.ec != std::errc() || res.ptr != t.data() + t.size() || !std::isfinite(x))
    fail(at, path, n.Scalar() + " is outside the range of a double (" + allowed + ")");
  return x;
}

// A decimal integer; false when it does not fit in T.
template <class T>
bool read_integer(const YAML::Node& n, const std::string& path, const Loc& at,
                  const std::string& allowed, T* out) {
  if (!is_plain_scalar(n) || classify(n.Scalar()) != Number::Integer)
    expected(at, path, "an integer", n, allowed);
  const std::string t = without_plus(n.Scalar());
  const auto res = std::from_chars(t.data(), t.data() + t.size(), *out);
  return res.ec == std::errc() && res.ptr == t.data() + t.size();
}

[[noreturn]] void out_of_range(const Entry& e, const std::string& text, const Loc& at,
                               const std::string& path) {
  fail(at, path, text + " is out of range (" + schema::allowed(e) + ")");
}

Vec3 read_vec3(const YAML::Node& n, const std::string& path, const Loc& at, const Source& src,
               const std::string& allowed) {
  if (!n.IsSequence() || n.size() != 3) expected(at, path, "3 numbers [x, y, z]", n, allowed);
  Vec3 v;
  for (int i = 0; i < 3; ++i) {
    const YAML::Node item = n[i];
    v[i] =
        read_number(item, path + "[" + std::to_string(i) + "]", loc_of(src, item.Mark()), allowed);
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

// ---- maps --------------------------------------------------------------------

// "unknown key" with a suggestion: the closest key of the same map, else the
// same name elsewhere in the schema, else the list of this map's keys.
std::string unknown_key(const std::string& name, const std::vector<std::string>& siblings) {
  const std::string near = schema::closest(name, siblings);
  if (!near.empty()) return "unknown key (did you mean '" + near + "'?)";
  for (const std::string& p : schema::all_paths())
    if (p.substr(p.rfind('.') + 1) == name)  // npos + 1 == 0: a root key
      return "unknown key here (did you mean '" + p + "'?)";
  return "unknown key (keys here: " + listing(siblings) + ")";
}

std::string shown(const std::string& path) { return path.empty() ? "(root)" : path; }

// Calls f(name, key path, value, value location) for each pair of a map,
// rejecting non-scalar, duplicate and unknown keys.
template <class F>
void for_each_key(const YAML::Node& map, const std::string& path, const Loc& at, const Source& src,
                  const std::vector<std::string>& names, F&& f) {
  if (!map.IsMap())
    expected(at, shown(path), "a map", map, "a map with the keys " + listing(names));
  std::map<std::string, Loc> seen;
  for (auto it = map.begin(); it != map.end(); ++it) {
    const Loc key_at = loc_of(src, it->first.Mark());
    if (!it->first.IsScalar())
      fail(key_at, shown(path), "a key is not a name (" + listing(names) + ")");
    const std::string name = it->first.Scalar();
    const std::string full = schema::join(path, name);
    const auto first = seen.find(name);
    if (first != seen.end())
      fail(key_at, full,
           "duplicate key (first given at " + format_loc(first->second) + "; give each key once)");
    seen.emplace(name, key_at);
    if (std::find(names.begin(), names.end(), name) == names.end())
      fail(key_at, full, unknown_key(name, names));
    const YAML::Node value = it->second;
    f(name, full, value, value.IsNull() ? key_at : loc_of(src, value.Mark()));
  }
}

ClusterSpec read_cluster(const YAML::Node& n, const std::string& path, const Loc& at,
                         const Source& src) {
  ClusterSpec c;
  bool has_center = false, has_spread = false;
  for_each_key(
      n, path, at, src, {"center", "spread"},
      [&](const std::string& name, const std::string& full, const YAML::Node& v, const Loc& v_at) {
        if (name == "center") {
          c.center_m = read_vec3(v, full, v_at, src, "3 finite numbers [x, y, z], in m");
          has_center = true;
        } else {
          c.spread_m = read_number(v, full, v_at, "a finite number >= 0, in m");
          if (c.spread_m < 0)
            fail(v_at, full, v.Scalar() + " is out of range (a finite number >= 0, in m)");
          has_spread = true;
        }
      });
  if (!has_center)
    fail(at, path + ".center", "missing required key (3 finite numbers [x, y, z], in m)");
  if (!has_spread) fail(at, path + ".spread", "missing required key (a finite number >= 0, in m)");
  return c;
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
      fail(at, path, "'" + name + "' is not a parameter name (" + schema::allowed(map) + ")");
    ControllerParams params = std::get<ControllerParams>(map.get(*s_));
    params[name] = param_value(map, path, n, at, src);
    (*where_)[path] = at;
    map.set(*s_, params);
  }

  ControllerParam param_value(const Entry& map, const std::string& path, const YAML::Node& n,
                              const Loc& at, const Source& src) {
    const std::string allowed = schema::allowed(map);
    ControllerParam p;
    if (n.IsSequence()) {
      p.type = ControllerParam::Type::NumberList;
      for (size_t i = 0; i < n.size(); ++i) {
        const YAML::Node item = n[i];
        const std::string item_path = path + "[" + std::to_string(i) + "]";
        p.list.push_back(read_number(item, item_path, item.IsNull() ? at : loc_of(src, item.Mark()),
                                     "a list of finite numbers"));
      }
      return p;
    }
    if (!n.IsScalar()) expected(at, path, "a number, integer, true/false, string or list of numbers", n, allowed);
    const Number kind = is_plain_scalar(n) ? classify(n.Scalar()) : Number::None;
    if (kind == Number::Integer) {
      p.type = ControllerParam::Type::Int;
      if (!read_integer(n, path, at, allowed, &p.i))
        fail(at, path, n.Scalar() + " is out of range (an integer from -2^63 to 2^63-1)");
    } else if (kind != Number::None) {
      p.type = ControllerParam::Type::Number;
      p.x = read_number(n, path, at, allowed);
    } else if (is_plain_scalar(n) && (n.Scalar() == "true" || n.Scalar() == "false")) {
      p.type = ControllerParam::Type::Bool;
      p.b = n.Scalar() == "true";
    } else {
      p.type = ControllerParam::Type::String;
      p.s = n.Scalar();
    }
    return p;
  }

  ControllerParams param_map(const Entry& e, const YAML::Node& n, const Loc& at, const Source& src) {
    for_each_key(n, e.path, at, src, param_names(n),
                 [&](const std::string& name, const std::string&, const YAML::Node& v,
                     const Loc& v_at) { param(e, name, v, v_at, src); });
    return std::get<ControllerParams>(e.get(*s_));
  }

  // The names a ParamMap accepts: any given (they are checked one by one).
  static std::vector<std::string> param_names(const YAML::Node& n) {
    std::vector<std::string> names;
    if (n.IsMap())
      for (auto it = n.begin(); it != n.end(); ++it)
        if (it->first.IsScalar()) names.push_back(it->first.Scalar());
    return names;
  }

  Value value(const Entry& e, const YAML::Node& n, const Loc& at, const Source& src) {
    const std::string allowed = schema::allowed(e);
    switch (e.kind) {
      case Kind::Uint: {
        std::uint64_t x = 0;  // from_chars rejects a sign: negatives are out of range
        if (!read_integer(n, e.path, at, allowed, &x)) out_of_range(e, n.Scalar(), at, e.path);
        return x;
      }
      case Kind::Int: {
        std::int64_t x = 0;
        if (!read_integer(n, e.path, at, allowed, &x) ||
            !schema::in_range(e, static_cast<double>(x)))
          out_of_range(e, n.Scalar(), at, e.path);
        return x;
      }
      case Kind::Double: {
        const double x = read_number(n, e.path, at, allowed);
        if (!schema::in_range(e, x)) out_of_range(e, n.Scalar(), at, e.path);
        return x;
      }
      case Kind::Bool:
        if (!is_plain_scalar(n) || (n.Scalar() != "true" && n.Scalar() != "false"))
          expected(at, e.path, "true or false", n, allowed);
        return n.Scalar() == "true";
      case Kind::Enum: {
        const auto v = n.IsScalar() ? schema::choice_value(e, n.Scalar()) : std::nullopt;
        if (!v) fail(at, e.path, describe(n) + " is not allowed (" + allowed + ")");
        return schema::EnumValue{*v};
      }
      case Kind::Vec3:
        return read_vec3(n, e.path, at, src, allowed);
      case Kind::Vec3List:
        return vec3_list(e, n, at, src);
      case Kind::ClusterList:
        return cluster_list(e, n, at, src);
      case Kind::DoubleList:
        return number_list(e, n, at, src);
      case Kind::String:
        if (!n.IsScalar()) expected(at, e.path, "a string", n, allowed);
        return e.file_path ? absolute_path(n.Scalar(), src) : n.Scalar();
      case Kind::ParamMap:
        return param_map(e, n, at, src);
    }
    return {};
  }

  // Each element a finite number in the row's range; errors name "path[i]"
  // and point at the element.
  std::vector<double> number_list(const Entry& e, const YAML::Node& n, const Loc& at,
                                  const Source& src) {
    const std::string allowed = schema::allowed(e);
    if (!n.IsSequence()) expected(at, e.path, "a list", n, allowed);
    if (e.non_empty && n.size() == 0) fail(at, e.path, "the list is empty (" + allowed + ")");
    std::vector<double> out;
    for (size_t i = 0; i < n.size(); ++i) {
      const YAML::Node item = n[i];
      const std::string path = e.path + "[" + std::to_string(i) + "]";
      const Loc item_at = item.IsNull() ? at : loc_of(src, item.Mark());
      (*where_)[path] = item_at;
      const double x = read_number(item, path, item_at, allowed);
      if (!schema::in_range(e, x)) out_of_range(e, item.Scalar(), item_at, path);
      out.push_back(x);
    }
    return out;
  }

  std::vector<Vec3> vec3_list(const Entry& e, const YAML::Node& n, const Loc& at,
                              const Source& src) {
    if (!n.IsSequence()) expected(at, e.path, "a list", n, schema::allowed(e));
    std::vector<Vec3> out;
    for (size_t i = 0; i < n.size(); ++i) {
      const YAML::Node item = n[i];
      const std::string path = e.path + "[" + std::to_string(i) + "]";
      const Loc item_at = item.IsNull() ? at : loc_of(src, item.Mark());
      (*where_)[path] = item_at;
      out.push_back(read_vec3(item, path, item_at, src, "3 finite numbers [x, y, z], in m"));
    }
    return out;
  }

  std::vector<ClusterSpec> cluster_list(const Entry& e, const YAML::Node& n, const Loc& at,
                                        const Source& src) {
    if (!n.IsSequence()) expected(at, e.path, "a list", n, schema::allowed(e));
    if (e.non_empty && n.size() == 0)
      fail(at, e.path, "the list is empty (" + schema::allowed(e) + ")");
    std::vector<ClusterSpec> out;
    for (size_t i = 0; i < n.size(); ++i) {
      const YAML::Node item = n[i];
      const Loc item_at = item.IsNull() ? at : loc_of(src, item.Mark());
      out.push_back(read_cluster(item, e.path + "[" + std::to_string(i) + "]", item_at, src));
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
  return listing(names);
}

YAML::Node load_root(const std::string& text, const Source& src) {
  std::vector<YAML::Node> docs;
  try {
    docs = YAML::LoadAll(text);
  } catch (const YAML::ParserException& e) {
    fail(loc_of(src, e.mark), "(yaml)", "syntax error: " + e.msg + " (valid YAML)");
  } catch (const YAML::Exception& e) {
    fail(loc_of(src, e.mark), "(yaml)", "cannot read: " + e.msg + " (valid YAML)");
  }
  if (docs.empty() || docs[0].IsNull())
    fail({src.name, 1, 1}, "(root)",
         "the document is empty (a map with at least the keys " + required_sections() + ")");
  if (docs.size() > 1)
    fail(loc_of(src, docs[1].Mark()), "(root)",
         "more than one YAML document (one scenario per file)");
  return docs[0];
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
    fail(start, trim(text).empty() ? "(override)" : trim(text),
         "not an override (key.path=value, e.g. sheep.count=30)");
  const std::string path = trim(text.substr(0, eq));
  if (path.empty()) fail(start, "(override)", "no key before '=' (key.path=value, e.g. seed=3)");
  std::string param;
  if (!schema::find(path) && !schema::is_section(path) && !schema::param_map_of(path, &param)) {
    const std::string near = schema::closest(path, schema::all_paths());
    fail(start, path,
         "unknown key (" +
             (near.empty() ? "the keys are listed in docs/scenario_format.md"
                           : "did you mean '" + near + "'?") +
             ")");
  }
  const Source src{"--set", index, static_cast<int>(eq) + 1};
  YAML::Node node;
  try {
    node = YAML::Load(text.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    fail(loc_of(src, e.mark), path,
         "cannot parse the value: " + e.msg + " (a YAML scalar, [list] or {map})");
  }
  reader->key(path, node,
              node.IsNull() ? Loc{"--set", index, src.col_offset + 1} : loc_of(src, node.Mark()),
              src);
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
  std::ifstream in(path, std::ios::binary);
  if (!in)
    fail({path, 1, 1}, "(file)",
         std::string("cannot open: ") + std::strerror(errno) + " (a readable YAML file)");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_scenario(text.str(), path, overrides);
}

}  // namespace skyherd
