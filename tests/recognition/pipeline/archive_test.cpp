// The versioned model container: round trip, wrong kind/version, corruption, truncation.
#include "recognition/archive.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "common/error.hpp"
#include "common/fnv1a.hpp"

namespace {

using namespace icub::recognition;

std::string temp_path(const std::string& name) {
  return ::testing::TempDir() + name;
}

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

// Whether a temporary of an atomic write of `path` (".<name>.tmp-…" beside it) is left behind.
bool temporary_left_beside(const std::filesystem::path& path) {
  const std::string prefix = "." + path.filename().string() + ".tmp";
  for (const auto& entry : std::filesystem::directory_iterator(path.parent_path()))
    if (entry.path().filename().string().starts_with(prefix)) return true;
  return false;
}

std::string write_sample(const std::string& name) {
  const std::string path = temp_path(name);
  ArchiveWriter out("thing", 3);
  out.header()["answer"] = 42;
  out.add("m", Eigen::MatrixXf::Identity(3, 2));
  out.write(path);
  return path;
}

void expect_error_naming(const std::string& path, const std::string& kind, int version,
                         const std::string& words) {
  try {
    ArchiveReader::read(path, kind, version);
    FAIL() << "expected an error for " << path;
  } catch (const icub::Error& e) {
    EXPECT_EQ(e.file().value_or(""), path);
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

TEST(Archive, RoundTrip) {
  const std::string path = write_sample("archive_roundtrip.bin");
  const ArchiveReader in = ArchiveReader::read(path, "thing", 3);
  EXPECT_EQ(in.header()["answer"], 42);
  EXPECT_EQ(in.matrix("m"), Eigen::MatrixXf::Identity(3, 2));
  EXPECT_THROW(in.matrix("absent"), icub::Error);
  std::remove(path.c_str());
}

TEST(Archive, WrongVersionOrKindIsRefused) {
  const std::string path = write_sample("archive_version.bin");
  expect_error_naming(path, "thing", 4, "version 3");
  expect_error_naming(path, "pipeline", 3, "not a 'pipeline'");
  std::remove(path.c_str());
}

TEST(Archive, CorruptTruncatedOrForeignFilesAreRefused) {
  const std::string path = write_sample("archive_corrupt.bin");
  const std::string good = read_bytes(path);
  std::string flipped = good;
  flipped[flipped.size() / 2] ^= 0x5a;
  write_bytes(path, flipped);
  expect_error_naming(path, "thing", 3, "corrupt");
  write_bytes(path, good.substr(0, good.size() - 13));
  expect_error_naming(path, "thing", 3, "corrupt");
  write_bytes(path, "hello, I am a text file");
  expect_error_naming(path, "thing", 3, "magic");
  std::remove(path.c_str());
  expect_error_naming(path, "thing", 3, "cannot open");
}

TEST(Archive, EmptyMatricesRoundTrip) {
  // No data to copy and no data pointer: memcpy from it was undefined (UBSan, nonnull).
  const std::string path = temp_path("archive_empty.bin");
  ArchiveWriter out("thing", 1);
  out.add("rows", Eigen::MatrixXf(0, 3));
  out.add("zz_cols", Eigen::MatrixXf(4, 0));  // last in the file: nothing after it
  out.write(path);
  const ArchiveReader in = ArchiveReader::read(path, "thing", 1);
  EXPECT_EQ(in.matrix("rows").cols(), 3);
  EXPECT_EQ(in.matrix("zz_cols").rows(), 4);
  std::remove(path.c_str());
}

TEST(Archive, AHugeDeclaredBlobIsRefusedBeforeItIsAllocated) {
  // A blob header declaring 2^40 × 2^40 floats in a file of a few bytes, with a valid checksum.
  const std::string path = write_sample("archive_huge_blob.bin");
  std::string bytes = read_bytes(path);
  const std::size_t body = bytes.size() - sizeof(std::uint64_t);
  const std::size_t rows_at = body - 3 * 2 * sizeof(float) - 2 * sizeof(std::int64_t);
  const std::int64_t huge = std::int64_t(1) << 40;
  std::memcpy(bytes.data() + rows_at, &huge, sizeof huge);
  std::memcpy(bytes.data() + rows_at + sizeof huge, &huge, sizeof huge);
  const std::uint64_t checksum =  // the archive's FNV-1a basis (archive.cpp)
      icub::fnv1a64(std::span(reinterpret_cast<const unsigned char*>(bytes.data()), body),
                    1469598103934665603ULL);
  std::memcpy(bytes.data() + body, &checksum, sizeof checksum);
  write_bytes(path, bytes);
  expect_error_naming(path, "thing", 3, "truncated or corrupt (while reading blob data)");
  std::remove(path.c_str());
}

TEST(Archive, WriteLeavesNoTemporaryFileBehind) {
  const std::string path = write_sample("archive_atomic.bin");
  EXPECT_FALSE(temporary_left_beside(path));
  std::remove(path.c_str());
  ArchiveWriter out("thing", 1);
  EXPECT_THROW(out.write("/nonexistent-dir/x.bin"), icub::Error);
}

}  // namespace
