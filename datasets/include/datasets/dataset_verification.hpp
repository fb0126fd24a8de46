// `icub-twin dataset verify DIR`: whether a dataset is whole, without generating anything.
//
// With the plan DIR/generator.json gives (the whole plan, or one shard of it): every planned
// sequence is complete — its record parses, lists the planned frames and every file it lists
// has its recorded size (and checksum, with FileCheck::checksum); a sequence still being written
// or not started is "pending" (a shard on a shared file system may still be running); no file
// is extra (listed by no record, outside the folders of pending sequences); no record is of a
// sequence outside the plan; and, once nothing in scope is pending or damaged, manifest.jsonl is
// exactly the assembly of the records and summary.json counts its frames. A dataset whose
// generator.json predates the plan inputs is checked record by record only.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "datasets/dataset_layout.hpp"
#include "datasets/sequence_record.hpp"

namespace icub::datasets {

struct VerificationReport {
  bool plan_known = false;                // generator.json gave the plan
  std::size_t checked = 0;                // complete sequences checked
  std::vector<std::string> damaged;       // "<id> (<file>: <reason>)"
  std::vector<std::string> pending;       // "<id> (in progress)" / "<id> (not started)"
  std::vector<std::string> extra;         // files and records nothing accounts for
  std::vector<std::string> inconsistent;  // manifest.jsonl or summary.json against the records
  bool ok() const {
    return damaged.empty() && pending.empty() && extra.empty() && inconsistent.empty();
  }
};

// `shard`: verify only that shard's part of the plan (the files of other shards' complete
// sequences still count as accounted for).
VerificationReport verify_dataset(const std::filesystem::path& root, FileCheck check,
                                  const std::optional<ShardSpec>& shard = std::nullopt);

}  // namespace icub::datasets
