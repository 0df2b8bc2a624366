#pragma once
// A small tmpfs for the tests of a full disk: mounted for the object's
// lifetime (mount(2) needs root and the permission of the sandbox; ok() says
// whether it was mounted, why() why not), and filled to leave an exact number
// of free pages.
#include <sys/mount.h>
#include <sys/statvfs.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

namespace skyherd::test {

class Tmpfs {
 public:
  Tmpfs(const std::filesystem::path& dir, size_t bytes) : dir_(dir) {
    std::filesystem::create_directories(dir);
    const std::string opt = "size=" + std::to_string(bytes) + ",mode=0755";
    ok_ = ::mount("tmpfs", dir.c_str(), "tmpfs", MS_NOSUID | MS_NODEV, opt.c_str()) == 0;
    if (!ok_) why_ = std::string("cannot mount a tmpfs at ") + dir.string() + ": " + std::strerror(errno);
  }
  ~Tmpfs() {
    if (ok_) ::umount2(dir_.c_str(), MNT_DETACH);
  }
  Tmpfs(const Tmpfs&) = delete;
  Tmpfs& operator=(const Tmpfs&) = delete;

  bool ok() const { return ok_; }
  const std::string& why() const { return why_; }
  const std::filesystem::path& dir() const { return dir_; }

  // Grows (or shrinks) the file system in place: "space is freed".
  bool resize(size_t bytes) {
    const std::string opt = "size=" + std::to_string(bytes);
    return ::mount("tmpfs", dir_.c_str(), nullptr, MS_REMOUNT | MS_NOSUID | MS_NODEV, opt.c_str()) == 0;
  }

  // Free bytes as statvfs says (whole pages).
  size_t free_bytes() const {
    struct statvfs s {};
    ::statvfs(dir_.c_str(), &s);
    return static_cast<size_t>(s.f_bavail) * s.f_bsize;
  }
  size_t page_bytes() const {
    struct statvfs s {};
    ::statvfs(dir_.c_str(), &s);
    return s.f_bsize;
  }

  // (Re)writes `filler` so that exactly `pages` pages stay free.
  void leave_free(const std::filesystem::path& filler, size_t pages) {
    std::error_code ec;
    std::filesystem::remove(filler, ec);
    const size_t free = free_bytes(), want = pages * page_bytes();
    std::ofstream f(filler, std::ios::binary);
    if (free > want) f << std::string(free - want, 'x');
  }

 private:
  std::filesystem::path dir_;
  bool ok_ = false;
  std::string why_;
};

}  // namespace skyherd::test
