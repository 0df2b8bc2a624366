#pragma once
// Helpers of the tests that write files and drive the skyherd executable:
// one implementation of each, shared by the test files.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace skyherd::test {

namespace fs = std::filesystem;

// A fresh (removed) path in the temporary directory, private to this process:
// <tmp>/skyherd_<prefix>_<name>_<pid>.
inline fs::path scratch_path(const std::string& prefix, const std::string& name) {
  const fs::path p =
      fs::temp_directory_path() / ("skyherd_" + prefix + "_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(p);
  return p;
}

inline std::string read_text(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// Runs a shell command; its stdout and stderr in *out; returns the exit status.
inline int shell(const std::string& cmd, std::string* out = nullptr) {
  const fs::path o = scratch_path("shell", "out.txt");
  const int rc = std::system((cmd + " >" + o.string() + " 2>&1").c_str());
  if (out) *out = read_text(o);
  fs::remove(o);
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

inline bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}
inline bool starts_with(const std::string& s, const std::string& prefix) {
  return s.rfind(prefix, 0) == 0;
}

}  // namespace skyherd::test
