// The house rules of the source tree (docs/architecture.md): the libraries' include arrows point
// one way, every folder stays small enough to find one's way in, and every header outside a
// library's private src/ is included by its path from the library's include/ folder; no library
// names a command-line flag.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
const fs::path source_root = ICUB_TWIN_SOURCE_DIR;

// Which of our libraries each library may include (tools and tests may include any).
const std::map<std::string, std::set<std::string>> allowed_includes = {
    {"common", {"common"}},
    {"perception", {"perception", "common"}},
    {"recognition", {"recognition", "common"}},
    {"sim", {"sim", "perception", "common"}},
    {"datasets", {"datasets", "sim", "perception", "common"}},
    {"scenarios", {"scenarios", "sim", "perception", "recognition", "common"}},
};

bool is_source(const fs::path& path) {
  const auto extension = path.extension();
  return extension == ".cpp" || extension == ".hpp";
}

std::vector<fs::path> sources_under(const fs::path& directory) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(directory)) {
    if (entry.is_regular_file() && is_source(entry.path())) files.push_back(entry.path());
  }
  return files;
}

// The first path component of every `#include "..."` of a file.
std::vector<std::string> quoted_include_roots(const fs::path& file) {
  static const std::regex include(R"re(^\s*#\s*include\s*"([^"/]+)/)re");
  std::vector<std::string> roots;
  std::ifstream in(file);
  std::string line;
  std::smatch match;
  while (std::getline(in, line)) {
    if (std::regex_search(line, match, include)) roots.push_back(match[1]);
  }
  return roots;
}

TEST(Architecture, NoLibraryIncludesAgainstTheArrows) {
  std::vector<std::string> violations;
  for (const auto& [library, allowed] : allowed_includes) {
    ASSERT_TRUE(fs::is_directory(source_root / library)) << library;
    for (const auto& file : sources_under(source_root / library)) {
      for (const auto& root : quoted_include_roots(file)) {
        if (!allowed_includes.contains(root)) continue;  // a private header: "coding/coders.hpp"
        if (!allowed.contains(root)) {
          violations.push_back(fs::relative(file, source_root).string() + " includes " + root);
        }
      }
    }
  }
  EXPECT_TRUE(violations.empty()) << [&] {
    std::string text;
    for (const auto& v : violations) text += v + "\n";
    return text;
  }();
}

TEST(Architecture, NoFolderHoldsMoreThanSixteenSources) {
  std::vector<std::string> crowded;
  for (const char* top :
       {"common", "perception", "recognition", "sim", "datasets", "scenarios", "tools", "tests"}) {
    for (const auto& entry : fs::recursive_directory_iterator(source_root / top)) {
      if (!entry.is_directory()) continue;
      int sources = 0;
      for (const auto& file : fs::directory_iterator(entry.path())) {
        if (file.is_regular_file() && is_source(file.path())) ++sources;
      }
      if (sources > 16) crowded.push_back(fs::relative(entry.path(), source_root).string());
    }
  }
  EXPECT_TRUE(crowded.empty()) << crowded.front();
}

TEST(Architecture, PrivateHeadersStayInTheirLibrary) {
  // A library's src/ headers are included as "<room>/<name>.hpp" from its own sources only (the
  // recognition kernel tests excepted); everything else includes "<library>/...".
  std::vector<std::string> violations;
  static const std::regex relative_include(R"re(^\s*#\s*include\s*"\.\./)re");
  for (const char* top :
       {"common", "perception", "recognition", "sim", "datasets", "scenarios", "tools", "tests"}) {
    for (const auto& file : sources_under(source_root / top)) {
      std::ifstream in(file);
      std::string line;
      while (std::getline(in, line)) {
        if (std::regex_search(line, relative_include))
          violations.push_back(fs::relative(file, source_root).string() + ": " + line);
      }
    }
  }
  EXPECT_TRUE(violations.empty()) << violations.front();
}

TEST(Architecture, LibrariesNeverNameCommandLineFlags) {
  // Errors name an option's dotted field ("dictionary.size"); tools/ maps fields to its flags.
  std::vector<std::string> violations;
  static const std::regex flag_literal(R"re("--[A-Za-z])re");
  for (const auto& [library, allowed] : allowed_includes) {
    for (const auto& file : sources_under(source_root / library)) {
      std::ifstream in(file);
      std::string line;
      for (int number = 1; std::getline(in, line); ++number) {
        if (std::regex_search(line, flag_literal))
          violations.push_back(fs::relative(file, source_root).string() + ":" +
                               std::to_string(number) + ": " + line);
      }
    }
  }
  EXPECT_TRUE(violations.empty()) << violations.front();
}

}  // namespace
