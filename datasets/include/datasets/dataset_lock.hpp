// The lock a generator run holds on its dataset directory, so that two runs never write the same
// sequences of one directory at once (their files and generator.json would mix), while the
// shards of one plan may share a directory (an array job on a shared file system).
//
// flock(LOCK_EX | LOCK_NB) on DIR/.lock for a whole-plan run, on DIR/.lock-shard-I-of-N for shard
// I/N; the file holds the holder's pid. Refused at once, naming that pid: a second run of the same
// shard (or a second whole-plan run), a whole-plan run while a shard runs, and a shard while a
// whole-plan run runs. The destructor removes the file and releases the lock; after a crash the
// kernel releases it (the stale file is reused by the next run). The lock files are not dataset
// content: nothing lists or reads them but this lock.
//
//   const DatasetLock lock(out, options.shard);  // icub::Error "another icub-twin generate
//                                                // (pid N) is writing out"
#pragma once

#include <filesystem>

#include "datasets/dataset_layout.hpp"

namespace icub::datasets {

class DatasetLock {
 public:
  // The directory must exist.
  DatasetLock(const std::filesystem::path& directory, const ShardSpec& shard = {});
  ~DatasetLock();
  DatasetLock(const DatasetLock&) = delete;
  DatasetLock& operator=(const DatasetLock&) = delete;

  // DIR/.lock, or DIR/.lock-shard-I-of-N for a shard.
  static std::filesystem::path path_in(const std::filesystem::path& directory,
                                       const ShardSpec& shard = {});

 private:
  std::filesystem::path path_;
  int fd_ = -1;
};

}  // namespace icub::datasets
