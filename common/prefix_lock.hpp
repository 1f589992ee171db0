#pragma once
// An exclusive lock on an output prefix: the file PREFIX.lock, held with
// flock(2) on an open descriptor for the lifetime of the object. The kernel
// drops the lock when the process ends, however it ends (a crash, SIGKILL), so
// a stale PREFIX.lock never blocks a later run; a clean release also removes
// the file. Independent of HDF5 (its own file locking is not relied on).
//
// A second holder gets an InputError (exit 2: choose another -o, or wait for
// the other run); a lock file that cannot be created is an IoError (exit 4).
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "common/errors.hpp"

namespace gr {

class PrefixLock {
 public:
  explicit PrefixLock(const std::string& lock_path) : path_(lock_path) {
    // Retry when the file we locked was removed (by a holder releasing it)
    // between our open and our flock: we must hold the lock of the file that
    // is at the path now.
    for (int attempt = 0; attempt < 100; ++attempt) {
      const int fd = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
      if (fd < 0) {
        const int err = errno;
        throw IoError(path_ + ": cannot create the lock file: " + std::strerror(err));
      }
      if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
        const int err = errno;
        ::close(fd);
        if (err == EWOULDBLOCK) {
          throw InputError(path_, 0, "-o",
                           "another run is using this output prefix (it holds this lock); wait for it to end, or "
                           "choose another -o");
        }
        throw IoError(path_ + ": cannot lock: " + std::strerror(err));
      }
      struct stat held {}, now {};
      if (::fstat(fd, &held) == 0 && ::stat(path_.c_str(), &now) == 0 && held.st_dev == now.st_dev &&
          held.st_ino == now.st_ino) {
        fd_ = fd;
        const std::string pid = std::to_string(::getpid()) + "\n";
        if (::ftruncate(fd_, 0) == 0) {
          [[maybe_unused]] const auto n = ::write(fd_, pid.data(), pid.size());
        }
        return;
      }
      ::close(fd);
    }
    throw IoError(path_ + ": cannot lock: the lock file keeps being replaced");
  }
  PrefixLock(const PrefixLock&) = delete;
  PrefixLock& operator=(const PrefixLock&) = delete;
  // Removes the file while still holding the lock, then releases it.
  ~PrefixLock() {
    if (fd_ >= 0) {
      ::unlink(path_.c_str());
      ::close(fd_);
    }
  }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  int fd_ = -1;
};

}  // namespace gr
