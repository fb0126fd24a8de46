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

[[noreturn]] void refuse(const std::string& holder, const fs::path& directory) {
  throw Error("another icub-twin generate (pid " + holder + ") is writing " + directory.string())
      .field("out");
}

// Refuses when another run holds the lock file `path` (a run of the other kind: whole plan or
// shard); a free or missing file is left as it is.
void refuse_if_held(const fs::path& path, const fs::path& directory) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return;
  if (::flock(fd, LOCK_SH | LOCK_NB) != 0 && errno == EWOULDBLOCK) {
    const std::string holder = read_holder(fd);
    ::close(fd);
    refuse(holder, directory);
  }
  ::close(fd);
}

bool is_shard_lock(const fs::path& path) {
  return path.filename().string().rfind(".lock-shard-", 0) == 0;
}

}  // namespace

fs::path DatasetLock::path_in(const fs::path& directory, const ShardSpec& shard) {
  if (shard.count <= 1) return directory / ".lock";
  return directory /
         (".lock-shard-" + std::to_string(shard.index) + "-of-" + std::to_string(shard.count));
}

DatasetLock::DatasetLock(const fs::path& directory, const ShardSpec& shard)
    : path_(path_in(directory, shard)) {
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
      refuse(holder, directory);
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
  // Held now; a run of the other kind that holds its own lock is refused too.
  try {
    if (shard.count > 1) {
      refuse_if_held(path_in(directory), directory);
    } else {
      std::error_code error;
      for (const auto& entry : fs::directory_iterator(directory, error))
        if (is_shard_lock(entry.path())) refuse_if_held(entry.path(), directory);
    }
  } catch (...) {
    ::unlink(path_.c_str());
    ::close(fd_);
    throw;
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
