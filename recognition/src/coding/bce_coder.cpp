// Best Code Entries coder, eq. 7 with the linear kernel: the k atoms most similar to x get the
// value Ker(x, μ) = μᵀx, every other entry is 0. No clipping and no normalisation (as the iCub's
// own coder, docs/robot.md#the-robots-own-recognition-apps).
//   exact        the k largest dot products: for SIFT-sized descriptors through a projected upper
//                bound that scores only a few atoms in full (bounded_top_products.hpp),
//                otherwise from one matrix product Dᵀ X and a top-k per column;
//   approximate  the k nearest atoms in L2 from a randomised kd-forest built once on the atoms, at
//                least c comparisons per query (paper §4: c = 500), whose cost does not grow with
//                K (kd_forest.hpp says why it is ours and not VLFeat's).
#include <optional>

#include "atom_search/bounded_top_products.hpp"
#include "atom_search/coding_kernels.hpp"
#include "atom_search/kd_forest.hpp"
#include "coding/coders.hpp"

namespace icub::recognition::detail {
namespace {

// Descriptors of at least twice this dimension (SIFT: 128) use the projected bound; below it the
// bound would save little and the plain product is used. Rank 48 rather than 32: with the bf16
// product the projection is cheap and the exact dots of the candidates dominate
// (docs/tuning.md#bce-projection-rank).
constexpr int kBoundRank = 48;

class ExactBceCoder final : public Coder {
 public:
  ExactBceCoder(int neighbours, std::shared_ptr<const Dictionary> dictionary)
      : neighbours_(neighbours), dictionary_(std::move(dictionary)) {
    if (dictionary_->dimension() >= 2 * kBoundRank && dictionary_->size() > 4 * neighbours_)
      bounded_.emplace(dictionary_->atoms, kBoundRank);
  }

  Codes encode(const Eigen::MatrixXf& descriptors) const override {
    const int columns = static_cast<int>(descriptors.cols());
    CodeWriter writer(dictionary_->size(), columns, neighbours_);
    std::vector<std::pair<int, float>> entries;
    const auto write = [&](int column, const TopK& best) {
      entries.clear();
      for (int i = 0; i < best.size(); ++i) entries.emplace_back(best.index(i), best.score(i));
      writer.write_column(column, entries);
    };
    if (bounded_) {
      bounded_->for_each_top_k(descriptors, neighbours_, write);
      return writer.finish();
    }
    TopK best(neighbours_);
    const auto code_block = [&](int first, const Eigen::MatrixXf& products) {
      for (int j = 0; j < products.cols(); ++j) {
        best.reset();
        if (!is_zero_descriptor(descriptors, first + j))
          best.offer_all(products.col(j).data(), static_cast<int>(products.rows()));
        write(first + j, best);
      }
    };
    for_each_product_block(dictionary_->atoms, descriptors, code_block);
    return writer.finish();
  }
  std::string name() const override { return "bce"; }
  int dictionary_size() const override { return dictionary_->size(); }

 private:
  int neighbours_;
  std::shared_ptr<const Dictionary> dictionary_;
  std::optional<BoundedTopProducts> bounded_;  // exact top k without the full product
};

// Atoms per kd-forest leaf (one sgemv each; docs/tuning.md#approximate-bce-kd-forest).
constexpr int kLeafSize = 16;

class ApproximateBceCoder final : public Coder {
 public:
  ApproximateBceCoder(const CoderOptions& options, std::shared_ptr<const Dictionary> dictionary)
      : neighbours_(options.neighbours),
        comparisons_(options.bce_comparisons),
        dictionary_(std::move(dictionary)),
        forest_(dictionary_->atoms, options.bce_trees, kLeafSize, /*seed=*/1) {}

  Codes encode(const Eigen::MatrixXf& descriptors) const override {
    use_single_threaded_blas();
    const int columns = static_cast<int>(descriptors.cols());
    CodeWriter writer(dictionary_->size(), columns, neighbours_);
    KdForest::Search search(forest_);  // per-call scratch: encode may run on several threads
    TopK nearest(neighbours_);
    std::vector<std::pair<int, float>> entries;
    for (int column = 0; column < columns; ++column) {
      entries.clear();
      if (!is_zero_descriptor(descriptors, column)) {
        forest_.nearest(descriptors.col(column).data(), comparisons_, search, nearest);
        // The code value is the dot product μᵀx (eq. 7), not the L2 ranking score.
        for (int i = 0; i < nearest.size(); ++i) {
          const int atom = nearest.index(i);
          entries.emplace_back(atom, dictionary_->atoms.col(atom).dot(descriptors.col(column)));
        }
      }
      writer.write_column(column, entries);
    }
    return writer.finish();
  }
  std::string name() const override { return "bce-ann"; }
  int dictionary_size() const override { return dictionary_->size(); }

 private:
  int neighbours_;
  int comparisons_;
  std::shared_ptr<const Dictionary> dictionary_;
  KdForest forest_;
};

}  // namespace

std::unique_ptr<Coder> make_bce_coder(const CoderOptions& options,
                                      std::shared_ptr<const Dictionary> dictionary) {
  if (options.type == CoderType::bce_ann)
    return std::make_unique<ApproximateBceCoder>(options, std::move(dictionary));
  return std::make_unique<ExactBceCoder>(options.neighbours, std::move(dictionary));
}

}  // namespace icub::recognition::detail
