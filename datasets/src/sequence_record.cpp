#include "datasets/sequence_record.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "common/error.hpp"
#include "common/fnv1a.hpp"
#include "common/json_errors.hpp"
#include "common/json_integer.hpp"
#include "datasets/dataset_writer.hpp"

namespace icub::datasets {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr std::string_view kFilesKey = "sequence_files";
constexpr std::string_view kFramesKey = "sequence_frames";

std::uint64_t parse_hex(const std::string& text) {
  std::uint64_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value, 16);
  if (text.size() != 16 || error != std::errc() || end != text.data() + text.size())
    throw Error("expected 16 hex digits, got '" + text + "'").field("sequence_files.fnv1a64");
  return value;
}

template <typename T>
T whole_number(const json& j, const char* field) {
  try {
    return json_integer<T>(j);
  } catch (const Error& e) {
    throw Error("bad file list: " + e.message()).field(field);
  }
}

std::vector<RecordedFile> parse_files_line(const std::string& line, std::size_t& frames) {
  try {
    const json j = json::parse(line);
    std::vector<RecordedFile> files;
    for (const json& entry : j.at(kFilesKey)) {
      const std::string path = entry.at("path").get<std::string>();
      // Readers open, link and copy these paths: a record never points outside its dataset.
      const fs::path relative(path);
      if (path.empty() || relative.is_absolute() ||
          std::any_of(relative.begin(), relative.end(),
                      [](const fs::path& part) { return part == ".."; }))
        throw Error("'" + path + "' is not a path inside the dataset").field("sequence_files.path");
      files.push_back({path, whole_number<std::uint64_t>(entry.at("bytes"), "sequence_files.bytes"),
                       parse_hex(entry.at("fnv1a64").get<std::string>())});
    }
    frames = whole_number<std::size_t>(j.at(kFramesKey), "sequence_frames");
    return files;
  } catch (const json::exception& e) {
    throw Error("bad file list: " + describe_json_error(e)).field(std::string(kFilesKey));
  }
}

// A record without a file list: its frame count, and the images and crops its lines name.
std::optional<std::string> older_record_damage(const fs::path& root, const std::string& name,
                                               const SequenceRecord& record,
                                               std::optional<int> frames) {
  if (frames && record.manifest_lines.size() != std::size_t(*frames))
    return name + ": " + std::to_string(record.manifest_lines.size()) + " frame lines, expected " +
           std::to_string(*frames);
  for (const std::string& line : record.manifest_lines) {
    const ManifestRecord frame = parse_manifest_line(line);
    for (const std::string* file : {&frame.image, &frame.crop}) {
      if (file->empty()) continue;
      std::error_code error;
      const std::uintmax_t size = fs::file_size(root / *file, error);
      if (error) return *file + ": " + error.message();
      if (size == 0) return *file + ": empty";
    }
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::uint64_t> file_checksum(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::uint64_t hash = kFnv1a64OffsetBasis;
  std::vector<unsigned char> buffer(1 << 16);
  while (in) {
    in.read(reinterpret_cast<char*>(buffer.data()), std::streamsize(buffer.size()));
    hash = fnv1a64(std::span(buffer.data(), std::size_t(in.gcount())), hash);
  }
  if (in.bad()) return std::nullopt;
  return hash;
}

std::string fnv1a64_hex(std::uint64_t hash) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(hash));
  return text;
}

std::string sequence_files_line(const std::vector<RecordedFile>& files, std::size_t frames) {
  json list = json::array();
  for (const RecordedFile& f : files)
    list.push_back({{"path", f.path}, {"bytes", f.bytes}, {"fnv1a64", fnv1a64_hex(f.fnv1a64)}});
  json j = json::object();
  j[std::string(kFilesKey)] = std::move(list);
  j[std::string(kFramesKey)] = frames;
  return j.dump();  // keys sorted: the line starts with {"sequence_files":
}

bool is_sequence_files_line(std::string_view line) {
  return line.starts_with("{\"sequence_files\":");
}

SequenceRecord read_sequence_record(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot open the sequence record").file(path.string());
  SequenceRecord record;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    try {
      if (record.files) throw Error("a line after the file list");
      if (is_sequence_files_line(line)) {
        record.files = parse_files_line(line, record.frames);
        continue;
      }
      parse_manifest_line(line);  // a check: the manifest keeps the line as written
      record.manifest_lines.push_back(line);
    } catch (Error& e) {
      e.file(path.string()).line(number);
      throw;
    }
  }
  if (in.bad()) throw Error("cannot read the sequence record").file(path.string());
  return record;
}

std::optional<std::string> sequence_damage(const fs::path& root, const SequenceKey& key, int frames,
                                           FileCheck check, OlderRecords older) {
  return record_damage(root, sequence_paths(root, key).manifest, frames, check, older);
}

std::optional<std::string> record_damage(const fs::path& root, const fs::path& path,
                                         std::optional<int> frames, FileCheck check,
                                         OlderRecords older) {
  const std::string record_name = path.lexically_relative(root).generic_string();
  SequenceRecord record;
  try {
    record = read_sequence_record(path);
  } catch (const Error& e) {
    std::string reason = e.message();
    if (e.line()) reason = "line " + std::to_string(*e.line()) + ": " + reason;
    return record_name + ": " + reason;
  }
  if (!record.files && older == OlderRecords::accepted)
    return older_record_damage(root, record_name, record, frames);
  if (!record.files)
    return record_name + ": no file list (cut short, or written by an older version)";
  const std::size_t expected = frames ? std::size_t(*frames) : record.frames;
  if (record.frames != expected || record.manifest_lines.size() != expected)
    return record_name + ": " + std::to_string(record.manifest_lines.size()) +
           " frame lines, expected " + std::to_string(expected);
  for (const RecordedFile& file : *record.files) {
    const fs::path full = root / file.path;
    std::error_code error;
    const std::uintmax_t size = fs::file_size(full, error);
    if (error) return file.path + ": " + error.message();
    if (size != file.bytes)
      return file.path + ": " + std::to_string(size) + " bytes, recorded " +
             std::to_string(file.bytes);
    if (check == FileCheck::checksum) {
      const std::optional<std::uint64_t> hash = file_checksum(full);
      if (!hash) return file.path + ": cannot read it";
      if (*hash != file.fnv1a64)
        return file.path + ": checksum " + fnv1a64_hex(*hash) + ", recorded " +
               fnv1a64_hex(file.fnv1a64);
    }
  }
  return std::nullopt;
}

}  // namespace icub::datasets
