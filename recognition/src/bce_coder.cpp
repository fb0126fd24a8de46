// Best Code Entries coder, eq. 7 with the linear kernel: the k atoms most similar to x get the
// value Ker(x, μ) = μᵀx, every other entry is 0. No clipping and no normalisation (FACTS §2).
//   exact        the k largest dot products, from one matrix product Dᵀ X and a top-k per column;
//   approximate  the k nearest atoms in L2 from a VLFeat kd-forest built once on the atoms, at most
//                c comparisons per query (paper §4: c = 500), whose cost does not grow with K.
#include <mutex>

extern "C" {
#include <vl/kdtree.h>
#include <vl/random.h>
}

#include "coders.hpp"
#include "coding_kernels.hpp"
#include "common/error.hpp"

namespace icub::recognition::detail {
namespace {

class ExactBceCoder final : public Coder {
 public:
  ExactBceCoder(int neighbours, std::shared_ptr<const Dictionary> dictionary)
      : neighbours_(neighbours), dictionary_(std::move(dictionary)) {}

  Codes encode(const Eigen::MatrixXf& descriptors) const override {
    const int columns = static_cast<int>(descriptors.cols());
    CodeWriter writer(dictionary_->size(), columns, neighbours_);
    std::vector<std::pair<int, float>> entries;
    TopK best(neighbours_);
    const auto code_block = [&](int first, const Eigen::MatrixXf& products) {
      for (int j = 0; j < products.cols(); ++j) {
        const int column = first + j;
        entries.clear();
        if (!is_zero_descriptor(descriptors, column)) {
          best.reset();
          best.offer_all(products.col(j).data(), static_cast<int>(products.rows()));
          for (int i = 0; i < best.size(); ++i) entries.emplace_back(best.index(i), best.score(i));
        }
        writer.write_column(column, entries);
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
};

struct ForestDeleter {
  void operator()(VlKDForest* forest) const { vl_kdforest_delete(forest); }
};

class ApproximateBceCoder final : public Coder {
 public:
  ApproximateBceCoder(const CoderOptions& options, std::shared_ptr<const Dictionary> dictionary)
      : neighbours_(options.neighbours), dictionary_(std::move(dictionary)) {
    forest_.reset(
        vl_kdforest_new(VL_TYPE_FLOAT, dictionary_->dimension(), options.bce_trees, VlDistanceL2));
    if (!forest_) throw Error("VLFeat could not allocate a kd-forest");
    // The split dimensions are drawn at random: seed VLFeat's (per-thread) generator so that the
    // same dictionary always gives the same forest.
    vl_rand_seed(vl_get_rand(), 1);
    vl_kdforest_build(forest_.get(), dictionary_->size(), dictionary_->atoms.data());
    vl_kdforest_set_max_num_comparisons(forest_.get(), options.bce_comparisons);
  }

  Codes encode(const Eigen::MatrixXf& descriptors) const override {
    const int columns = static_cast<int>(descriptors.cols());
    // A searcher holds the per-query scratch; creating or deleting one edits the forest's list
    // of searchers, hence the lock (the queries themselves run unlocked).
    VlKDForestSearcher* searcher = nullptr;
    {
      std::lock_guard lock(searchers_mutex_);
      searcher = vl_kdforest_new_searcher(forest_.get());
    }
    struct Release {
      const ApproximateBceCoder* self;
      VlKDForestSearcher* searcher;
      ~Release() {
        std::lock_guard lock(self->searchers_mutex_);
        vl_kdforestsearcher_delete(searcher);
      }
    } release{this, searcher};

    CodeWriter writer(dictionary_->size(), columns, neighbours_);
    std::vector<VlKDForestNeighbor> found(neighbours_);
    std::vector<std::pair<int, float>> entries;
    for (int column = 0; column < columns; ++column) {
      entries.clear();
      if (!is_zero_descriptor(descriptors, column)) {
        const float* x = descriptors.col(column).data();
        for (VlKDForestNeighbor& neighbour : found) neighbour.index = static_cast<vl_uindex>(-1);
        vl_kdforestsearcher_query(searcher, found.data(), neighbours_, x);
        for (const VlKDForestNeighbor& neighbour : found) {
          // Fewer than k atoms may be reached within c comparisons: unfilled slots are skipped.
          if (neighbour.index >= static_cast<vl_uindex>(dictionary_->size())) continue;
          const int atom = static_cast<int>(neighbour.index);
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
  std::shared_ptr<const Dictionary> dictionary_;
  std::unique_ptr<VlKDForest, ForestDeleter> forest_;
  mutable std::mutex searchers_mutex_;
};

}  // namespace

std::unique_ptr<Coder> make_bce_coder(const CoderOptions& options,
                                      std::shared_ptr<const Dictionary> dictionary) {
  if (options.bce_approximate)
    return std::make_unique<ApproximateBceCoder>(options, std::move(dictionary));
  return std::make_unique<ExactBceCoder>(options.neighbours, std::move(dictionary));
}

}  // namespace icub::recognition::detail
