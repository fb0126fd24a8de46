// Folds that keep related images together — the cross-fitting of MLCW's mid-level classifiers
// (mlcw_pooler.hpp) and its d_S validation deal GROUPS of training images to folds, not images.
//
// Why: frames of one video sequence (or photographs of one product) are near-duplicates. Dealt
// one by one, a frame's neighbours land in the other folds, so the mid-level classifiers that
// weight it have seen almost the same image, and its training-time confidences are far higher
// than a test image's; the final classifier then learns to trust the feature-space block more
// than it deserves. A group is whatever makes images related: the sequence, the instance, the
// image and its flipped copy (docs/tuning.md#mlcw-cross-fitting-by-group).
//
// A class with fewer groups than folds (a twin class folder that is one sequence) has each of its
// groups cut into `folds` blocks of consecutive items (frames in file order), so only the frames
// at the blocks' borders have a near neighbour on the other side.
//
//   std::vector<int> groups = folder.groups();                 // dataset.hpp
//   std::vector<int> fold = grouped_folds(labels, groups, n_classes, 3, seed);
#pragma once

#include <cstdint>
#include <vector>

namespace icub::recognition {

// The groups refined so that every class has at least `folds` of them where it has that many
// items: a class with fewer distinct groups has each cut into `folds` blocks of consecutive
// items. Returns one unit id per item (0, 1, ... in order of first appearance). Empty `groups`:
// every item its own unit. Throws icub::Error when the sizes disagree or folds < 1.
std::vector<int> fold_units(const std::vector<int>& labels, const std::vector<int>& groups,
                            int folds);

// The fold of each item: per class, its units (fold_units) shuffled (seeded), then dealt largest
// first, each to the fold holding the fewest items of the class (ties: fewest items overall,
// then the lowest fold), so a unit is never split and the classes stay balanced across folds.
std::vector<int> grouped_folds(const std::vector<int>& labels, const std::vector<int>& groups,
                               int n_classes, int folds, std::uint64_t seed);

}  // namespace icub::recognition
