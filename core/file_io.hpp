#pragma once
// Checked file reads and writes, the one implementation every command uses.
// A write is complete only when every write(2) and the close(2) succeeded:
// an std::ofstream that is simply destroyed loses the error of its last
// flush (a full disk then leaves a 0-byte file behind a success).
#include <stdexcept>
#include <string>
#include <string_view>

namespace skyherd {

// An output file could not be written (disk full, quota, permissions, I/O
// error): exit status 5. The message names the file and the system's reason.
struct WriteError : std::runtime_error {
  WriteError(const std::string& path, int error_number, const std::string& during = "");
  std::string path;
  int error_number;  // errno of the failed call
};

// The whole file. Throws std::runtime_error "cannot read PATH: reason".
std::string read_file(const std::string& path);

// Creates or truncates path and writes text to it, checking every write and
// the close. Throws WriteError (the partial file is left for the caller's
// temporary directory to remove).
void write_file(const std::string& path, std::string_view text);

// Writes text to a hidden sibling temporary (.NAME.tmp-PID) and renames it
// onto path: readers see the old file or the new one, never a part. Throws
// WriteError; the temporary is removed.
void write_file_atomic(const std::string& path, std::string_view text);

// Closes fd, throwing WriteError naming path when close(2) reports an error
// (NFS and some file systems report a failed write only there).
void close_checked(int fd, const std::string& path);

}  // namespace skyherd
