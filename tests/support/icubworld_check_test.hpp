// What the tests of the checker of released iCubWorld trees and of the twin's preset trees share:
// assertions on its report (a deviation of a rule at a path and line, alone or among others, the
// whole report listed when it is not there) and a fixture that writes a tree (ReleaseTree,
// PresetTree) into a folder of the test's own.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>

#include "datasets/icubworld_release_check.hpp"

namespace icub::testing {

// The report's deviations, a line each as `dataset check` prints them.
inline std::string listing(const datasets::ReleaseCheckReport& report) {
  std::string text;
  for (const datasets::ReleaseDeviation& d : report.deviations)
    text += d.path + ":" + std::to_string(d.line) + ": [" + d.rule + "] " + d.message + "\n";
  return text.empty() ? "(no deviations)\n" : text;
}

// A deviation of `rule` at `path` (and at `line` when it is not -1).
inline ::testing::AssertionResult has(const datasets::ReleaseCheckReport& report,
                                      const std::string& rule, const std::string& path,
                                      int line = -1) {
  for (const datasets::ReleaseDeviation& d : report.deviations)
    if (d.rule == rule && d.path == path && (line < 0 || d.line == line))
      return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "no [" << rule << "] at " << path << ":" << line << " among\n"
         << listing(report);
}

// That deviation, and no deviation of another rule.
inline ::testing::AssertionResult only(const datasets::ReleaseCheckReport& report,
                                       const std::string& rule, const std::string& path,
                                       int line = -1) {
  ::testing::AssertionResult found = has(report, rule, path, line);
  if (!found) return found;
  for (const datasets::ReleaseDeviation& d : report.deviations)
    if (d.rule != rule)
      return ::testing::AssertionFailure() << "[" << rule << "] and others:\n" << listing(report);
  return ::testing::AssertionSuccess();
}

// The tree `Tree` written into icub-<name>-<pid>-<suite>-<test> under the temporary directory
// before each test, and that folder removed after it with `<folder>-outside` (where a test puts
// what its links lead out of the tree to) and whatever permissions the test took away.
template <class Tree>
class TreeCheckTest : public ::testing::Test {
 protected:
  template <class... TreeArguments>
  explicit TreeCheckTest(const std::string& name, TreeArguments... tree_arguments)
      : root_(folder(name)), tree_(root_, tree_arguments...) {}

  void SetUp() override {
    std::filesystem::remove_all(root_);
    tree_.write();
  }
  void TearDown() override {
    namespace fs = std::filesystem;
    std::error_code error;
    for (const auto& entry : fs::recursive_directory_iterator(root_, error))
      fs::permissions(entry.path(), fs::perms::owner_all, fs::perm_options::add, error);
    fs::remove_all(root_, error);
    fs::remove_all(root_.string() + "-outside", error);
  }
  // A path in the tree as the report names it.
  std::string rel(const std::filesystem::path& path) const {
    return path.lexically_relative(root_).generic_string();
  }

  const std::filesystem::path root_;
  const Tree tree_;

 private:
  static std::filesystem::path folder(const std::string& name) {
    const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
    return std::filesystem::temp_directory_path() /
           ("icub-" + name + "-" + std::to_string(::getpid()) + "-" + test->test_suite_name() +
            "-" + test->name());
  }
};

}  // namespace icub::testing
