#include "scenarios/yaml_tree.hpp"

#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

#include "core/errors.hpp"
#include "scenarios/locations.hpp"

namespace skyherd {

namespace {

Loc loc_of(const std::string& file, const YAML::Mark& m) {
  return {file, std::max(m.line, 0) + 1, std::max(m.column, 0) + 1};
}

std::string shown(const std::string& path) { return path.empty() ? "(root)" : path; }

YamlTree convert(const YAML::Node& n, const std::string& file, const Loc& at, const std::string& path) {
  YamlTree t;
  t.file = file;
  t.line = at.line;
  t.col = at.col;
  if (!n.IsDefined() || n.IsNull()) return t;
  if (n.IsScalar()) {
    t.type = YamlTree::Type::Scalar;
    t.scalar = n.Scalar();
    const std::string& tag = n.Tag();
    t.plain = tag == "?" || tag == "tag:yaml.org,2002:int" || tag == "tag:yaml.org,2002:float" ||
              tag == "tag:yaml.org,2002:bool";
    return t;
  }
  if (n.IsSequence()) {
    t.type = YamlTree::Type::Sequence;
    std::size_t i = 0;
    for (const YAML::Node& item : n) {
      const Loc item_at = item.IsNull() ? at : loc_of(file, item.Mark());
      t.items.push_back(convert(item, file, item_at, path + "[" + std::to_string(i++) + "]"));
    }
    return t;
  }
  t.type = YamlTree::Type::Map;
  std::map<std::string, Loc> seen;
  for (auto it = n.begin(); it != n.end(); ++it) {
    const Loc key_at = loc_of(file, it->first.Mark());
    if (!it->first.IsScalar()) fail(key_at, shown(path), "a key is not a name (keys are plain names)");
    const std::string name = it->first.Scalar();
    const std::string full = path.empty() ? name : path + "." + name;
    const auto first = seen.find(name);
    if (first != seen.end())
      fail(key_at, full, "duplicate key (first given at " + format_loc(first->second) + "; give each key once)");
    seen.emplace(name, key_at);
    const YAML::Node v = it->second;
    t.keys.push_back(name);
    t.key_lines.push_back(key_at.line);
    t.key_cols.push_back(key_at.col);
    t.items.push_back(convert(v, file, v.IsNull() ? key_at : loc_of(file, v.Mark()), full));
  }
  return t;
}

}  // namespace

std::string YamlTree::describe() const {
  switch (type) {
    case Type::Null: return "nothing";
    case Type::Sequence: return "a list of " + std::to_string(items.size());
    case Type::Map: return "a map";
    case Type::Scalar: return plain ? "'" + scalar + "'" : "the quoted string \"" + scalar + "\"";
  }
  return "?";
}

YamlTree parse_yaml_tree(const std::string& text, const std::string& name) {
  std::vector<YAML::Node> docs;
  try {
    docs = YAML::LoadAll(text);
  } catch (const YAML::ParserException& e) {
    fail(loc_of(name, e.mark), "(yaml)", "syntax error: " + e.msg + " (valid YAML)");
  } catch (const YAML::Exception& e) {
    fail(loc_of(name, e.mark), "(yaml)", "cannot read: " + e.msg + " (valid YAML)");
  }
  if (docs.empty() || docs[0].IsNull()) fail({name, 1, 1}, "(root)", "the document is empty (a map of keys)");
  if (docs.size() > 1) fail(loc_of(name, docs[1].Mark()), "(root)", "more than one YAML document (one per file)");
  return convert(docs[0], name, loc_of(name, docs[0].Mark()), "");
}

YamlTree load_yaml_tree(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail({path, 1, 1}, "(file)", std::string("cannot open: ") + std::strerror(errno) + " (a readable YAML file)");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_yaml_tree(text.str(), path);
}

void yaml_tree_fail(const std::string& file, int line, int col, const std::string& path, const std::string& what) {
  fail({file, line, col}, path, what);
}

}  // namespace skyherd
