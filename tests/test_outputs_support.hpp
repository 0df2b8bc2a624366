#pragma once
// Helpers of the tests of the output rules and the command line contracts:
// the CLI run from a working directory with stdout and stderr apart, and
// scratch directories holding bystanders, files no command may touch.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>

#include "tests/test_support.hpp"

namespace skyherd::test {

namespace fs = std::filesystem;

const std::string kSkyherdBin = SKYHERD_BINARY;
const std::string kPaperScenario = std::string(SKYHERD_SOURCE_DIR) + "/scenarios/paper_dispersed.yaml";

struct CliResult {
  int status = -1;  // exit status, -1 when killed
  std::string out, err;
};

// `skyherd ARGS` run by the shell in cwd (ARGS as the shell reads them).
inline CliResult skyherd_in(const fs::path& cwd, const std::string& args) {
  const fs::path o = scratch_path("cli", "stdout.txt"), e = scratch_path("cli", "stderr.txt");
  const std::string cmd = "cd '" + cwd.string() + "' && " + kSkyherdBin + " " + args + " >" + o.string() +
                          " 2>" + e.string() + " </dev/null";
  const int rc = std::system(cmd.c_str());
  CliResult r;
  r.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  r.out = read_text(o);
  r.err = read_text(e);
  fs::remove(o);
  fs::remove(e);
  return r;
}

// Every file and directory below root (relative path -> contents, "<dir>"
// for directories): equal snapshots mean nothing was touched.
inline std::map<std::string, std::string> snapshot(const fs::path& root) {
  std::map<std::string, std::string> s;
  for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator(); ++it) {
    const std::string rel = fs::relative(it->path(), root).string();
    if (it->is_symlink())
      s[rel] = "<link " + fs::read_symlink(it->path()).string() + ">";
    else if (it->is_directory())
      s[rel] = "<dir>";
    else
      s[rel] = read_text(it->path());
  }
  return s;
}

// A fresh scratch directory with bystanders: keep.txt, notes/keep.txt, and
// the working directory work/ holding its own keep.txt and a copy of the
// paper scenario, S.yaml.
inline fs::path scratch_with_bystanders(const std::string& name) {
  const fs::path d = scratch_path("outputs", name);
  fs::create_directories(d / "notes");
  fs::create_directories(d / "work");
  std::ofstream(d / "keep.txt") << "a file of the user's\n";
  std::ofstream(d / "notes" / "keep.txt") << "another\n";
  std::ofstream(d / "work" / "keep.txt") << "in the working directory\n";
  std::ofstream(d / "work" / "S.yaml") << read_text(kPaperScenario);
  return d;
}

// Names in dir that look like skyherd's hidden temporaries.
inline std::vector<std::string> temporaries_in(const fs::path& dir) {
  std::vector<std::string> t;
  for (const auto& e : fs::directory_iterator(dir))
    if (contains(e.path().filename().string(), ".tmp-")) t.push_back(e.path().filename().string());
  return t;
}

// Quick runs: 0.3 s of the paper scenario.
const std::string kQuick = " --set duration=0.3 -q";

// Exactly one line.
inline bool one_line(const std::string& s) { return !s.empty() && s.find('\n') == s.size() - 1; }

}  // namespace skyherd::test
