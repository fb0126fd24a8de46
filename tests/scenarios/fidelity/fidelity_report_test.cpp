// The fidelity report on made-up comparison reports: the real figures per set, the twin's mean
// and spread over seeds, the differences, the tolerance, MLCW's lift against half the real one,
// the Markdown and JSON, and the error for a comparison without the paper's rows.
#include "scenarios/fidelity_report.hpp"

#include <gtest/gtest.h>

#include "common/error.hpp"

namespace {

using icub::scenarios::fidelity_table;
using icub::scenarios::FidelitySet;
using icub::scenarios::FidelityTable;
using icub::scenarios::paper_figures;
using namespace icub::recognition;

// A report with the paper's rows; each row's accuracy is its real figure on `set` plus `offset`
// (LLC + MLCW gets `mlcw_offset` instead).
ComparisonReport report_near(FidelitySet set, double offset, double mlcw_offset) {
  ComparisonReport report;
  for (const MethodSpec& m : paper_comparison_methods()) {
    MethodResult row;
    row.method = m;
    row.accuracy = 0.5;
    for (const auto& f : paper_figures(set))
      if (f.coder == m.coder && f.pooling == m.pooling && f.levels == m.levels)
        row.accuracy = f.accuracy + offset;
    if (m.coder == CoderType::llc && m.pooling == PoolingType::mlcw)
      row.accuracy += mlcw_offset - offset;
    report.rows.push_back(row);
  }
  return report;
}

TEST(FidelityReport, RealFiguresPerSet) {
  const auto& robot = paper_figures(FidelitySet::icubworld1_robot);
  const auto& human = paper_figures(FidelitySet::icubworld1_human);
  const auto& categorization = paper_figures(FidelitySet::categorization);
  ASSERT_EQ(robot.size(), 11u);
  ASSERT_EQ(human.size(), 11u);
  ASSERT_EQ(categorization.size(), 8u);  // no figures without the pyramid
  EXPECT_EQ(robot[0].method, "BOW + max");
  EXPECT_EQ(robot[0].coder, CoderType::vq);
  EXPECT_DOUBLE_EQ(robot[0].accuracy, 0.828);
  EXPECT_DOUBLE_EQ(human[6].accuracy, 0.783);  // MLCW (LLC), human mode
  EXPECT_EQ(human[10].pooling, PoolingType::mlcw_fsr);
  EXPECT_DOUBLE_EQ(categorization[7].accuracy, 0.501);  // BCE + MLCW
}

TEST(FidelityReport, DifferencesToleranceAndLift) {
  // Every row 3 points above the real figure, except LLC + MLCW: seeds +2 and +8 around it.
  const std::vector<ComparisonReport> runs{report_near(FidelitySet::icubworld1_human, 0.03, 0.02),
                                           report_near(FidelitySet::icubworld1_human, 0.03, 0.08)};
  const FidelityTable t = fidelity_table(FidelitySet::icubworld1_human, runs, "twin human", 0.05);
  ASSERT_EQ(t.rows.size(), 11u);
  EXPECT_EQ(t.seeds, 2);
  EXPECT_NEAR(t.rows[0].difference(), 0.03, 1e-9);
  EXPECT_TRUE(t.rows[0].within);
  EXPECT_NEAR(t.rows[0].twin_std, 0.0, 1e-12);
  const auto& mlcw = t.rows[6];
  EXPECT_EQ(mlcw.real.method, "MLCW (LLC)");
  EXPECT_NEAR(mlcw.difference(), 0.05, 1e-9);  // mean of +2 and +8
  EXPECT_NEAR(mlcw.twin_std, 0.0424264, 1e-6);
  EXPECT_TRUE(mlcw.within);
  // The twin's LLC + max is one row, compared with both real lines (73.2 and 75.37).
  EXPECT_NEAR(t.rows[2].twin_mean, t.rows[4].twin_mean, 1e-12);
  EXPECT_NEAR(t.real_lift, 0.783 - 0.7537, 1e-9);
  // The made-up max row is the pooling line (75.37) + 3, so the coding line (73.2) is 5.17 off;
  // twin MLCW is 78.3 + 5.
  EXPECT_NEAR(t.rows[2].difference(), 0.0517, 1e-9);
  EXPECT_FALSE(t.rows[2].within);
  EXPECT_NEAR(t.twin_lift_mean, (0.783 + 0.05) - (0.7537 + 0.03), 1e-9);
  EXPECT_TRUE(t.lift_at_least_half());
  EXPECT_EQ(t.rows_within(), 10);

  // A tighter tolerance drops the rows 3 points off; a lower MLCW loses the lift.
  const FidelityTable tight = fidelity_table(FidelitySet::icubworld1_human, runs, "x", 0.01);
  EXPECT_EQ(tight.rows_within(), 0);
  const FidelityTable flat = fidelity_table(
      FidelitySet::categorization, {report_near(FidelitySet::categorization, 0.0, -0.03)}, "x");
  EXPECT_FALSE(flat.lift_at_least_half());
  EXPECT_NEAR(flat.twin_lift_mean, (0.494 - 0.03) - 0.438, 1e-9);
  EXPECT_NEAR(flat.real_lift, 0.494 - 0.438, 1e-9);
}

TEST(FidelityReport, MarkdownAndJson) {
  const FidelityTable t =
      fidelity_table(FidelitySet::icubworld1_robot,
                     {report_near(FidelitySet::icubworld1_robot, -0.07, 0.0)}, "hello robot crops");
  const std::string md = icub::scenarios::to_markdown({t});
  EXPECT_NE(md.find("### iCubWorld 1.0, robot mode"), std::string::npos) << md;
  EXPECT_NE(md.find("| coding | BOW + max | 82.8 | 75.8 | -7.0 | **no** |"), std::string::npos)
      << md;
  EXPECT_NE(md.find("| pooling | MLCW (LLC) | 87.1 | 87.1 | +0.0 | yes |"), std::string::npos)
      << md;
  EXPECT_NE(md.find("1 of 11 rows within ±5.0 points"), std::string::npos) << md;
  const nlohmann::json json = icub::scenarios::to_json({t});
  ASSERT_EQ(json["tables"].size(), 1u);
  EXPECT_EQ(json["tables"][0]["rows"].size(), 11u);
  EXPECT_EQ(json["tables"][0]["rows"][0]["coder"], "vq");
  EXPECT_NEAR(json["tables"][0]["rows"][0]["difference"].get<double>(), -0.07, 1e-9);
  EXPECT_EQ(json["tables"][0]["rows_within"], 1);
  EXPECT_TRUE(json["tables"][0]["lift"]["at_least_half"].get<bool>());
}

TEST(FidelityReport, AComparisonWithoutThePapersRowsIsAnError) {
  ComparisonReport lift_only;
  for (const MethodSpec& m : parse_methods("lift")) {
    MethodResult row;
    row.method = m;
    lift_only.rows.push_back(row);
  }
  try {
    fidelity_table(FidelitySet::icubworld1_human, {lift_only}, "x");
    FAIL() << "expected an error";
  } catch (const icub::Error& e) {
    EXPECT_NE(std::string(e.what()).find("no row vq+max L0,1,2"), std::string::npos) << e.what();
  }
  EXPECT_THROW(fidelity_table(FidelitySet::icubworld1_human, {}, "x"), icub::Error);
}

}  // namespace
