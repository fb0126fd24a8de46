#include "datasets/dataset_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "common/error.hpp"

namespace icub::datasets {
namespace fs = std::filesystem;

namespace {

Error os_error(const std::string& what, const fs::path& path) {
  return Error(what + ": " + std::strerror(errno)).file(path.string());
}

std::string read_holder(int fd) {
  char text[32] = {};
  const ssize_t n = ::pread(fd, text, sizeof text - 1, 0);
  std::string pid(text, n > 0 ? std::size_t(n) : 0);
  while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
  return pid.empty() ? std::string("unknown") : pid;
}

}  // namespace

fs::path DatasetLock::path_in(const fs::path& directory) {
  return directory / ".lock";
}

DatasetLock::DatasetLock(const fs::path& directory) : path_(path_in(directory)) {
  // The holder removes the file when it is done: a lock taken on a file that was removed (or
  // replaced) meanwhile protects nothing, so try again on the new one.
  for (;;) {
    const int fd = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) throw os_error("cannot open the lock file", path_);
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int error_number = errno;
      const std::string holder = error_number == EWOULDBLOCK ? read_holder(fd) : std::string();
      ::close(fd);
      if (error_number != EWOULDBLOCK) {
        errno = error_number;
        throw os_error("cannot lock", path_);
      }
      throw Error("another icub-twin generate (pid " + holder + ") is writing " +
                  directory.string())
          .field("out");
    }
    struct stat held {
    }, named{};
    if (::fstat(fd, &held) == 0 && ::stat(path_.c_str(), &named) == 0 &&
        held.st_ino == named.st_ino && held.st_dev == named.st_dev) {
      fd_ = fd;
      break;
    }
    ::close(fd);
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, pid.data(), pid.size(), 0) != ssize_t(pid.size())) {
    const Error error = os_error("cannot write the lock file", path_);
    ::close(fd_);
    throw error;
  }
}

DatasetLock::~DatasetLock() {
  // Removed while still held, so no other run can lock the old file after we let go.
  ::unlink(path_.c_str());
  ::close(fd_);
}

}  // namespace icub::datasets
