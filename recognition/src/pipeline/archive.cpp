#include "recognition/archive.hpp"

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <vector>

#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "common/json_errors.hpp"

namespace icub::recognition {
namespace {

constexpr char kMagic[8] = {'I', 'C', 'U', 'B', 'R', 'E', 'C', '1'};

std::uint64_t fnv1a(const std::string& bytes) {
  std::uint64_t hash = 1469598103934665603ULL;
  for (unsigned char c : bytes) {
    hash ^= c;
    hash *= 1099511628211ULL;
  }
  return hash;
}

template <typename T>
void put(std::string& out, T value) {
  char raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));
  out.append(raw, sizeof(T));
}

void put_string32(std::string& out, const std::string& text) {
  put<std::uint32_t>(out, static_cast<std::uint32_t>(text.size()));
  out += text;
}

// Reads from a byte buffer; every read checks the remaining length so a truncated file fails
// with a clear message instead of reading garbage.
class Cursor {
 public:
  Cursor(const std::string& bytes, std::size_t end, const std::string& path)
      : bytes_(bytes), end_(end), path_(path) {}

  template <typename T>
  T get(const char* what) {
    need(sizeof(T), what);
    T value;
    std::memcpy(&value, bytes_.data() + position_, sizeof(T));
    position_ += sizeof(T);
    return value;
  }
  std::string get_string(std::uint64_t length, const char* what) {
    need(length, what);
    std::string text = bytes_.substr(position_, length);
    position_ += length;
    return text;
  }
  // rows × cols, if that many floats remain (divided, not multiplied: no overflow).
  std::uint64_t float_count(std::uint64_t rows, std::uint64_t cols, const char* what) {
    const std::uint64_t available = (end_ - position_) / sizeof(float);
    if (rows != 0 && cols != 0 && (rows > available || cols > available / rows)) fail(what);
    return rows * cols;
  }
  void get_floats(float* out, std::uint64_t count, const char* what) {
    if (count > (end_ - position_) / sizeof(float)) fail(what);
    if (count == 0) return;  // an empty matrix has no data pointer, and memcpy needs one
    std::memcpy(out, bytes_.data() + position_, count * sizeof(float));
    position_ += count * sizeof(float);
  }
  std::size_t position() const { return position_; }

 private:
  void need(std::uint64_t length, const char* what) {
    if (length > end_ - position_) fail(what);
  }
  [[noreturn]] void fail(const char* what) {
    throw Error(std::string("model file is truncated or corrupt (while reading ") + what + ")")
        .file(path_);
  }
  const std::string& bytes_;
  std::size_t end_;
  const std::string& path_;
  std::size_t position_ = 0;
};

}  // namespace

ArchiveWriter::ArchiveWriter(std::string kind, int version)
    : kind_(std::move(kind)), version_(version) {}

void ArchiveWriter::add(const std::string& name, const Eigen::MatrixXf& matrix) {
  if (!blobs_.emplace(name, matrix).second)
    throw Error("duplicate blob name in archive").field(name);
}

void ArchiveWriter::write(const std::string& path) const {
  std::string bytes(kMagic, sizeof(kMagic));
  put_string32(bytes, kind_);
  put<std::uint32_t>(bytes, static_cast<std::uint32_t>(version_));
  const std::string header_text = header_.dump();
  put<std::uint64_t>(bytes, header_text.size());
  bytes += header_text;
  put<std::uint64_t>(bytes, blobs_.size());
  for (const auto& [name, matrix] : blobs_) {
    put_string32(bytes, name);
    put<std::int64_t>(bytes, matrix.rows());
    put<std::int64_t>(bytes, matrix.cols());
    bytes.append(reinterpret_cast<const char*>(matrix.data()), matrix.size() * sizeof(float));
  }
  put<std::uint64_t>(bytes, fnv1a(bytes));

  try {
    write_file_atomically(path, bytes);
  } catch (const Error& e) {
    throw Error("cannot write the model file: " + e.message()).file(path);
  }
}

ArchiveReader ArchiveReader::read(const std::string& path, const std::string& kind, int version) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot open the model file").file(path);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.size() < sizeof(kMagic) + sizeof(std::uint64_t) ||
      std::memcmp(bytes.data(), kMagic, sizeof(kMagic)) != 0)
    throw Error("not an icub-twin recognition model file (bad magic)").file(path);
  const std::size_t body = bytes.size() - sizeof(std::uint64_t);
  std::uint64_t stored_checksum = 0;
  std::memcpy(&stored_checksum, bytes.data() + body, sizeof(stored_checksum));

  ArchiveReader reader;
  reader.path_ = path;
  Cursor cursor(bytes, body, path);
  cursor.get_string(sizeof(kMagic), "magic");
  const std::string file_kind = cursor.get_string(cursor.get<std::uint32_t>("kind"), "kind");
  const auto file_version = cursor.get<std::uint32_t>("version");
  if (file_kind != kind)
    throw Error("the file holds a '" + file_kind + "', not a '" + kind + "'").file(path);
  if (static_cast<int>(file_version) != version)
    throw Error("unsupported " + kind + " format version " + std::to_string(file_version) +
                " (this build reads version " + std::to_string(version) + ")")
        .file(path);
  if (fnv1a(bytes.substr(0, body)) != stored_checksum)
    throw Error("model file is corrupt or truncated (checksum mismatch)").file(path);
  const std::string header_text =
      cursor.get_string(cursor.get<std::uint64_t>("header length"), "header");
  try {
    reader.header_ = nlohmann::json::parse(header_text);
  } catch (const nlohmann::json::exception& e) {
    throw Error("model header is not valid JSON: " + describe_json_error(e)).file(path);
  }
  const auto blob_count = cursor.get<std::uint64_t>("blob count");
  for (std::uint64_t b = 0; b < blob_count; ++b) {
    const std::string name = cursor.get_string(cursor.get<std::uint32_t>("blob name"), "blob");
    const auto rows = cursor.get<std::int64_t>("blob rows");
    const auto cols = cursor.get<std::int64_t>("blob cols");
    if (rows < 0 || cols < 0) throw Error("negative matrix size in blob " + name).file(path);
    // Checked before allocating: a few corrupt bytes can declare a matrix of exabytes.
    const auto count = cursor.float_count(static_cast<std::uint64_t>(rows),
                                          static_cast<std::uint64_t>(cols), "blob data");
    Eigen::MatrixXf matrix(rows, cols);
    cursor.get_floats(matrix.data(), count, "blob data");
    reader.blobs_.emplace(name, std::move(matrix));
  }
  if (cursor.position() != body) throw Error("trailing bytes in the model file").file(path);
  return reader;
}

std::vector<std::string> ArchiveReader::names() const {
  std::vector<std::string> all;
  for (const auto& entry : blobs_) all.push_back(entry.first);
  return all;
}

const Eigen::MatrixXf& ArchiveReader::matrix(const std::string& name) const {
  const auto found = blobs_.find(name);
  if (found == blobs_.end()) throw Error("model file lacks the blob '" + name + "'").file(path_);
  return found->second;
}

}  // namespace icub::recognition
