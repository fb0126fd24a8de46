#include "cli/path_checks.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>

namespace icub::cli {
namespace {

namespace fs = std::filesystem;

// Appended piece by piece: GCC 12 warns wrongly (-Wrestrict) on "'" + string + "'".
std::string in_quotes(const fs::path& path) {
  std::string text = "'";
  text += path.string();
  text += '\'';
  return text;
}

// Creates and removes a temporary file in `folder`: the one test that sees permissions, ACLs,
// read-only mounts and a full inode table alike. Empty when a file could be created.
std::string creation_problem(const fs::path& folder) {
  std::string probe = (folder / ".icub-twin-write-check-XXXXXX").string();
  const int fd = ::mkstemp(probe.data());
  if (fd < 0) return "cannot create a file in " + in_quotes(folder) + ": " + std::strerror(errno);
  ::close(fd);
  ::unlink(probe.c_str());
  return {};
}

fs::path folder_of(const fs::path& file) {
  const fs::path parent = file.parent_path();
  return parent.empty() ? fs::path(".") : parent;
}

std::string check_output_file(const std::string& text) {
  if (text.empty()) return "the file name is empty";
  const fs::path path(text);
  std::error_code error;
  if (fs::is_directory(path, error)) return in_quotes(path) + " is a folder; give a file name";
  const fs::path folder = folder_of(path);
  if (!fs::exists(folder, error)) return "the folder " + in_quotes(folder) + " does not exist";
  if (!fs::is_directory(folder, error)) return in_quotes(folder) + " is not a folder";
  if (fs::exists(path, error) && ::access(path.c_str(), W_OK) != 0)
    return "cannot overwrite " + in_quotes(path) + ": " + std::strerror(errno);
  return creation_problem(folder);
}

std::string check_output_directory(const std::string& text) {
  if (text.empty()) return "the folder name is empty";
  fs::path folder = fs::absolute(fs::path(text)).lexically_normal();
  std::error_code error;
  if (fs::exists(folder, error)) {
    if (!fs::is_directory(folder, error)) return in_quotes(text) + " exists and is not a folder";
    return creation_problem(folder);
  }
  // The folder will be created: its nearest existing ancestor must be a writable folder.
  while (!fs::exists(folder, error) && folder.has_parent_path() && folder.parent_path() != folder)
    folder = folder.parent_path();
  if (!fs::is_directory(folder, error))
    return "cannot create " + in_quotes(text) + ": " + in_quotes(folder) + " is not a folder";
  return creation_problem(folder);
}

std::string check_input_file(const std::string& text) {
  const fs::path path(text);
  std::error_code error;
  if (!fs::exists(path, error)) return "no such file: " + in_quotes(path);
  if (fs::is_directory(path, error)) return in_quotes(path) + " is a folder, not a file";
  if (::access(path.c_str(), R_OK) != 0)
    return "cannot read " + in_quotes(path) + ": " + std::strerror(errno);
  return {};
}

std::string check_input_directory(const std::string& text) {
  const fs::path path(text);
  std::error_code error;
  if (!fs::exists(path, error)) return "no such folder: " + in_quotes(path);
  if (!fs::is_directory(path, error)) return in_quotes(path) + " is not a folder";
  return {};
}

}  // namespace

const CLI::Validator& output_file() {
  static const CLI::Validator validator(check_output_file, "FILE", "output file");
  return validator;
}

const CLI::Validator& output_directory() {
  static const CLI::Validator validator(check_output_directory, "DIR", "output folder");
  return validator;
}

const CLI::Validator& input_file() {
  static const CLI::Validator validator(check_input_file, "FILE", "input file");
  return validator;
}

const CLI::Validator& input_directory() {
  static const CLI::Validator validator(check_input_directory, "DIR", "input folder");
  return validator;
}

}  // namespace icub::cli
