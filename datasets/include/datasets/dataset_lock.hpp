// The exclusive lock a generator run holds on its dataset directory, so that two runs never
// write one directory at once (their files and generator.json would mix).
//
// flock(LOCK_EX | LOCK_NB) on DIR/.lock, which holds the holder's pid. A second writer is refused
// at once, naming that pid. The destructor removes the file and releases the lock; after a crash
// the kernel releases it (the stale file is reused by the next run). DIR/.lock is not dataset
// content: nothing lists or reads it but this lock.
//
//   const DatasetLock lock(out);  // icub::Error "another icub-twin generate (pid N) is writing
//   out"
#pragma once

#include <filesystem>

namespace icub::datasets {

class DatasetLock {
 public:
  explicit DatasetLock(const std::filesystem::path& directory);  // the directory must exist
  ~DatasetLock();
  DatasetLock(const DatasetLock&) = delete;
  DatasetLock& operator=(const DatasetLock&) = delete;

  static std::filesystem::path path_in(const std::filesystem::path& directory);  // DIR/.lock

 private:
  std::filesystem::path path_;
  int fd_ = -1;
};

}  // namespace icub::datasets
