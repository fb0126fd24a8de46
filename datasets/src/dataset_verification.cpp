#include "datasets/dataset_verification.hpp"

#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <set>

#include "common/error.hpp"
#include "datasets/dataset_generator.hpp"
#include "datasets/dataset_identity.hpp"
#include "datasets/dataset_writer.hpp"

namespace icub::datasets {
namespace fs = std::filesystem;
namespace {

std::string relative_name(const fs::path& path, const fs::path& root) {
  return path.lexically_relative(root).generic_string();
}

// What is on disk under DIR/sequences: ids of complete and of partial records.
struct RecordsOnDisk {
  std::set<std::string> complete, partial;
};

RecordsOnDisk records_on_disk(const fs::path& sequences) {
  RecordsOnDisk records;
  for (const auto& entry : fs::recursive_directory_iterator(sequences)) {
    if (!entry.is_regular_file()) continue;
    const std::string name = relative_name(entry.path(), sequences);
    if (name.ends_with(".jsonl")) records.complete.insert(name.substr(0, name.size() - 6));
    if (name.ends_with(".jsonl.partial")) records.partial.insert(name.substr(0, name.size() - 14));
  }
  return records;
}

// The folders (and crop-name prefixes) of a sequence that is not complete: files there belong
// to a writer that has not finished.
struct PendingFolders {
  std::vector<std::string> prefixes;
  void add(const fs::path& root, const SequenceKey& key) {
    const SequencePaths paths = sequence_paths(root, key);
    prefixes.push_back(relative_name(paths.frames_dir, root) + "/");
    if (!paths.right_frames_dir.empty())
      prefixes.push_back(relative_name(paths.right_frames_dir, root) + "/");
    prefixes.push_back(relative_name(paths.crops_dir, root) + "/" + paths.crop_prefix);
    prefixes.push_back(relative_name(paths.masks_dir, root) + "/");
    prefixes.push_back(relative_name(paths.depth_dir, root) + "/");
    if (paths.released_tree()) {
      prefixes.push_back(relative_name(paths.day_dir, root) + "/img_info_LR.txt");
      for (const fs::path* dir : {&paths.cropped_dir, &paths.right_cropped_dir,
                                  &paths.annotations_dir, &paths.detection_images_dir})
        prefixes.push_back(relative_name(*dir, root) + "/");
    }
  }
  bool contain(const std::string& path) const {
    for (const std::string& prefix : prefixes)
      if (path.starts_with(prefix)) return true;
    return false;
  }
};

void account_for_files(const fs::path& record, std::set<std::string>& accounted) {
  try {
    const SequenceRecord contents = read_sequence_record(record);
    if (contents.files)
      for (const RecordedFile& file : *contents.files) accounted.insert(file.path);
  } catch (const Error&) {
    // A damaged record is reported as such; its files are then not accounted for.
  }
}

void check_consistency(const fs::path& root, const DatasetPlan& plan, VerificationReport& report) {
  const fs::path manifest = root / "manifest.jsonl";
  if (!fs::exists(manifest)) {
    report.inconsistent.push_back(
        "manifest.jsonl is missing (assemble it: generate --resume, or dataset merge)");
    return;
  }
  const fs::path assembled_path =
      fs::temp_directory_path() / ("icub-twin-verify-" + std::to_string(::getpid()) + ".jsonl");
  AssembledManifest assembled;
  bool same = false;
  try {
    assembled = assemble_manifest(root, plan.keys(), assembled_path);
    const auto expected = file_checksum(assembled_path), found = file_checksum(manifest);
    same = expected && found && *expected == *found &&
           fs::file_size(manifest) == fs::file_size(assembled_path);
  } catch (const Error& e) {
    fs::remove(assembled_path);
    report.inconsistent.push_back(std::string("the records do not assemble: ") + e.what());
    return;
  }
  fs::remove(assembled_path);
  if (!same)
    report.inconsistent.push_back(
        "manifest.jsonl is not the assembly of the sequence records (assemble it again: "
        "generate --resume, or dataset merge)");
  std::ifstream in(root / "summary.json");
  if (!in) return;
  try {
    const auto summary = nlohmann::json::parse(in);
    const auto frames = summary.at("frames").get<std::uint64_t>();
    if (frames != assembled.lines)
      report.inconsistent.push_back("summary.json counts " + std::to_string(frames) +
                                    " frames, the records hold " + std::to_string(assembled.lines));
  } catch (const nlohmann::json::exception&) {
    report.inconsistent.push_back("summary.json is not a summary (no frame count)");
  }
}

}  // namespace

VerificationReport verify_dataset(const fs::path& root, FileCheck check,
                                  const std::optional<ShardSpec>& shard) {
  const fs::path sequences = root / "sequences";
  if (!fs::is_directory(sequences))
    throw usage_error("not a generated dataset (no sequences/ folder): " + root.string(), "DIR");
  const std::optional<nlohmann::json> identity = read_dataset_identity(root);
  const OlderRecords older = identity && identity_predates_file_lists(*identity)
                                 ? OlderRecords::accepted
                                 : OlderRecords::damaged;
  std::optional<DatasetPlan> plan;
  if (identity && identity->contains("preset") && identity->contains("seed") &&
      identity->contains("frames") && identity->contains("resolution")) {
    GeneratorOptions options = options_from_identity(*identity, (root / "generator.json").string());
    options.out = root;
    if (shard) options.shard = *shard;
    plan = plan_dataset(options);
  } else if (shard) {
    throw usage_error("generator.json does not record the plan, so a shard cannot be checked",
                      "shard");
  }

  VerificationReport report;
  report.plan_known = plan.has_value();
  const RecordsOnDisk records = records_on_disk(sequences);
  std::set<std::string> accounted = {"generator.json", "manifest.jsonl", "summary.json",
                                     "ImageSets/train.txt", "ImageSets/test.txt"};
  for (const std::string& id : records.complete) accounted.insert("sequences/" + id + ".jsonl");
  for (const std::string& id : records.partial)
    accounted.insert("sequences/" + id + ".jsonl.partial");
  PendingFolders pending_folders;

  const auto check_record = [&](const std::string& id, std::optional<int> frames) {
    const fs::path record = sequences / (id + ".jsonl");
    ++report.checked;
    if (const auto damage = record_damage(root, record, frames, check, older))
      report.damaged.push_back(id + " (" + *damage + ")");
    account_for_files(record, accounted);
  };
  if (plan) {
    const std::set<std::size_t> in_scope(plan->shard.begin(), plan->shard.end());
    std::set<std::string> planned;
    for (const PlannedSequence& sequence : plan->sequences) {
      const std::string id = sequence.key.id();
      planned.insert(id);
      const bool mine = in_scope.count(sequence.position) > 0;
      if (!records.complete.count(id)) {
        pending_folders.add(root, sequence.key);
        if (mine)
          report.pending.push_back(
              id + (records.partial.count(id) ? " (in progress)" : " (not started)"));
      } else if (mine) {
        check_record(id, sequence.frames);
      } else {
        account_for_files(sequences / (id + ".jsonl"), accounted);
      }
    }
    for (const auto* ids : {&records.complete, &records.partial})
      for (const std::string& id : *ids)
        if (!planned.count(id))
          report.extra.push_back("sequences/" + id +
                                 (ids == &records.partial ? ".jsonl.partial" : ".jsonl") +
                                 " (not a sequence of the plan)");
  } else {
    std::optional<int> frames;
    if (identity && identity->contains("frames")) frames = identity->at("frames").get<int>();
    for (const std::string& id : records.complete) check_record(id, frames);
    for (const std::string& id : records.partial) report.pending.push_back(id + " (in progress)");
  }

  // Only a complete plan can tell the files of a pending sequence from stray ones.
  if (plan) {
    for (const auto& entry : fs::recursive_directory_iterator(root)) {
      if (!entry.is_regular_file()) continue;
      const std::string path = relative_name(entry.path(), root);
      const std::string name = entry.path().filename().string();
      if (accounted.count(path) || pending_folders.contain(path)) continue;
      if (path == name && name.starts_with(".lock")) continue;  // a writer's lock, not content
      // An atomic writer's temporary while another shard is still writing.
      if (!report.pending.empty() && name.starts_with(".") &&
          name.find(".tmp-") != std::string::npos)
        continue;
      report.extra.push_back(path);
    }
    std::sort(report.extra.begin(), report.extra.end());
    if (report.damaged.empty() && report.pending.empty()) check_consistency(root, *plan, report);
  }
  return report;
}

}  // namespace icub::datasets
