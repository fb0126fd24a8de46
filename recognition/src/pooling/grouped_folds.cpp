// Folds by group (grouped_folds in pooling.hpp).
#include <algorithm>
#include <map>
#include <random>
#include <string>

#include "common/error.hpp"
#include "recognition/pooling.hpp"

namespace icub::recognition {

std::vector<int> fold_units(const std::vector<int>& labels, const std::vector<int>& groups,
                            int folds) {
  if (folds < 1) throw usage_error("folds must be ≥ 1", "folds");
  if (!groups.empty() && groups.size() != labels.size())
    throw Error("one group per item is needed: " + std::to_string(groups.size()) + " groups for " +
                std::to_string(labels.size()) + " items")
        .field("groups");
  const std::size_t n = labels.size();
  std::vector<int> unit(n);
  if (groups.empty()) {
    for (std::size_t i = 0; i < n; ++i) unit[i] = static_cast<int>(i);
    return unit;
  }
  // Members of each (class, group), in item order; classes with too few groups are cut.
  std::map<std::pair<int, int>, std::vector<std::size_t>> members;
  std::map<int, int> groups_of_class;
  for (std::size_t i = 0; i < n; ++i) {
    auto& list = members[{labels[i], groups[i]}];
    if (list.empty()) ++groups_of_class[labels[i]];
    list.push_back(i);
  }
  std::map<std::pair<std::pair<int, int>, int>, int> id;  // ((class, group), block) → unit
  std::vector<std::pair<std::pair<int, int>, int>> key(n);
  for (const auto& [class_group, list] : members) {
    const bool cut = groups_of_class[class_group.first] < folds;
    for (std::size_t r = 0; r < list.size(); ++r) {
      const int block =
          cut ? static_cast<int>(r * static_cast<std::size_t>(folds) / list.size()) : 0;
      key[list[r]] = {class_group, block};
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    const auto [found, inserted] = id.try_emplace(key[i], static_cast<int>(id.size()));
    unit[i] = found->second;
  }
  return unit;
}

std::vector<int> grouped_folds(const std::vector<int>& labels, const std::vector<int>& groups,
                               int n_classes, int folds, std::uint64_t seed) {
  const std::vector<int> unit = fold_units(labels, groups, folds);
  std::vector<int> fold(labels.size(), 0);
  std::vector<std::size_t> overall(static_cast<std::size_t>(folds), 0);
  std::mt19937_64 random(seed);
  for (int k = 0; k < n_classes; ++k) {
    std::map<int, std::vector<std::size_t>> items_of_unit;
    for (std::size_t i = 0; i < labels.size(); ++i)
      if (labels[i] == k) items_of_unit[unit[i]].push_back(i);
    std::vector<const std::vector<std::size_t>*> units;
    for (const auto& [u, items] : items_of_unit) units.push_back(&items);
    for (std::size_t i = units.size(); i > 1; --i) std::swap(units[i - 1], units[random() % i]);
    std::stable_sort(units.begin(), units.end(),
                     [](const auto* a, const auto* b) { return a->size() > b->size(); });
    std::vector<std::size_t> in_class(static_cast<std::size_t>(folds), 0);
    for (const auto* items : units) {
      std::size_t best = 0;
      for (std::size_t f = 1; f < in_class.size(); ++f)
        if (in_class[f] < in_class[best] ||
            (in_class[f] == in_class[best] && overall[f] < overall[best]))
          best = f;
      for (std::size_t i : *items) fold[i] = static_cast<int>(best);
      in_class[best] += items->size();
      overall[best] += items->size();
    }
  }
  return fold;
}

}  // namespace icub::recognition
