// MaxBins — the max-pooling accumulator shared by the supervised poolers (MWL, MLCW), internal.
//
// B bins of K entries each. A descriptor is made a member of a bin (`add_member`) and its code
// entries offered to it (`offer`); the result follows the same rule as SpatialPyramidPooler's
// max (pooling.hpp): the entry-wise maximum of the stored values, where an entry that some
// member did not store counts as 0 — so a bin pools to max(0, …) unless every member stored
// that entry — and a bin without members pools to 0. With this rule MWL with one cluster equals
// spatial-pyramid max pooling exactly (tested).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <limits>
#include <vector>

namespace icub::recognition::detail {

class MaxBins {
 public:
  MaxBins(int bins, int atoms)
      : atoms_(atoms),
        values_(Eigen::VectorXf::Constant(static_cast<Eigen::Index>(bins) * atoms,
                                          -std::numeric_limits<float>::infinity())),
        stored_(static_cast<std::size_t>(bins) * atoms, 0),
        members_(bins, 0) {}

  void add_member(int bin) { ++members_[bin]; }
  void offer(int bin, int atom, float value) {
    const std::size_t slot = static_cast<std::size_t>(bin) * atoms_ + atom;
    values_[static_cast<Eigen::Index>(slot)] =
        std::max(values_[static_cast<Eigen::Index>(slot)], value);
    ++stored_[slot];
  }
  // The pooled vector, bin after bin (bin b holds entries b·K … b·K + K − 1).
  Eigen::VectorXf finish() {
    for (std::size_t b = 0; b < members_.size(); ++b)
      for (int j = 0; j < atoms_; ++j) {
        const std::size_t slot = b * atoms_ + j;
        float& v = values_[static_cast<Eigen::Index>(slot)];
        if (members_[b] == 0 || stored_[slot] < members_[b]) v = std::max(v, 0.0f);
      }
    return std::move(values_);
  }

 private:
  int atoms_;
  Eigen::VectorXf values_;
  std::vector<int> stored_;
  std::vector<int> members_;
};

}  // namespace icub::recognition::detail
