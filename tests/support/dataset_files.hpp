// The files of a generated dataset as bytes, for tests that compare two datasets.
#pragma once

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

namespace icub::testing {

inline std::string read_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Every regular file under root (relative path → bytes), without the run-dependent summary.
inline std::map<std::string, std::string> dataset_files(const std::filesystem::path& root) {
  std::map<std::string, std::string> files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root))
    if (entry.is_regular_file() && entry.path().filename() != "summary.json")
      files[entry.path().lexically_relative(root).generic_string()] = read_bytes(entry.path());
  return files;
}

}  // namespace icub::testing
