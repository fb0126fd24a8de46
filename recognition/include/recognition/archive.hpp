// Archive — the versioned container every saved recognition model uses (pipeline, classifiers,
// poolers): a JSON header describing the model plus named binary float matrices.
//
// Layout on disk (little-endian):
//   "ICUBREC1"            8 bytes magic
//   u32 kind length, kind  what the file holds, e.g. "pipeline"
//   u32 version            the writer's format version for that kind
//   u64 header length, JSON header (UTF-8)
//   u64 blob count, then per blob: u32 name length, name, i64 rows, i64 cols, rows·cols float32
//   u64 FNV-1a checksum of every byte before it
// A reader refuses (icub::Error naming the file) a missing file, a wrong magic or kind, a version
// other than the one it reads, a truncated file or a checksum mismatch. Writing is atomic
// (common/atomic_file.hpp), so a crash never leaves a half-written model.
//
//   ArchiveWriter out("pipeline", 1);
//   out.header()["classes"] = names;  out.add("dictionary", atoms);  out.write(path);
//   ArchiveReader in = ArchiveReader::read(path, "pipeline", 1);
//   Eigen::MatrixXf atoms = in.matrix("dictionary");
#pragma once

#include <Eigen/Core>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace icub::recognition {

class ArchiveWriter {
 public:
  ArchiveWriter(std::string kind, int version);
  nlohmann::json& header() { return header_; }
  void add(const std::string& name, const Eigen::MatrixXf& matrix);  // names must be unique
  void write(const std::string& path) const;                         // atomic; throws icub::Error

 private:
  std::string kind_;
  int version_;
  nlohmann::json header_ = nlohmann::json::object();
  std::map<std::string, Eigen::MatrixXf> blobs_;
};

class ArchiveReader {
 public:
  // Throws icub::Error (file = path) if the file is not a valid archive of `kind` at `version`.
  static ArchiveReader read(const std::string& path, const std::string& kind, int version);
  const nlohmann::json& header() const { return header_; }
  bool has(const std::string& name) const { return blobs_.count(name) != 0; }
  // Throws icub::Error naming the file and the blob if it is absent.
  const Eigen::MatrixXf& matrix(const std::string& name) const;
  std::vector<std::string> names() const;  // every blob, in name order
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  nlohmann::json header_;
  std::map<std::string, Eigen::MatrixXf> blobs_;
};

}  // namespace icub::recognition
