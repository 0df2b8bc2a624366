// Strict reading of sweep files (scenarios/sweep_io.hpp). Messages follow the
// scenario loader's: "FILE:LINE:COL: key.path: what is wrong (what is allowed)".
#include "scenarios/sweep_io.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "core/errors.hpp"
#include "core/rng.hpp"
#include "scenarios/locations.hpp"
#include "scenarios/scenario_io.hpp"
#include "scenarios/schema.hpp"

namespace fs = std::filesystem;

namespace skyherd {

std::uint64_t fnv1a64(const std::string& s) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const unsigned char c : s) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

namespace {

const std::vector<std::string> kSweepKeys = {"name",         "base",        "seed",
                                             "seeds",        "axes",        "set",
                                             "common_seeds", "trajectories", "wall_limit_s"};

Loc loc_of(const std::string& file, const YAML::Mark& m) {
  return {file, std::max(m.line, 0) + 1, std::max(m.column, 0) + 1};
}

std::string describe(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "nothing";
  if (n.IsSequence()) return "a list of " + std::to_string(n.size());
  if (n.IsMap()) return "a map";
  if (n.Tag() == "!") return "the quoted string \"" + n.Scalar() + "\"";
  return "'" + n.Scalar() + "'";
}

std::string listing(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

bool plain(const YAML::Node& n) {
  if (!n.IsScalar()) return false;
  const std::string& t = n.Tag();
  return t == "?" || t == "tag:yaml.org,2002:int" || t == "tag:yaml.org,2002:float" ||
         t == "tag:yaml.org,2002:bool";
}

[[noreturn]] void expected(const Loc& at, const std::string& path, const std::string& what,
                           const YAML::Node& n, const std::string& allowed) {
  fail(at, path, "expected " + what + ", got " + describe(n) + " (" + allowed + ")");
}

std::uint64_t read_uint(const YAML::Node& n, const Loc& at, const std::string& path,
                        const std::string& allowed) {
  std::string t = plain(n) ? n.Scalar() : "";
  if (!t.empty() && t[0] == '+') t.erase(0, 1);
  const bool digits = !t.empty() && std::all_of(t.begin(), t.end(), [](char c) {
    return std::isdigit(static_cast<unsigned char>(c));
  });
  if (!digits) {
    if (plain(n) && !n.Scalar().empty() && n.Scalar()[0] == '-' &&
        std::all_of(n.Scalar().begin() + 1, n.Scalar().end(),
                    [](char c) { return std::isdigit(static_cast<unsigned char>(c)); }))
      fail(at, path, n.Scalar() + " is out of range (" + allowed + ")");
    expected(at, path, "an integer", n, allowed);
  }
  std::uint64_t x = 0;
  const auto r = std::from_chars(t.data(), t.data() + t.size(), x);
  if (r.ec != std::errc() || r.ptr != t.data() + t.size())
    fail(at, path, n.Scalar() + " is out of range (" + allowed + ")");
  return x;
}

double read_positive(const YAML::Node& n, const Loc& at, const std::string& path,
                     const std::string& allowed) {
  std::string t = plain(n) ? n.Scalar() : "";
  if (!t.empty() && t[0] == '+') t.erase(0, 1);
  double x = 0;
  const auto r = std::from_chars(t.data(), t.data() + t.size(), x);
  if (t.empty() || r.ec != std::errc() || r.ptr != t.data() + t.size())
    expected(at, path, "a number", n, allowed);
  if (!std::isfinite(x) || x <= 0) fail(at, path, n.Scalar() + " is out of range (" + allowed + ")");
  return x;
}

bool read_bool(const YAML::Node& n, const Loc& at, const std::string& path) {
  if (!plain(n) || (n.Scalar() != "true" && n.Scalar() != "false"))
    expected(at, path, "true or false", n, "true or false");
  return n.Scalar() == "true";
}

std::string read_string(const YAML::Node& n, const Loc& at, const std::string& path,
                        const std::string& allowed) {
  if (!n.IsScalar() || n.Scalar().empty()) expected(at, path, "a string", n, allowed);
  return n.Scalar();
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out + "\"";
}

// A value as flow YAML that reads back the same: quoted scalars stay quoted
// ("5" stays a string), lists and maps in flow style.
std::string flow_text(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "null";
  if (n.IsScalar()) return n.Tag() == "!" ? quoted(n.Scalar()) : n.Scalar();
  std::string out;
  if (n.IsSequence()) {
    for (const YAML::Node& item : n) out += (out.empty() ? "" : ", ") + flow_text(item);
    return "[" + out + "]";
  }
  for (auto it = n.begin(); it != n.end(); ++it)
    out += (out.empty() ? "" : ", ") + flow_text(it->first) + ": " + flow_text(it->second);
  return "{" + out + "}";
}

// Pairs of a map in file order, rejecting non-scalar and duplicate keys.
struct Pair {
  std::string name;
  YAML::Node value;
  Loc key_at;
  Loc value_at;
};

std::vector<Pair> pairs_of(const YAML::Node& map, const std::string& file, const std::string& path,
                           const Loc& at, const std::string& allowed) {
  if (!map.IsMap()) expected(at, path.empty() ? "(root)" : path, "a map", map, allowed);
  std::vector<Pair> out;
  std::map<std::string, Loc> seen;
  for (auto it = map.begin(); it != map.end(); ++it) {
    const Loc key_at = loc_of(file, it->first.Mark());
    const std::string shown = path.empty() ? "(root)" : path;
    if (!it->first.IsScalar()) fail(key_at, shown, "a key is not a name (" + allowed + ")");
    const std::string name = it->first.Scalar();
    const std::string full = path.empty() ? name : path + "." + name;
    const auto first = seen.find(name);
    if (first != seen.end())
      fail(key_at, full,
           "duplicate key (first given at " + format_loc(first->second) + "; give each key once)");
    seen.emplace(name, key_at);
    const YAML::Node v = it->second;
    out.push_back({name, v, key_at, v.IsNull() ? key_at : loc_of(file, v.Mark())});
  }
  return out;
}

YAML::Node load_root(const std::string& text, const std::string& file) {
  std::vector<YAML::Node> docs;
  try {
    docs = YAML::LoadAll(text);
  } catch (const YAML::ParserException& e) {
    fail(loc_of(file, e.mark), "(yaml)", "syntax error: " + e.msg + " (valid YAML)");
  } catch (const YAML::Exception& e) {
    fail(loc_of(file, e.mark), "(yaml)", "cannot read: " + e.msg + " (valid YAML)");
  }
  if (docs.empty() || docs[0].IsNull())
    fail({file, 1, 1}, "(root)", "the document is empty (a map with at least the key base)");
  if (docs.size() > 1)
    fail(loc_of(file, docs[1].Mark()), "(root)",
         "more than one YAML document (one sweep per file)");
  return docs[0];
}

bool is_scenario_key(const std::string& path) {
  std::string param;  // navigator.python.params.NAME: one parameter of a controller
  return !path.empty() && (schema::find(path) != nullptr || schema::is_section(path) ||
                           schema::param_map_of(path, &param) != nullptr);
}

void check_scenario_key(const std::string& key, const Loc& at, const std::string& section) {
  const std::string path = section + "." + key;
  if (key == "seed")
    fail(at, path,
         "the seed is set by the sweep (use the sweep keys seed: and seeds: instead)");
  if (!is_scenario_key(key)) {
    const std::string near = schema::closest(key, schema::all_paths());
    fail(at, path,
         "not a scenario key (" +
             (near.empty() ? "a dotted scenario key path, listed in docs/scenario_format.md"
                           : "did you mean '" + near + "'?") +
             ")");
  }
}

// Splits "--set:K:C: rest" into K and rest; false for other messages.
bool split_override_message(const std::string& msg, int* index, std::string* rest) {
  const std::string prefix = "--set:";
  if (msg.compare(0, prefix.size(), prefix) != 0) return false;
  size_t i = prefix.size();
  int k = 0;
  const auto r1 = std::from_chars(msg.data() + i, msg.data() + msg.size(), k);
  if (r1.ec != std::errc() || r1.ptr == msg.data() + i) return false;
  i = static_cast<size_t>(r1.ptr - msg.data());
  if (i >= msg.size() || msg[i] != ':') return false;
  int col = 0;
  const auto r2 = std::from_chars(msg.data() + i + 1, msg.data() + msg.size(), col);
  if (r2.ec != std::errc()) return false;
  i = static_cast<size_t>(r2.ptr - msg.data());
  if (msg.compare(i, 2, ": ") != 0) return false;
  *index = k;
  *rest = msg.substr(i + 2);
  return true;
}

// Where an override came from in the sweep file, for its messages.
struct Target {
  std::string key;    // scenario key path, "sheep.count"
  std::string label;  // sweep key path, "axes.sheep.count[2]"
  Loc at;
};

// Loads the base with `overrides`. A problem located at override K (a
// "--set:K:C:" message) is reported at targets[K-1] when given; any other
// problem at `fallback`, with the scenario's own message.
void check_with_base(const Sweep& sw, const std::vector<std::string>& overrides,
                     const std::vector<const Target*>& targets, const Target& fallback) {
  try {
    parse_scenario(sw.base_text, sw.base_path, overrides);
  } catch (const InputError& e) {
    const std::string msg = e.what();
    int index = 0;
    std::string rest;
    if (split_override_message(msg, &index, &rest) && index >= 1 &&
        index <= static_cast<int>(targets.size()) && targets[index - 1]) {
      const Target& t = *targets[index - 1];
      // "sheep.count: -5 is out of range (...)" -> "axes.sheep.count[2]: -5 is out of range (...)"
      if (rest.compare(0, t.key.size() + 2, t.key + ": ") == 0) fail(t.at, t.label, rest.substr(t.key.size() + 2));
      throw InputError(format_loc(t.at) + ": " + t.label + ": " + rest);
    }
    throw InputError(format_loc(fallback.at) + ": " + fallback.label +
                     ": this value does not give a valid scenario with the base: " + msg);
  }
}

std::string stem_of(const std::string& path) {
  const std::string s = fs::path(path).stem().string();
  return s.empty() ? "sweep" : s;
}

}  // namespace

Sweep parse_sweep(const std::string& yaml_text, const std::string& file) {
  Sweep sw;
  sw.path = file;
  sw.name = stem_of(file);
  const YAML::Node root = load_root(yaml_text, file);
  const Loc root_at{file, 1, 1};
  bool has_base = false;
  Loc base_at = root_at;
  struct Value {
    std::string text;
    Loc at;
  };
  std::vector<std::vector<Value>> axis_values;
  std::vector<Loc> axis_at;
  std::vector<Value> set_values;
  std::vector<Loc> set_key_at;
  std::vector<Loc> common_at;

  for (const Pair& p : pairs_of(root, file, "", root_at, "a map with the keys " + listing(kSweepKeys))) {
    const std::string& k = p.name;
    if (std::find(kSweepKeys.begin(), kSweepKeys.end(), k) == kSweepKeys.end()) {
      const std::string near = schema::closest(k, kSweepKeys);
      std::string hint;
      if (!near.empty())
        hint = "did you mean '" + near + "'?";
      else if (is_scenario_key(k))
        hint = "a scenario key: put it under axes: (a list of values) or set: (one value)";
      else
        hint = "keys here: " + listing(kSweepKeys);
      fail(p.key_at, k, "unknown key (" + hint + ")");
    }
    if (k == "name") {
      sw.name = read_string(p.value, p.value_at, k, "a string naming the sweep");
    } else if (k == "base") {
      sw.base_as_given = read_string(p.value, p.value_at, k,
                                     "the base scenario file, relative to the sweep file");
      has_base = true;
      base_at = p.value_at;
    } else if (k == "seed") {
      sw.seed = read_uint(p.value, p.value_at, k, "an integer >= 0");
    } else if (k == "seeds") {
      const std::string allowed = "a count >= 1, or a non-empty list of distinct seeds >= 0";
      if (p.value.IsSequence()) {
        if (p.value.size() == 0) fail(p.value_at, k, "the list is empty (" + allowed + ")");
        sw.explicit_seeds = true;
        std::map<std::uint64_t, Loc> seen;
        for (size_t i = 0; i < p.value.size(); ++i) {
          const YAML::Node item = p.value[i];
          const Loc at = item.IsNull() ? p.value_at : loc_of(file, item.Mark());
          const std::string path = k + "[" + std::to_string(i) + "]";
          const std::uint64_t s = read_uint(item, at, path, allowed);
          if (seen.count(s))
            fail(at, path, "duplicate seed (first given at " + format_loc(seen[s]) + ")");
          seen.emplace(s, at);
          sw.seed_list.push_back(s);
        }
      } else {
        const std::uint64_t n = read_uint(p.value, p.value_at, k, allowed);
        if (n < 1 || n > 1000000) fail(p.value_at, k, p.value.Scalar() + " is out of range (" + allowed + ", at most 1000000)");
        sw.seed_count = static_cast<int>(n);
      }
    } else if (k == "axes") {
      if (p.value.IsNull()) continue;
      for (const Pair& a : pairs_of(p.value, file, k, p.value_at,
                                    "a map of scenario key paths to lists of values, e.g. "
                                    "sheep.count: [5, 14, 30]")) {
        check_scenario_key(a.name, a.key_at, k);
        const std::string path = k + "." + a.name;
        const std::string allowed = "a non-empty list of values of " + a.name + ", e.g. [5, 14, 30]";
        if (!a.value.IsSequence()) expected(a.value_at, path, "a list of values", a.value, allowed);
        if (a.value.size() == 0) fail(a.value_at, path, "the list is empty (" + allowed + ")");
        SweepAxis axis{a.name, {}};
        std::vector<Value> values;
        for (size_t i = 0; i < a.value.size(); ++i) {
          const YAML::Node item = a.value[i];
          const Loc at = item.IsNull() ? a.value_at : loc_of(file, item.Mark());
          const std::string text = flow_text(item);
          for (const Value& v : values)
            if (v.text == text)
              fail(at, path + "[" + std::to_string(i) + "]",
                   "duplicate value " + text + " (first given at " + format_loc(v.at) + ")");
          values.push_back({text, at});
          axis.values.push_back(text);
        }
        sw.axes.push_back(axis);
        axis_values.push_back(values);
        axis_at.push_back(a.key_at);
      }
    } else if (k == "set") {
      if (p.value.IsNull()) continue;
      for (const Pair& s : pairs_of(p.value, file, k, p.value_at,
                                    "a map of scenario key paths to values, e.g. duration: 60")) {
        check_scenario_key(s.name, s.key_at, k);
        sw.sets.push_back(s.name + "=" + flow_text(s.value));
        set_values.push_back({s.name, s.value_at});
        set_key_at.push_back(s.key_at);
      }
    } else if (k == "common_seeds") {
      const std::string allowed = "a list of axis keys";
      if (!p.value.IsSequence()) expected(p.value_at, k, "a list", p.value, allowed);
      for (size_t i = 0; i < p.value.size(); ++i) {
        const YAML::Node item = p.value[i];
        const Loc at = item.IsNull() ? p.value_at : loc_of(file, item.Mark());
        sw.common_seed_axes.push_back(read_string(item, at, k + "[" + std::to_string(i) + "]", allowed));
        common_at.push_back(at);
      }
    } else if (k == "trajectories") {
      sw.trajectories = read_bool(p.value, p.value_at, k);
    } else if (k == "wall_limit_s") {
      sw.wall_limit_s = read_positive(p.value, p.value_at, k, "a number > 0, in s");
    }
  }
  if (!has_base)
    fail(root_at, "base", "missing required key (the base scenario file, relative to the sweep file)");

  // Relations between the keys.
  for (size_t i = 0; i < sw.axes.size(); ++i)
    for (size_t j = 0; j < set_values.size(); ++j)
      if (set_values[j].text == sw.axes[i].key)
        fail(set_key_at[j], "set." + sw.axes[i].key,
             "also an axis (at " + format_loc(axis_at[i]) + "; give a key in axes: or set:, not both)");
  for (size_t i = 0; i < sw.common_seed_axes.size(); ++i) {
    const std::string& c = sw.common_seed_axes[i];
    const bool known = std::any_of(sw.axes.begin(), sw.axes.end(),
                                   [&](const SweepAxis& a) { return a.key == c; });
    if (!known)
      fail(common_at[i], "common_seeds[" + std::to_string(i) + "]",
           "'" + c + "' is not an axis (axes: " + listing([&] {
             std::vector<std::string> keys;
             for (const SweepAxis& a : sw.axes) keys.push_back(a.key);
             return keys;
           }()) + ")");
  }
  double total = sw.reps();
  for (const SweepAxis& a : sw.axes) total *= static_cast<double>(a.values.size());
  if (total > 1e7)
    fail(root_at, "axes", "the sweep has " + schema::format_number(total) +
                               " runs (at most 10000000: split it into several sweeps)");

  // The base scenario, the common overrides, then each axis value alone.
  fs::path base = sw.base_as_given;
  if (base.is_relative()) base = fs::path(file).parent_path() / base;
  sw.base_path = base.lexically_normal().string();
  {
    std::ifstream in(sw.base_path, std::ios::binary);
    if (!in)
      fail(base_at, "base",
           "cannot open " + sw.base_path + ": " + std::strerror(errno) +
               " (the base scenario file, relative to the sweep file)");
    std::ostringstream text;
    text << in.rdbuf();
    sw.base_text = text.str();
  }
  parse_scenario(sw.base_text, sw.base_path);  // the base's own errors, at the base's lines
  // The `set` overrides together (one may need another, e.g. spread_min and
  // spread_max), then each axis value alone on top of them.
  std::vector<Target> set_targets;
  for (size_t j = 0; j < sw.sets.size(); ++j)
    set_targets.push_back({set_values[j].text, "set." + set_values[j].text, set_values[j].at});
  std::vector<const Target*> targets;
  for (const Target& t : set_targets) targets.push_back(&t);
  if (!sw.sets.empty()) check_with_base(sw, sw.sets, targets, set_targets.front());
  for (size_t i = 0; i < sw.axes.size(); ++i)
    for (size_t v = 0; v < sw.axes[i].values.size(); ++v) {
      std::vector<std::string> o = sw.sets;
      o.push_back(sw.axes[i].key + "=" + sw.axes[i].values[v]);
      const Target t{sw.axes[i].key, "axes." + sw.axes[i].key + "[" + std::to_string(v) + "]",
                     axis_values[i][v].at};
      std::vector<const Target*> ts(sw.sets.size(), nullptr);
      ts.push_back(&t);
      check_with_base(sw, o, ts, t);
    }
  return sw;
}

Sweep load_sweep(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    fail({path, 1, 1}, "(file)",
         std::string("cannot open: ") + std::strerror(errno) + " (a readable sweep YAML file)");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_sweep(text.str(), path);
}

std::string seed_key(const Sweep& sw, const std::vector<std::string>& values, int rep) {
  std::vector<std::pair<std::string, std::string>> parts;
  for (size_t i = 0; i < sw.axes.size(); ++i) {
    const std::string& k = sw.axes[i].key;
    if (std::find(sw.common_seed_axes.begin(), sw.common_seed_axes.end(), k) ==
        sw.common_seed_axes.end())
      parts.emplace_back(k, values[i]);
  }
  std::sort(parts.begin(), parts.end());
  std::string key;
  for (const auto& [k, v] : parts) key += k + "=" + v + ";";
  if (sw.explicit_seeds) return key + "seed=" + std::to_string(sw.seed_list[rep]);
  return key + "rep=" + std::to_string(rep);
}

std::uint64_t run_seed(const Sweep& sw, const std::vector<std::string>& values, int rep) {
  if (sw.explicit_seeds) return sw.seed_list[rep];
  return derive_seed(sw.seed, fnv1a64(seed_key(sw, values, rep)));
}

namespace {

std::string slug_part(const std::string& v, size_t max_len) {
  std::string out;
  for (const char c : v) {
    const bool keep = std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '+';
    if (keep)
      out += c;
    else if (!out.empty() && out.back() != '_')
      out += '_';
  }
  while (!out.empty() && out.back() == '_') out.pop_back();
  if (out.size() > max_len) out.resize(max_len);
  return out.empty() ? "v" : out;
}

}  // namespace

std::vector<SweepRun> expand_sweep(const Sweep& sw) {
  size_t total = static_cast<size_t>(sw.reps());
  for (const SweepAxis& a : sw.axes) total *= a.values.size();
  const int width = std::max<int>(4, static_cast<int>(std::to_string(total == 0 ? 0 : total - 1).size()));
  std::vector<SweepRun> runs;
  runs.reserve(total);
  std::vector<size_t> digit(sw.axes.size(), 0);
  for (size_t index = 0; index < total; ++index) {
    size_t rest = index;
    const int rep = static_cast<int>(rest % static_cast<size_t>(sw.reps()));
    rest /= static_cast<size_t>(sw.reps());
    for (size_t i = sw.axes.size(); i-- > 0;) {
      digit[i] = rest % sw.axes[i].values.size();
      rest /= sw.axes[i].values.size();
    }
    SweepRun r;
    r.index = static_cast<int>(index);
    r.rep = rep;
    r.overrides = sw.sets;
    std::string slug;
    for (size_t i = 0; i < sw.axes.size(); ++i) {
      r.values.push_back(sw.axes[i].values[digit[i]]);
      r.overrides.push_back(sw.axes[i].key + "=" + r.values.back());
      slug += slug_part(r.values.back(), 16) + "_";
    }
    slug += sw.explicit_seeds ? "s" + std::to_string(sw.seed_list[rep]) : "r" + std::to_string(rep);
    if (slug.size() > 64) slug.resize(64);
    std::string num = std::to_string(index);
    r.id = std::string(static_cast<size_t>(std::max(0, width - static_cast<int>(num.size()))), '0') +
           num + "-" + slug;
    r.seed_key = seed_key(sw, r.values, rep);
    r.seed = run_seed(sw, r.values, rep);
    r.overrides.push_back("seed=" + std::to_string(r.seed));
    runs.push_back(std::move(r));
  }
  return runs;
}

}  // namespace skyherd
