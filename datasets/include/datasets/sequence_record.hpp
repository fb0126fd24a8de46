// The record of a complete sequence, DIR/sequences/<id>.jsonl, and how --resume checks it.
//
// A record holds one manifest line per frame (dataset_writer.hpp), then one last line listing
// every file the sequence wrote — its frames (both eyes), its crops and its img_info.txt — with
// the size and the FNV-1a 64 checksum of the bytes as they were encoded in memory:
//   {"sequence_files": [{"bytes": n, "fnv1a64": "16 hex digits", "path": "frames/.../00000.png"},
//                       ...], "sequence_frames": n}
// (paths relative to the dataset root). assemble_manifest() leaves that line out of
// DIR/manifest.jsonl. Records written before the file list existed have no such line; nothing
// tells them from a record cut at a line boundary, so they count as damaged unless the dataset
// is that old (its generator.json has no "format"): then the checks are what such a record
// allows — its frame count, and every image and crop it names exists and is not empty.
//
//   const SequenceRecord record = read_sequence_record(paths.manifest);  // throws file:line
//   if (auto damage = sequence_damage(root, key, 20, FileCheck::size)) redo(key, *damage);
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "datasets/dataset_layout.hpp"

namespace icub::datasets {

// Checksums are FNV-1a 64 (common/fnv1a.hpp), written as 16 lower-case hex digits.
std::string fnv1a64_hex(std::uint64_t hash);
// The checksum of a file, read in chunks; none if it cannot be read.
std::optional<std::uint64_t> file_checksum(const std::filesystem::path& path);

struct RecordedFile {
  std::string path;  // relative to the dataset root
  std::uint64_t bytes = 0;
  std::uint64_t fnv1a64 = 0;
  bool operator==(const RecordedFile&) const = default;
};

// The last line of a record (no newline).
std::string sequence_files_line(const std::vector<RecordedFile>& files, std::size_t frames);
// Whether a line of a record is its file list (the line sequence_files_line writes).
bool is_sequence_files_line(std::string_view line);

struct SequenceRecord {
  std::vector<std::string> manifest_lines;  // each one parses as a ManifestRecord
  // The file list; none for a record without one (written before it existed, or cut short).
  std::optional<std::vector<RecordedFile>> files;
  std::size_t frames = 0;  // what the file list says; 0 without one
};

// Reads and checks a record: every manifest line parses, the file list (if any) is the last line
// and well-formed. icub::Error naming the file and line otherwise.
SequenceRecord read_sequence_record(const std::filesystem::path& path);

enum class FileCheck {
  size,      // every listed file exists with its recorded size (a stat per file)
  checksum,  // and its bytes have the recorded checksum (reads every file)
};

// Records without a file list: damaged, or (in a dataset written before file lists) checked
// as far as they allow.
enum class OlderRecords { damaged, accepted };

// What is wrong with a complete sequence, "<file>: <reason>" (the file relative to root), or
// none if its record parses, has a file list, lists `frames` frames and every listed file passes
// `check`.
std::optional<std::string> sequence_damage(const std::filesystem::path& root,
                                           const SequenceKey& key, int frames, FileCheck check,
                                           OlderRecords older = OlderRecords::damaged);
// The same for the record at `record` (a DIR/sequences/<id>.jsonl); without `frames`, the
// record's own count is only checked against its frame lines.
std::optional<std::string> record_damage(const std::filesystem::path& root,
                                         const std::filesystem::path& record,
                                         std::optional<int> frames, FileCheck check,
                                         OlderRecords older = OlderRecords::damaged);

}  // namespace icub::datasets
