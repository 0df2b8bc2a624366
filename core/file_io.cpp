#include "core/file_io.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace skyherd {

namespace {

std::string reason(int error_number, const std::string& during) {
  return std::strerror(error_number) + (during.empty() ? std::string() : " (" + during + ")");
}

std::string hidden_sibling(const std::string& path) {
  const size_t slash = path.rfind('/');
  const std::string dir = slash == std::string::npos ? "" : path.substr(0, slash + 1);
  const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  return dir + "." + name + ".tmp-" + std::to_string(::getpid());
}

}  // namespace

WriteError::WriteError(const std::string& p, int e, const std::string& during)
    : std::runtime_error("cannot write " + p + ": " + reason(e, during)), path(p), error_number(e) {}

std::string read_file(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw std::runtime_error("cannot read " + path + ": " + std::strerror(errno));
  std::string out;
  char buf[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n > 0) {
      out.append(buf, static_cast<size_t>(n));
    } else if (n == 0) {
      break;
    } else if (errno != EINTR) {
      const int e = errno;
      ::close(fd);
      throw std::runtime_error("cannot read " + path + ": " + std::strerror(e));
    }
  }
  ::close(fd);
  return out;
}

void close_checked(int fd, const std::string& path) {
  // close(2) is not retried on EINTR: the descriptor is released either way.
  if (::close(fd) != 0 && errno != EINTR) throw WriteError(path, errno, "on close");
}

void write_file(const std::string& path, std::string_view text) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw WriteError(path, errno);
  size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int e = n < 0 ? errno : EIO;
      ::close(fd);
      throw WriteError(path, e);
    }
    done += static_cast<size_t>(n);
  }
  close_checked(fd, path);
}

void write_file_atomic(const std::string& path, std::string_view text) {
  const std::string tmp = hidden_sibling(path);
  try {
    write_file(tmp, text);
  } catch (const WriteError& e) {
    ::unlink(tmp.c_str());
    // The user asked for path: name it, not the temporary.
    throw WriteError(path, e.error_number);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int e = errno;
    ::unlink(tmp.c_str());
    throw WriteError(path, e, "renaming its temporary into place");
  }
}

}  // namespace skyherd
