// Tests of `icub-twin objects`: the table and JSON lines list the catalogue, filters work, a bad
// set or category is a usage error (exit 2) naming the sets or close categories, --sheet writes a
// PNG.
#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "support/run_command.hpp"

namespace {

using icub::testing::run_command;

int count_lines(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) n += !line.empty();
  return n;
}

TEST(ObjectsCommand, ListsTheCatalogueAsTableAndJsonLines) {
  const auto all = run_command(std::string(ICUB_TWIN_CLI) + " objects --json");
  ASSERT_EQ(all.exit_code, 0) << all.err;
  EXPECT_GE(count_lines(all.out), 47);
  EXPECT_NE(all.out.find("\"name\":\"mug_2\""), std::string::npos);
  const auto mugs =
      run_command(std::string(ICUB_TWIN_CLI) + " objects --set categorization --category mug");
  ASSERT_EQ(mugs.exit_code, 0) << mugs.err;
  EXPECT_EQ(count_lines(mugs.out), 4);
  const auto icw = run_command(std::string(ICUB_TWIN_CLI) + " objects --set icubworld1");
  EXPECT_EQ(count_lines(icw.out), 7);
  EXPECT_NE(icw.out.find("octopus"), std::string::npos);
  // The iCubWorld Transformations set: 20 categories x 10; its mugs are a category of their own
  // set (both sets have a "mug" category).
  const auto icwt = run_command(std::string(ICUB_TWIN_CLI) + " objects --set icwt");
  ASSERT_EQ(icwt.exit_code, 0) << icwt.err;
  EXPECT_EQ(count_lines(icwt.out), 200);
  EXPECT_NE(icwt.out.find("squeezer10"), std::string::npos);
  const auto icwt_mugs =
      run_command(std::string(ICUB_TWIN_CLI) + " objects --set icwt --category mug");
  EXPECT_EQ(count_lines(icwt_mugs.out), 10);
  const auto all_mugs = run_command(std::string(ICUB_TWIN_CLI) + " objects --category mug");
  EXPECT_EQ(count_lines(all_mugs.out), 14);
  // One instance of each category: the contact sheet of docs/objects.md.
  const auto firsts = run_command(std::string(ICUB_TWIN_CLI) + " objects --set icwt --instance 1");
  ASSERT_EQ(firsts.exit_code, 0) << firsts.err;
  EXPECT_EQ(count_lines(firsts.out), 20);
  EXPECT_NE(firsts.out.find("sprayer1 "), std::string::npos) << firsts.out;
  EXPECT_EQ(firsts.out.find("sprayer2 "), std::string::npos) << firsts.out;
}

TEST(ObjectsCommand, BadFiltersAreUsageErrors) {
  const auto category = run_command(std::string(ICUB_TWIN_CLI) + " objects --category mugg");
  EXPECT_EQ(category.exit_code, 2);
  EXPECT_NE(category.err.find("--category"), std::string::npos) << category.err;
  EXPECT_NE(category.err.find("mug"), std::string::npos) << category.err;
  const auto instance =
      run_command(std::string(ICUB_TWIN_CLI) + " objects --set icubworld1 --instance 3");
  EXPECT_EQ(instance.exit_code, 2);
  EXPECT_NE(instance.err.find("--instance"), std::string::npos) << instance.err;
  const auto set = run_command(std::string(ICUB_TWIN_CLI) + " objects --set nothing");
  EXPECT_EQ(set.exit_code, 2);
  EXPECT_NE(set.err.find("categorization, icubworld1, icwt"), std::string::npos) << set.err;
  const auto catalogue =
      run_command(std::string(ICUB_TWIN_CLI) + " objects --catalogue /nonexistent.yaml");
  EXPECT_EQ(catalogue.exit_code, 2);  // a missing input named on the command line
  EXPECT_NE(catalogue.err.find("/nonexistent.yaml"), std::string::npos) << catalogue.err;
}

TEST(ObjectsCommand, SheetWritesAPngWithOneViewPerObject) {
  const std::string path =
      (std::filesystem::temp_directory_path() / "icub-twin-objects-sheet-test.png").string();
  std::filesystem::remove(path);
  const auto r = run_command(std::string(ICUB_TWIN_CLI) +
                             " objects --category ball --tile 64 --sheet " + path);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const cv::Mat sheet = cv::imread(path);
  ASSERT_FALSE(sheet.empty());
  EXPECT_EQ(sheet.cols, 4 * 64);
  EXPECT_GT(sheet.rows, 64);
  std::filesystem::remove(path);
}

}  // namespace
