// KdForest — randomised kd-trees over dictionary atoms with best-bin-first search limited to c
// comparisons (internal to the approximate BCE coder; not a public header).
//
// Why not VLFeat's kd-forest (which this replaced): Debian's libvl is built without its SIMD
// distances, and its trees (like OpenCV's FLANN) end in single-atom leaves, so every comparison
// is one scalar 128-D distance plus a descent and several priority-queue operations
// (docs/tuning.md#approximate-bce-kd-forest). Here a leaf holds up to `leaf_size` atoms stored
// contiguously, and a leaf is scored with one OpenBLAS sgemv: c = 500 with 16-atom leaves
// means a few dozen leaves, queue operations and small matrix–vector products per query, a cost
// set by c and the tree depth (log K), not by K.
//
// Construction (Silpa-Anan & Hartley's randomised kd-trees, as VLFeat and FLANN): at every node
// the split dimension is drawn among the 5 of largest variance of the node's atoms, and the split
// is at the median (balanced trees). Seeded: the same atoms and seed give the same forest.
// Search: descend each tree to a leaf, queueing the other side of every split with the lower
// bound (x_dim − split)² accumulated along the path; then pop the most promising branch across
// all trees until at least c distinct atoms have been compared (as VLFeat counts: an atom met
// again in another tree is not counted or offered twice). Ranking is by closeness 2 μᵀx − ||μ||²
// (largest = nearest in L2).
//
//   KdForest forest(dictionary.atoms, /*trees=*/4, /*leaf_size=*/32, /*seed=*/1);
//   KdForest::Search search(forest);       // per-thread scratch
//   TopK nearest(5);
//   forest.nearest(x.data(), 500, search, nearest);
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "atom_search/coding_kernels.hpp"

namespace icub::recognition::detail {

class KdForest {
 public:
  // points: d × n (columns are the atoms). trees ≥ 1, leaf_size ≥ 1.
  KdForest(const Eigen::MatrixXf& points, int trees, int leaf_size, unsigned seed);

  struct Branch {
    float bound;  // lower bound on the squared distance of any atom below `node`
    int tree;
    int node;
    bool operator<(const Branch& other) const { return bound > other.bound; }  // min-heap
  };
  // Scratch of one searching thread (not shareable between threads).
  class Search {
   public:
    explicit Search(const KdForest& forest);

   private:
    friend class KdForest;
    std::vector<Branch> queue;
    std::vector<std::uint32_t> stamp;  // stamp[atom] == query: already scored in this query
    std::uint32_t query = 0;
    std::vector<float> products;
  };

  // Offers to `out` (reset first) the closeness 2 μᵀx − ||μ||² of the atoms met in the leaves
  // visited, best-bin-first, until at least `comparisons` atoms were compared; out's indices are
  // atom columns. x has `dimension()` floats.
  void nearest(const float* x, int comparisons, Search& search, TopK& out) const;

  int dimension() const { return dimension_; }
  int size() const { return size_; }
  int trees() const { return static_cast<int>(trees_.size()); }

 private:
  struct Node {
    int dimension;  // split dimension; −1 for a leaf
    float split;    // left: x[dimension] ≤ split
    int left, right;
    int first, count;  // leaf: columns [first, first + count) of the tree's atom block
  };
  struct Tree {
    std::vector<Node> nodes;    // nodes[0] is the root
    Eigen::MatrixXf atoms;      // d × n, reordered so that every leaf is contiguous
    std::vector<int> original;  // column in the tree's block → atom index
    Eigen::VectorXf norms;      // ||μ||² per column of the block
  };
  int build(Tree& tree, const Eigen::MatrixXf& points, std::vector<int>& order, int first,
            int count, unsigned& state);
  void descend(int tree_index, int node, float bound, const float* x, Search& search, TopK& out,
               int& compared) const;

  int dimension_;
  int size_;
  int leaf_size_;
  std::vector<Tree> trees_;
};

}  // namespace icub::recognition::detail
