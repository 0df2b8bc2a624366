#include "apps/run_dir.hpp"

#include <unistd.h>

#include <filesystem>
#include <stdexcept>

namespace fs = std::filesystem;

namespace skyherd {

RunDir::RunDir(const std::string& final_path) : final_(final_path) {
  fs::path p = fs::absolute(final_path).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  final_ = p.string();
  fs::create_directories(p.parent_path());
  tmp_ = (p.parent_path() / ("." + p.filename().string() + ".tmp-" + std::to_string(getpid())))
             .string();
  fs::remove_all(tmp_);
  fs::create_directory(tmp_);
}

RunDir::~RunDir() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(tmp_, ec);
  }
}

void RunDir::commit() {
  std::error_code ec;
  if (fs::exists(final_)) {
    // Move the old result aside first so the swap leaves no mixed directory.
    const std::string old = tmp_ + ".old";
    fs::rename(final_, old);
    fs::rename(tmp_, final_);
    fs::remove_all(old, ec);
  } else {
    fs::rename(tmp_, final_);
  }
  committed_ = true;
}

}  // namespace skyherd
