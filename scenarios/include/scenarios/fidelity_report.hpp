// Fidelity report — the twin's data against the real iCubWorld sets: the paper's accuracy
// tables for iCubWorld 1.0 (robot and human mode) and the Categorization set, replayed on the
// twin's datasets with the same methods, printed side by side with the differences.
//
// The real figures are the paper's (docs/fidelity.md restates them): coders with max pooling,
// poolings with LLC coding, BCE + MLCW, and for iCubWorld 1.0 the rows without spatial pyramid.
// A twin row is the mean (and sample standard deviation) of one comparison per seed
// (recognition/comparison.hpp); the report says for each row whether it lies within the
// tolerance of the real figure, and whether MLCW's lift over max pooling (LLC codes, pyramid) is at
// least half the real lift.
//
//   std::vector<recognition::ComparisonReport> runs = ...;      // one per seed, paper methods
//   FidelityTable table = fidelity_table(FidelitySet::icubworld1_human, runs);
//   std::cout << to_markdown({table});  write(to_json({table}));
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "recognition/comparison.hpp"

namespace icub::scenarios {

// The real sets of the paper's tables, and which twin dataset stands for each.
enum class FidelitySet { icubworld1_robot, icubworld1_human, categorization };
std::string to_string(FidelitySet set);  // "iCubWorld 1.0, robot mode", ...

// One accuracy the paper reports on a real set.
struct PaperFigure {
  std::string section;  // "coding" (with max pooling), "pooling" (LLC codes), "no pyramid"
  std::string method;   // the paper's name: "BOW + max", "MLCW", "BCE + MLCW"
  recognition::CoderType coder = recognition::CoderType::llc;
  recognition::PoolingType pooling = recognition::PoolingType::max;
  std::vector<int> levels{0, 1, 2};
  double accuracy = 0;  // fraction
};
// The paper's figures for a set, in the order of its table.
const std::vector<PaperFigure>& paper_figures(FidelitySet set);

struct FidelityRow {
  PaperFigure real;
  double twin_mean = 0, twin_std = 0;  // fractions; std 0 with one seed
  double difference() const { return twin_mean - real.accuracy; }
  bool within = false;  // |difference| <= tolerance
};

struct FidelityTable {
  FidelitySet set = FidelitySet::icubworld1_human;
  std::string twin_data;  // e.g. "hello-icubworld crops/human, train day 1 -> test day 2"
  int seeds = 0;
  double tolerance = 0.05;
  std::vector<FidelityRow> rows;
  // MLCW − max pooling with LLC codes and the pyramid: the paper's (pooling section) and the
  // twin's paired per-seed lift.
  double real_lift = 0, twin_lift_mean = 0, twin_lift_std = 0;
  bool lift_at_least_half() const { return twin_lift_mean >= 0.5 * real_lift; }
  int rows_within() const;
};

// The table of `set` from one comparison report per seed, each run with (at least) the paper's
// methods (recognition::paper_comparison_methods). icub::Error if a report lacks a method the
// table needs, or there are no reports.
FidelityTable fidelity_table(FidelitySet set,
                             const std::vector<recognition::ComparisonReport>& runs,
                             const std::string& twin_data, double tolerance = 0.05);

// Markdown: per table a heading, the rows (section, method, real, twin, difference, within) and
// the lift line; then one line per table of the criteria.
std::string to_markdown(const std::vector<FidelityTable>& tables);
// {"tables": [{"set", "twin_data", "seeds", "tolerance", "rows": [{"section", "method",
//   "coder", "pooling", "levels", "real", "twin_mean", "twin_std", "difference", "within"}],
//   "lift": {"real", "twin_mean", "twin_std", "at_least_half"}, "rows_within"}]}
nlohmann::json to_json(const std::vector<FidelityTable>& tables);

}  // namespace icub::scenarios
