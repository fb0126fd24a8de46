// The shipped incremental scenario at a CI size: five objects taught one at a time (each shown
// twice); after each addition every known object is asked about. Checks the criteria, that each
// addition was an incremental update (add_class, no refit) and that accuracy is measured after each
// addition.
#include <gtest/gtest.h>

#include "scenario_test_support.hpp"

namespace icub::scenarios {
namespace {

using testing::metric;

TEST(IncrementalScenario, LearnsOneObjectAtATime) {
  ScenarioSpec spec = testing::shipped_scenario("incremental.yaml");
  testing::shorten(spec, 4.0, 1.2);
  const ScenarioResult result = run_scenario(spec);
  EXPECT_TRUE(result.success()) << testing::failed_criteria(result);
  for (int n = 2; n <= 5; ++n) {
    const std::string accuracy = "accuracy_after_class_" + std::to_string(n);
    const std::string update = "update_ms_class_" + std::to_string(n);
    ASSERT_TRUE(result.metrics.contains(accuracy)) << n;
    ASSERT_TRUE(result.metrics.contains(update)) << n;
    std::cout << "accuracy after class " << n << ": " << result.metrics.at(accuracy) << ", update "
              << result.metrics.at(update) << " ms\n";
  }
  // One fit (two classes, each shown twice), then three new classes, each an add_class and,
  // for its second showing, an add_examples.
  EXPECT_EQ(metric(result, "training_updates"), 7.0);
  int fits = 0, additions = 0, examples = 0;
  for (const auto& event : result.timeline) {
    fits += event.kind == "learn" && event.text.starts_with("fit");
    additions += event.kind == "learn" && event.text.find("add_class") != std::string::npos;
    examples += event.kind == "learn" && event.text.find("add_examples") != std::string::npos;
  }
  EXPECT_EQ(fits, 1);
  EXPECT_EQ(additions, 3);
  EXPECT_EQ(examples, 3);
}

}  // namespace
}  // namespace icub::scenarios
