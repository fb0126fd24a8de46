#include "datasets/dataset_merge.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "common/fnv1a.hpp"
#include "datasets/dataset_identity.hpp"
#include "datasets/dataset_lock.hpp"
#include "datasets/sequence_record.hpp"

namespace icub::datasets {
namespace fs = std::filesystem;
namespace {

struct Shard {
  fs::path root;
  nlohmann::json identity;
};

// Where a planned sequence comes from: OUT already, one shard, or nowhere yet.
struct Source {
  const PlannedSequence* sequence = nullptr;
  const Shard* shard = nullptr;  // null: already in OUT (placed) or missing
  bool placed = false;
};

// Appended piece by piece: GCC 12 warns wrongly (-Wrestrict) on "'" + string + "'".
std::string in_quotes(const fs::path& path) {
  std::string text = "'";
  text += path.string();
  text += '\'';
  return text;
}

std::vector<Shard> read_shards(const MergeOptions& options) {
  std::error_code error;
  const fs::path out = fs::weakly_canonical(options.out, error);
  std::vector<Shard> shards;
  for (const fs::path& root : options.shards) {
    const fs::path canonical = fs::weakly_canonical(root, error);
    if (canonical == out)
      throw usage_error("OUT " + in_quotes(options.out) + " is also given as a shard", "SHARD_DIR");
    for (const Shard& other : shards)
      if (fs::weakly_canonical(other.root, error) == canonical)
        throw usage_error("the shard " + in_quotes(root) + " is given twice", "SHARD_DIR");
    std::optional<nlohmann::json> identity = read_dataset_identity(root);
    if (!identity)
      throw usage_error("not a dataset shard (no generator.json): " + in_quotes(root), "SHARD_DIR");
    if (!shards.empty()) {
      if (const auto difference = identity_difference(*identity, shards.front().identity))
        throw usage_error("the shard " + in_quotes(root) + " was generated with " + *difference +
                              " (as " + in_quotes(shards.front().root) +
                              " was); merge the shards of one plan only",
                          "SHARD_DIR");
    }
    shards.push_back({root, std::move(*identity)});
  }
  return shards;
}

bool complete_in(const fs::path& root, const SequenceKey& key) {
  return sequence_state(root, key) == SequenceState::complete;
}

// Decides, for every planned sequence, where it comes from; lists every problem found (damage,
// a sequence in two shards) before anything is placed.
std::vector<Source> plan_sources(const MergeOptions& options, const DatasetPlan& plan,
                                 const std::vector<Shard>& shards, OlderRecords older,
                                 std::vector<std::string>& missing) {
  std::vector<std::string> problems;
  std::vector<Source> sources;
  const FileCheck check = options.verify ? FileCheck::checksum : FileCheck::size;
  for (const PlannedSequence& sequence : plan.sequences) {
    Source source{&sequence};
    const std::string id = sequence.key.id();
    if (complete_in(options.out, sequence.key) &&
        !sequence_damage(options.out, sequence.key, sequence.frames, FileCheck::size, older)) {
      source.placed = true;
      sources.push_back(source);
      continue;
    }
    std::vector<const Shard*> holders;
    const Shard* in_progress = nullptr;
    for (const Shard& shard : shards) {
      if (complete_in(shard.root, sequence.key))
        holders.push_back(&shard);
      else if (sequence_state(shard.root, sequence.key) == SequenceState::partial)
        in_progress = &shard;
    }
    if (holders.size() > 1) {
      problems.push_back("sequence " + id + " is complete in both " + in_quotes(holders[0]->root) +
                         " and " + in_quotes(holders[1]->root) +
                         " (two shards with the same index?)");
      continue;
    }
    if (holders.empty()) {
      missing.push_back(id + (in_progress ? " (in progress in " + in_quotes(in_progress->root) + ")"
                                          : " (in no shard)"));
      continue;
    }
    if (const auto damage =
            sequence_damage(holders[0]->root, sequence.key, sequence.frames, check, older)) {
      problems.push_back(in_quotes(holders[0]->root) + ": sequence " + id + " is damaged (" +
                         *damage + "); resume that shard (generate --resume) before merging");
      continue;
    }
    source.shard = holders[0];
    sources.push_back(source);
  }
  if (!problems.empty()) {
    if (options.notice)
      for (const std::string& problem : problems) options.notice("merge: " + problem);
    throw Error(std::to_string(problems.size()) + " problem(s) in the shards, nothing merged; " +
                "first: " + problems.front())
        .file(options.out.string());
  }
  return sources;
}

// Copies `from` to `to` atomically, comparing the bytes with the record as they go.
void copy_file(const fs::path& from, const fs::path& to, const RecordedFile& recorded) {
  std::ifstream in(from, std::ios::binary);
  if (!in) throw Error(std::string("cannot read: ") + std::strerror(errno)).file(from.string());
  AtomicFileWriter writer(to, FileSync::none);
  std::vector<char> buffer(1 << 20);
  std::uint64_t hash = kFnv1a64OffsetBasis, bytes = 0;
  while (in) {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    const auto n = static_cast<std::size_t>(in.gcount());
    if (n == 0) break;
    const std::span chunk(reinterpret_cast<const unsigned char*>(buffer.data()), n);
    hash = fnv1a64(chunk, hash);
    bytes += n;
    writer.write(chunk);
  }
  if (bytes != recorded.bytes || hash != recorded.fnv1a64)
    throw Error("the file changed while it was merged (it no longer matches its record)")
        .file(from.string());
  writer.commit();
}

// Links (or copies) one file into OUT; returns whether it was copied.
bool place_file(const fs::path& from, const fs::path& to, const RecordedFile& recorded, bool copy) {
  std::error_code error;
  fs::create_directories(to.parent_path(), error);
  if (error)
    throw Error("cannot create the folder: " + error.message()).file(to.parent_path().string());
  fs::remove(to, error);  // left by a merge cut short: replaced, not trusted
  if (copy) {
    copy_file(from, to, recorded);
    return true;
  }
  if (::link(from.c_str(), to.c_str()) == 0) return false;
  const int reason = errno;
  if (reason != EXDEV && reason != EPERM && reason != EMLINK && reason != EOPNOTSUPP)
    throw Error(std::string("cannot link ") + in_quotes(from) + ": " + std::strerror(reason))
        .file(to.string());
  copy_file(from, to, recorded);
  return true;
}

std::string read_all(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  if (!in) throw Error("cannot read the sequence record").file(path.string());
  return text.str();
}

void sync_file_system(const fs::path& directory) {
  const int fd = ::open(directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0 || ::syncfs(fd) != 0) {
    const int reason = errno;
    if (fd >= 0) ::close(fd);
    throw Error(std::string("cannot sync to disk: ") + std::strerror(reason))
        .file(directory.string());
  }
  ::close(fd);
}

void place_sequence(const Source& source, const fs::path& out, bool copy, MergeResult& result) {
  const SequenceKey& key = source.sequence->key;
  const SequencePaths from = sequence_paths(source.shard->root, key);
  const SequencePaths to = sequence_paths(out, key);
  const SequenceRecord record = read_sequence_record(from.manifest);
  bool copied_any = false;
  for (const RecordedFile& file : *record.files) {
    const bool copied = place_file(source.shard->root / file.path, out / file.path, file, copy);
    copied_any = copied_any || copied;
    ++(copied ? result.files_copied : result.files_linked);
  }
  // The files reach the disk before the record that says they are complete.
  if (copied_any) sync_file_system(out);
  std::error_code error;
  fs::create_directories(to.manifest.parent_path(), error);
  write_file_atomically(to.manifest, read_all(from.manifest));
  ++result.sequences_placed;
}

}  // namespace

MergeResult merge_datasets(const MergeOptions& options) {
  const std::vector<Shard> shards = read_shards(options);
  // Without shards, OUT is a directory the shards shared: its sequences are checked and its
  // manifest assembled.
  const std::optional<nlohmann::json> out_identity = read_dataset_identity(options.out);
  if (shards.empty() && !out_identity)
    throw usage_error("OUT " + in_quotes(options.out) +
                          " is not a dataset (no generator.json) and no shard directory is given",
                      "SHARD_DIR");
  const fs::path identity_source = (shards.empty() ? options.out : shards.front().root);
  const nlohmann::json& identity = shards.empty() ? *out_identity : shards.front().identity;
  GeneratorOptions generator =
      options_from_identity(identity, (identity_source / "generator.json").string());
  generator.out = options.out;
  const DatasetPlan plan = plan_dataset(generator);
  if (identity.contains("sequences") && identity["sequences"] != plan.sequences.size())
    throw Error("generator.json plans " + identity["sequences"].dump() +
                " sequences, this version plans " + std::to_string(plan.sequences.size()))
        .file((identity_source / "generator.json").string());
  if (out_identity) {
    if (const auto difference = identity_difference(*out_identity, identity))
      throw usage_error("OUT " + in_quotes(options.out) + " holds a dataset generated with " +
                            *difference + "; merge into another directory",
                        "OUT");
  }
  const OlderRecords older =
      identity_predates_file_lists(identity) ? OlderRecords::accepted : OlderRecords::damaged;

  std::error_code error;
  fs::create_directories(options.out, error);
  if (error || !fs::is_directory(options.out))
    throw Error("cannot create the output directory" + (error ? ": " + error.message() : ""))
        .file(options.out.string());
  const DatasetLock lock(options.out);  // no generate or merge into OUT meanwhile
  MergeResult result;
  const std::vector<Source> sources = plan_sources(options, plan, shards, older, result.missing);
  if (!read_dataset_identity(options.out))
    write_file_atomically(options.out / "generator.json", identity.dump(2) + "\n");
  for (const Source& source : sources) {
    if (source.placed) {
      ++result.sequences_already;
      continue;
    }
    place_sequence(source, options.out, options.copy, result);
  }
  if (options.notice)
    options.notice("merge: " + std::to_string(result.sequences_placed) + " sequences placed (" +
                   std::to_string(result.files_linked) + " files linked, " +
                   std::to_string(result.files_copied) + " copied), " +
                   std::to_string(result.sequences_already) + " already in " +
                   options.out.string() + ", " + std::to_string(result.missing.size()) +
                   " missing");
  if (result.missing.empty()) result.dataset = finish_dataset(options.out, plan, {});
  return result;
}

}  // namespace icub::datasets
