#pragma once
// A YAML file as a plain tree that knows where each node was written, for
// strict readers outside scenarios/ (the audit's profile files), so that
// yaml-cpp stays private to scenarios/. What is checked here: the syntax, a
// single document, map keys that are scalars and given once. Every other
// check (unknown keys, types, ranges) is the reader's, in the same
// "FILE:LINE:COL: key.path: what is wrong (what is allowed)" form
// (yaml_tree_fail below).
#include <string>
#include <vector>

namespace skyherd {

struct YamlTree {
  enum class Type { Null, Scalar, Sequence, Map };
  Type type = Type::Null;
  std::string scalar;  // Scalar: its text
  // Scalar: neither quoted nor tagged (or tagged !!int, !!float, !!bool), so
  // it may be read as a number or a bool.
  bool plain = false;
  std::string file;
  int line = 1, col = 1;  // 1-based; a null value is placed at its key
  // Map: the keys in file order, where each was written, and the values;
  // Sequence: the elements in items.
  std::vector<std::string> keys;
  std::vector<int> key_lines, key_cols;
  std::vector<YamlTree> items;

  // "nothing", "a list of 3", "a map", "'abc'", "the quoted string \"5\"".
  std::string describe() const;
};

// Throws InputError for a syntax error, an empty text, more than one
// document, a key that is not a scalar or a key given twice.
YamlTree parse_yaml_tree(const std::string& text, const std::string& name);
// Same, from a file ("FILE:1:1: (file): cannot open: ...").
YamlTree load_yaml_tree(const std::string& path);

// Throws InputError "FILE:LINE:COL: path: what".
[[noreturn]] void yaml_tree_fail(const std::string& file, int line, int col, const std::string& path,
                                 const std::string& what);

}  // namespace skyherd
