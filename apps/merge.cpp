#include "apps/merge.hpp"

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "apps/batch.hpp"
#include "apps/batch_report.hpp"
#include "core/errors.hpp"

namespace fs = std::filesystem;

namespace skyherd {

namespace {

std::string read_text(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  if (!f) throw std::runtime_error("cannot read " + p.string());
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

std::string first_difference(const std::string& a, const std::string& b) {
  try {
    const auto ja = nlohmann::ordered_json::parse(a), jb = nlohmann::ordered_json::parse(b);
    for (auto it = ja.begin(); it != ja.end(); ++it)
      if (!jb.contains(it.key()) || jb[it.key()] != it.value()) return it.key();
    return "its keys";
  } catch (const std::exception&) {
    return "format";
  }
}

// src -> dest through a hidden temporary and a rename: hard links when the
// file system allows, else a copy.
void copy_run(const fs::path& src, const fs::path& dest) {
  const fs::path tmp =
      dest.parent_path() / ("." + dest.filename().string() + ".tmp-merge-" + std::to_string(getpid()));
  fs::remove_all(tmp);
  try {
    fs::copy(src, tmp, fs::copy_options::recursive | fs::copy_options::create_hard_links);
  } catch (const fs::filesystem_error&) {
    fs::remove_all(tmp);
    fs::copy(src, tmp, fs::copy_options::recursive);
  }
  fs::rename(tmp, dest);
}

}  // namespace

MergeResult merge_batches(const MergeOptions& opt) {
  if (opt.inputs.empty()) throw InputError("merge: no batch directory given (skyherd merge DIR... --out DIR)");
  const fs::path out = fs::absolute(opt.out_dir).lexically_normal();
  std::vector<fs::path> inputs;
  std::string manifest, manifest_from;
  for (const std::string& in : opt.inputs) {
    const fs::path p = fs::absolute(in).lexically_normal();
    const fs::path m = p / "sweep.json";
    if (!fs::exists(m))
      throw InputError(in + ": not a batch directory (no sweep.json; give the --out directories of "
                            "skyherd batch)");
    const std::string text = read_text(m);
    if (manifest.empty()) {
      manifest = text;
      manifest_from = in;
    } else if (text != manifest) {
      throw InputError(in + ": a batch of another sweep than " + manifest_from +
                       " (their sweep.json differ in '" + first_difference(manifest, text) + "')");
    }
    if (p != out && std::find(inputs.begin(), inputs.end(), p) == inputs.end()) inputs.push_back(p);
  }

  fs::create_directories(out);
  const DirLock lock(out.string());
  const fs::path out_manifest = out / "sweep.json";
  if (fs::exists(out_manifest)) {
    const std::string text = read_text(out_manifest);
    if (text != manifest)
      throw InputError(opt.out_dir + ": holds a batch of another sweep than " + manifest_from +
                       " (their sweep.json differ in '" + first_difference(manifest, text) +
                       "'); give another --out");
  } else {
    write_file_atomic(out_manifest.string(), manifest);
  }
  const fs::path runs_dir = out / "runs";
  fs::create_directories(runs_dir);
  remove_stale_temporaries(runs_dir.string());

  MergeResult res;
  std::vector<std::string> missing;
  const auto j = nlohmann::ordered_json::parse(manifest);
  for (const auto& run : j["runs"]) {
    ++res.total;
    const std::string id = run["id"].get<std::string>();
    const fs::path dest = runs_dir / id;
    if (run_complete(dest.string())) {
      ++res.present;
      continue;
    }
    bool found = false;
    for (const fs::path& in : inputs) {
      const fs::path src = in / "runs" / id;
      if (!run_complete(src.string())) continue;
      copy_run(src, dest);
      ++res.copied;
      found = true;
      break;
    }
    if (!found) missing.push_back(id);
  }
  if (!missing.empty()) {
    std::string list;
    for (size_t i = 0; i < missing.size() && i < 20; ++i) list += (i ? ", " : "") + missing[i];
    if (missing.size() > 20) list += ", ... (" + std::to_string(missing.size() - 20) + " more)";
    throw IncompleteBatchError("merge: " + std::to_string(missing.size()) + " of " +
                               std::to_string(res.total) + " runs are in none of the inputs: " + list +
                               " (run the shards that hold them again: skyherd batch resumes; then merge again)");
  }
  const ReportResult rep = write_reports(out.string(), opt.plots);
  res.failed = rep.failed;
  res.plot_note = rep.plot_note;
  return res;
}

}  // namespace skyherd
