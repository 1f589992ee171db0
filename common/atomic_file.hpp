#pragma once
// Write-then-rename: outputs are written as "<path>.part" and renamed onto
// <path> only when complete, so a killed or failed run never leaves a
// truncated file under the final name (docs/file-formats.md, "Failures and
// recovery").
//
// commit_partial() makes the new file durable before it becomes visible:
// fsync of the .part, rename, fsync of the directory. PartialFile is the guard
// every writer holds while it writes: unless committed, its destructor removes
// the .part (an exception, a full disk), so no half-written .part is left
// behind. The one exception is the particle dump, whose .part is a live file
// that --restart reopens (dem/h5md_dump.hpp): it does not use the guard.
#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <filesystem>
#include <string>

#include "common/errors.hpp"

namespace gr {

inline std::string partial_name(const std::string& path) { return path + ".part"; }

// The system's reason for the last failed call ("No space left on device").
inline std::string errno_text(int err) { return std::strerror(err); }

// The directory holding path ("." for a bare name).
inline std::string directory_of(const std::string& path) {
  const auto slash = path.rfind('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

// IoError unless path's directory exists and is a directory. Programs that
// compute for minutes before writing call it first, so that a mistyped -o
// fails at once instead of after the work.
inline void require_output_directory(const std::string& path) {
  std::error_code ec;
  const std::string dir = directory_of(path);
  if (!std::filesystem::is_directory(dir, ec))
    throw IoError(path + ": cannot write there: " + dir + " is not an existing directory");
}

// fsync(2) of an existing file or directory; IoError naming it and the
// system's reason on failure.
inline void fsync_path(const std::string& path, bool directory = false) {
  const int fd = ::open(path.c_str(), directory ? (O_RDONLY | O_DIRECTORY) : O_RDONLY);
  if (fd < 0) {
    const int err = errno;
    throw IoError(path + ": cannot open to sync: " + errno_text(err));
  }
  int err = 0;
  if (::fsync(fd) != 0) err = errno;
  ::close(fd);
  // Some file systems cannot sync a directory (EINVAL): nothing was lost.
  if (err != 0 && !(directory && (err == EINVAL || err == ENOTSUP))) {
    throw IoError(path + ": fsync failed: " + errno_text(err));
  }
}

inline void fsync_directory_of(const std::string& path) { fsync_path(directory_of(path), true); }

// The complete, closed <path>.part becomes <path>: fsync the file, rename,
// fsync the directory (so the rename survives a power loss).
inline void commit_partial(const std::string& path) {
  const std::string part = partial_name(path);
  fsync_path(part);
  if (std::rename(part.c_str(), path.c_str()) != 0) {
    const int err = errno;
    throw IoError(path + ": cannot rename " + part + " into place: " + errno_text(err));
  }
  fsync_directory_of(path);
}

// Removes <path>.part if present (errors ignored: this runs on error paths).
inline void remove_partial(const std::string& path) noexcept { std::remove(partial_name(path).c_str()); }

// Closes a text stream written to path's .part and reports a failure of any
// write or of the close (a full disk), with the system's reason.
inline void close_checked(std::ofstream& o, const std::string& path) {
  errno = 0;
  if (o.is_open()) o.close();
  if (!o) {
    const int err = errno;
    throw IoError(partial_name(path) + ": write failed" + (err ? ": " + errno_text(err) : std::string()));
  }
}

// Held by a writer while it writes <path>.part: commit() renames it into place
// (commit_partial); without a commit, the destructor removes the .part.
class PartialFile {
 public:
  explicit PartialFile(std::string path) : path_(std::move(path)) {}
  PartialFile(const PartialFile&) = delete;
  PartialFile& operator=(const PartialFile&) = delete;
  ~PartialFile() {
    if (!committed_) remove_partial(path_);
  }
  const std::string& path() const { return path_; }
  std::string part() const { return partial_name(path_); }
  void commit() {
    commit_partial(path_);
    committed_ = true;
  }

 private:
  std::string path_;
  bool committed_ = false;
};

}  // namespace gr
