// `icub-twin fidelity` end to end on a tiny hello-icubworld (10 frames per sequence, enough for
// every human-mode sequence to give a box; K = 16): both iCubWorld 1.0 tables with every real
// row, the JSON beside the Markdown, a second run that reuses the datasets and prints the same
// report (same seed, same bytes), and usage errors; categorization generating only the two sets
// it compares.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "support/run_command.hpp"

namespace {
namespace fs = std::filesystem;
using icub::testing::read_text_file;
using icub::testing::run_command;

const std::string cli = ICUB_TWIN_CLI;

int count(const std::string& text, const std::string& part) {
  int n = 0;
  for (auto at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

TEST(FidelityCommand, TablesJsonReuseAndUsageErrors) {
  const fs::path root = fs::temp_directory_path() / ("icub-fidelity-" + std::to_string(::getpid()));
  fs::remove_all(root);
  fs::create_directories(root);
  const std::string command = cli +
                              " fidelity --preset hello-icubworld --frames 10 --dict-size 16 " +
                              "--jobs 2 --out " + (root / "sets").string();
  const auto first = run_command(command + " --markdown " + (root / "a.md").string() + " --json " +
                                 (root / "a.json").string());
  ASSERT_EQ(first.exit_code, 0) << first.err;
  const std::string md = read_text_file((root / "a.md").string());
  EXPECT_EQ(md, first.out);
  EXPECT_EQ(count(md, "### iCubWorld 1.0, robot mode"), 1) << md;
  EXPECT_EQ(count(md, "### iCubWorld 1.0, human mode"), 1) << md;
  EXPECT_EQ(count(md, "| coding | BOW + max | 82.8 | "), 1) << md;
  EXPECT_EQ(count(md, "| coding | BOW + max | 69.4 | "), 1) << md;
  EXPECT_EQ(count(md, "| pooling | BCE + MLCW | "), 2) << md;
  EXPECT_EQ(count(md, "| no pyramid | "), 6) << md;
  EXPECT_EQ(count(md, "MLCW over max pooling (LLC codes, pyramid): real +3.8"), 1) << md;
  EXPECT_EQ(count(md, "MLCW over max pooling (LLC codes, pyramid): real +2.9"), 1) << md;
  EXPECT_TRUE(fs::exists(root / "sets" / "hello-icubworld-seed1" / "summary.json"));

  const nlohmann::json json = nlohmann::json::parse(read_text_file((root / "a.json").string()));
  ASSERT_EQ(json["tables"].size(), 2u);
  EXPECT_EQ(json["tables"][0]["rows"].size(), 11u);
  EXPECT_EQ(json["tables"][1]["set"], "iCubWorld 1.0, human mode");
  for (const auto& row : json["tables"][1]["rows"]) {
    const double twin = row["twin_mean"].get<double>();
    EXPECT_GE(twin, 0.0);
    EXPECT_LE(twin, 1.0);
    EXPECT_NEAR(row["difference"].get<double>(), twin - row["real"].get<double>(), 1e-12);
  }

  const auto again = run_command(command);
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(again.out, md);
  EXPECT_NE(again.err.find("28 sequences were already complete"), std::string::npos) << again.err;

  const auto transformations =
      run_command(cli + " fidelity --preset transformations --out " + root.string());
  EXPECT_EQ(transformations.exit_code, 2);
  EXPECT_NE(transformations.err.find("--preset"), std::string::npos) << transformations.err;
  const auto no_out = run_command(cli + " fidelity --preset categorization");
  EXPECT_EQ(no_out.exit_code, 2);
  EXPECT_NE(no_out.err.find("--out"), std::string::npos) << no_out.err;
  fs::remove_all(root);
}

// Categorization: only the train and categorization sets are generated (40 of 130 sequences).
TEST(FidelityCommand, CategorizationGeneratesTheTwoSetsItCompares) {
  const fs::path root =
      fs::temp_directory_path() / ("icub-fidelity-cat-" + std::to_string(::getpid()));
  fs::remove_all(root);
  const std::string fidelity = cli +
                               " fidelity --preset categorization --frames 10 --dict-size 16 " +
                               "--dict-samples 20000 --jobs 2 --out ";
  const auto two_sets = run_command(fidelity + (root / "new").string());
  ASSERT_EQ(two_sets.exit_code, 0) << two_sets.err;
  EXPECT_EQ(count(two_sets.out, "### iCubWorld Categorization"), 1) << two_sets.out;
  EXPECT_EQ(count(two_sets.out, "| coding | BOW + max | 43.6 | "), 1) << two_sets.out;
  EXPECT_EQ(count(two_sets.out, "| no pyramid | "), 0) << two_sets.out;
  const fs::path made = root / "new" / "categorization-seed1";
  EXPECT_TRUE(fs::is_directory(made / "crops" / "categorization"));
  EXPECT_FALSE(fs::exists(made / "frames" / "demonstrator"));
  EXPECT_FALSE(fs::exists(made / "frames" / "robot"));
  std::size_t records = 0;
  for (const auto& entry : fs::recursive_directory_iterator(made / "sequences"))
    records += entry.path().extension() == ".jsonl" ? 1 : 0;
  EXPECT_EQ(records, 40u);

  fs::remove_all(root);
}

}  // namespace
