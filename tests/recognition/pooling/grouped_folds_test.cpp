// Folds by group: every item in one fold, groups never split, classes balanced, a class with too
// few groups cut into blocks of consecutive items, seeded.
#include <gtest/gtest.h>

#include <map>
#include <set>

#include "common/error.hpp"
#include "recognition/pooling.hpp"

namespace {

using namespace icub::recognition;

// count[fold][class]
std::vector<std::vector<int>> counts(const std::vector<int>& fold, const std::vector<int>& labels,
                                     int folds, int classes) {
  std::vector<std::vector<int>> count(folds, std::vector<int>(classes, 0));
  for (std::size_t i = 0; i < fold.size(); ++i) {
    EXPECT_GE(fold[i], 0);
    EXPECT_LT(fold[i], folds);
    ++count.at(fold[i]).at(labels[i]);
  }
  return count;
}

TEST(GroupedFolds, WithoutGroupsEveryItemIsAloneAndClassesAreBalanced) {
  std::vector<int> labels;
  for (int i = 0; i < 30; ++i) labels.push_back(i % 3);
  const std::vector<int> fold = grouped_folds(labels, {}, 3, 5, 42);
  ASSERT_EQ(fold.size(), labels.size());
  for (const auto& per_fold : counts(fold, labels, 5, 3))
    for (int c : per_fold) EXPECT_EQ(c, 2);  // 10 per class over 5 folds
  EXPECT_EQ(fold, grouped_folds(labels, {}, 3, 5, 42));
  EXPECT_NE(fold, grouped_folds(labels, {}, 3, 5, 43));
}

TEST(GroupedFolds, AGroupIsNeverSplitAndClassesStayBalanced) {
  // Class 0: six groups of 4; class 1: groups of 8, 4, 4, 4, 4 (24 items each).
  std::vector<int> labels, groups;
  for (int g = 0; g < 6; ++g)
    for (int k = 0; k < 4; ++k) labels.push_back(0), groups.push_back(g);
  const int sizes[] = {8, 4, 4, 4, 4};
  for (int g = 0; g < 5; ++g)
    for (int k = 0; k < sizes[g]; ++k) labels.push_back(1), groups.push_back(10 + g);
  const std::vector<int> fold = grouped_folds(labels, groups, 2, 3, 7);
  std::map<int, std::set<int>> folds_of_group;
  for (std::size_t i = 0; i < fold.size(); ++i) folds_of_group[groups[i]].insert(fold[i]);
  for (const auto& [group, folds] : folds_of_group) EXPECT_EQ(folds.size(), 1u) << group;
  for (const auto& per_fold : counts(fold, labels, 3, 2))
    for (int c : per_fold) EXPECT_EQ(c, 8);  // 24 per class over 3 folds, dealt largest first
  EXPECT_NE(fold, grouped_folds(labels, groups, 2, 3, 8));  // the shuffle is seeded
}

TEST(GroupedFolds, AClassThatIsOneSequenceIsCutIntoConsecutiveBlocks) {
  // Two classes, each one group of 30 frames: three blocks of 10 consecutive frames each.
  std::vector<int> labels(60), groups(60, 0);
  for (int i = 0; i < 60; ++i) labels[i] = i / 30;
  const std::vector<int> fold = grouped_folds(labels, groups, 2, 3, 1);
  for (int c = 0; c < 2; ++c) {
    std::set<int> seen;
    int changes = 0;
    for (int i = 30 * c; i < 30 * c + 30; ++i) {
      seen.insert(fold[i]);
      if (i > 30 * c && fold[i] != fold[i - 1]) ++changes;
    }
    EXPECT_EQ(seen.size(), 3u);
    EXPECT_EQ(changes, 2);  // blocks, not interleaved frames
  }
  for (const auto& per_fold : counts(fold, labels, 3, 2))
    for (int c : per_fold) EXPECT_EQ(c, 10);
}

TEST(GroupedFolds, UnitsCutOnlyClassesWithTooFewGroups) {
  // Class 0 has three groups (kept), class 1 one group of 6 (cut into 3 blocks of 2).
  const std::vector<int> labels{0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 1};
  const std::vector<int> groups{5, 5, 6, 6, 7, 7, 9, 9, 9, 9, 9, 9};
  EXPECT_EQ(fold_units(labels, groups, 3), (std::vector<int>{0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5}));
  // The same group id in two classes is two groups.
  EXPECT_EQ(fold_units({0, 1, 0, 1}, {1, 1, 2, 2}, 2), (std::vector<int>{0, 1, 2, 3}));
}

TEST(GroupedFolds, MismatchedSizesAndBadFoldCountsAreRefused) {
  EXPECT_THROW(fold_units({0, 1, 1}, {0, 1}, 3), icub::Error);
  EXPECT_THROW(grouped_folds({0, 1}, {}, 2, 0, 1), icub::Error);
}

}  // namespace
