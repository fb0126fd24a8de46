// Randomised kd-forest with contiguous multi-atom leaves (see kd_forest.hpp).
#include "atom_search/kd_forest.hpp"

#include <cblas.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "common/error.hpp"

namespace icub::recognition::detail {
namespace {

constexpr int kCandidateDimensions = 5;  // split dimension drawn among the 5 of largest variance

}  // namespace

KdForest::KdForest(const Eigen::MatrixXf& points, int trees, int leaf_size, unsigned seed)
    : dimension_(static_cast<int>(points.rows())),
      size_(static_cast<int>(points.cols())),
      leaf_size_(leaf_size) {
  if (trees < 1 || leaf_size < 1) throw Error("kd-forest: trees and leaf size must be ≥ 1");
  if (size_ < 1 || dimension_ < 1) throw Error("kd-forest: no points to index");
  trees_.resize(static_cast<std::size_t>(trees));
  for (int t = 0; t < trees; ++t) {
    Tree& tree = trees_[static_cast<std::size_t>(t)];
    std::vector<int> order(static_cast<std::size_t>(size_));
    std::iota(order.begin(), order.end(), 0);
    unsigned state = seed * 2654435761u + static_cast<unsigned>(t);
    tree.nodes.reserve(static_cast<std::size_t>(4 * size_ / leaf_size_ + 4));
    build(tree, points, order, 0, size_, state);
    tree.atoms.resize(dimension_, size_);
    tree.norms.resize(size_);
    for (int i = 0; i < size_; ++i) {
      tree.atoms.col(i) = points.col(order[static_cast<std::size_t>(i)]);
      tree.norms[i] = tree.atoms.col(i).squaredNorm();
    }
    tree.original = std::move(order);
  }
}

// Builds the subtree over order[first, first + count) and returns its node index; reorders that
// range so that each leaf's atoms are contiguous.
int KdForest::build(Tree& tree, const Eigen::MatrixXf& points, std::vector<int>& order, int first,
                    int count, unsigned& state) {
  const int index = static_cast<int>(tree.nodes.size());
  tree.nodes.push_back(Node{-1, 0.0f, -1, -1, first, count});
  if (count <= leaf_size_) return index;

  Eigen::VectorXd mean = Eigen::VectorXd::Zero(dimension_), square = mean;
  for (int i = first; i < first + count; ++i) {
    const Eigen::VectorXd p = points.col(order[static_cast<std::size_t>(i)]).cast<double>();
    mean += p;
    square += p.cwiseProduct(p);
  }
  mean /= count;
  const Eigen::VectorXd variance = square / count - mean.cwiseProduct(mean);
  std::vector<int> dimensions(static_cast<std::size_t>(dimension_));
  std::iota(dimensions.begin(), dimensions.end(), 0);
  const int candidates = std::min(kCandidateDimensions, dimension_);
  std::partial_sort(dimensions.begin(), dimensions.begin() + candidates, dimensions.end(),
                    [&](int a, int b) { return variance[a] > variance[b]; });
  std::minstd_rand random(state);
  const int split_dimension = dimensions[static_cast<std::size_t>(
      std::uniform_int_distribution<int>(0, candidates - 1)(random))];
  state = static_cast<unsigned>(random());

  // Median split: the left half gets the ⌊count/2⌋ smallest coordinates.
  const auto begin = order.begin() + first, middle = begin + count / 2, end = begin + count;
  std::nth_element(begin, middle, end, [&](int a, int b) {
    return points(split_dimension, a) < points(split_dimension, b);
  });
  const float split = points(split_dimension, *std::max_element(begin, middle, [&](int a, int b) {
                               return points(split_dimension, a) < points(split_dimension, b);
                             }));
  const int left = build(tree, points, order, first, count / 2, state);
  const int right = build(tree, points, order, first + count / 2, count - count / 2, state);
  tree.nodes[static_cast<std::size_t>(index)] =
      Node{split_dimension, split, left, right, first, count};
  return index;
}

KdForest::Search::Search(const KdForest& forest)
    : stamp(static_cast<std::size_t>(forest.size()), 0u),
      products(static_cast<std::size_t>(forest.leaf_size_)) {
  queue.reserve(256);
}

void KdForest::descend(int tree_index, int node, float bound, const float* x, Search& search,
                       TopK& out, int& compared) const {
  const Tree& tree = trees_[static_cast<std::size_t>(tree_index)];
  for (;;) {
    const Node& n = tree.nodes[static_cast<std::size_t>(node)];
    if (n.dimension < 0) {
      // One sgemv scores the whole leaf: products = atoms(:, leaf)ᵀ x.
      cblas_sgemv(CblasColMajor, CblasTrans, dimension_, n.count, 1.0f,
                  tree.atoms.data() + static_cast<std::ptrdiff_t>(n.first) * dimension_, dimension_,
                  x, 1, 0.0f, search.products.data(), 1);
      float* closeness = search.products.data();
      const float* norms = tree.norms.data() + n.first;
      for (int i = 0; i < n.count; ++i) closeness[i] = 2.0f * closeness[i] - norms[i];
      const int* atoms = tree.original.data() + n.first;
      for (int i = 0; i < n.count; ++i) {
        // An atom met before (in another tree) is neither counted nor offered twice.
        std::uint32_t& stamp = search.stamp[static_cast<std::size_t>(atoms[i])];
        const bool fresh = stamp != search.query;
        stamp = search.query;
        compared += fresh ? 1 : 0;
        if (fresh && out.would_accept(closeness[i])) out.offer(atoms[i], closeness[i]);
      }
      return;
    }
    const float difference = x[n.dimension] - n.split;
    const int near = difference <= 0.0f ? n.left : n.right;
    const int far = difference <= 0.0f ? n.right : n.left;
    search.queue.push_back(Branch{bound + difference * difference, tree_index, far});
    std::push_heap(search.queue.begin(), search.queue.end());
    node = near;
  }
}

void KdForest::nearest(const float* x, int comparisons, Search& search, TopK& out) const {
  out.reset();
  search.queue.clear();
  if (++search.query == 0) {  // the stamp counter wrapped: forget every old stamp
    std::fill(search.stamp.begin(), search.stamp.end(), 0u);
    search.query = 1;
  }
  int compared = 0;
  for (int t = 0; t < trees(); ++t) descend(t, 0, 0.0f, x, search, out, compared);
  while (compared < comparisons && !search.queue.empty()) {
    std::pop_heap(search.queue.begin(), search.queue.end());
    const Branch branch = search.queue.back();
    search.queue.pop_back();
    descend(branch.tree, branch.node, branch.bound, x, search, out, compared);
  }
}

}  // namespace icub::recognition::detail
