#pragma once
// A run directory that appears only when complete: files are written to a
// hidden sibling temporary directory and renamed into place by commit(). If
// the object dies uncommitted (error, exception), the temporary is removed, so
// an interrupted run never leaves something that looks finished.
#include <string>

namespace skyherd {

class RunDir {
 public:
  explicit RunDir(const std::string& final_path);
  ~RunDir();
  RunDir(const RunDir&) = delete;
  RunDir& operator=(const RunDir&) = delete;

  std::string file(const std::string& name) const { return tmp_ + "/" + name; }
  // Replaces final_path (if it exists) with the finished directory.
  void commit();
  const std::string& final_path() const { return final_; }

 private:
  std::string final_;
  std::string tmp_;
  bool committed_ = false;
};

}  // namespace skyherd
