// Vector quantisation / BOW coder, eq. 3: u has a single 1 at the atom nearest to x (Euclidean).
// ||x − μ_k||² = ||x||² − 2 μ_kᵀx + ||μ_k||², so the nearest atom minimises ||μ_k||² − 2 μ_kᵀx,
// read off one matrix product Dᵀ X.
#include <limits>

#include "coders.hpp"
#include "coding_kernels.hpp"

namespace icub::recognition::detail {
namespace {

class VqCoder final : public Coder {
 public:
  explicit VqCoder(std::shared_ptr<const Dictionary> dictionary)
      : dictionary_(std::move(dictionary)),
        squared_norms_(dictionary_->atoms.colwise().squaredNorm().transpose()) {}

  Codes encode(const Eigen::MatrixXf& descriptors) const override {
    const int columns = static_cast<int>(descriptors.cols());
    CodeWriter writer(dictionary_->size(), columns, 1);
    std::vector<std::pair<int, float>> entries;
    for_each_product_block(dictionary_->atoms, descriptors,
                           [&](int first, const Eigen::MatrixXf& p) {
                             for (int j = 0; j < p.cols(); ++j) {
                               const int column = first + j;
                               entries.clear();
                               if (!is_zero_descriptor(descriptors, column)) {
                                 Eigen::Index best = 0;
                                 (squared_norms_ - 2.0f * p.col(j)).minCoeff(&best);
                                 entries.emplace_back(static_cast<int>(best), 1.0f);
                               }
                               writer.write_column(column, entries);
                             }
                           });
    return writer.finish();
  }
  std::string name() const override { return "vq"; }
  int dictionary_size() const override { return dictionary_->size(); }

 private:
  std::shared_ptr<const Dictionary> dictionary_;
  Eigen::VectorXf squared_norms_;
};

}  // namespace

std::unique_ptr<Coder> make_vq_coder(std::shared_ptr<const Dictionary> dictionary) {
  return std::make_unique<VqCoder>(std::move(dictionary));
}

}  // namespace icub::recognition::detail
