// Vector quantisation / BOW coder, eq. 3: u has a single 1 at the atom nearest to x (Euclidean).
// ||x − μ_k||² = ||x||² − 2 μ_kᵀx + ||μ_k||², so the nearest atom maximises 2 μ_kᵀx − ||μ_k||²,
// read off one matrix product Dᵀ X.
#include "atom_search/coding_kernels.hpp"
#include "coding/coders.hpp"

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
    Eigen::MatrixXf closeness;
    TopK nearest(1);
    const auto code_block = [&](int first, const Eigen::MatrixXf& products) {
      closeness = (2.0f * products).colwise() - squared_norms_;  // largest = nearest
      for (int j = 0; j < products.cols(); ++j) {
        const int column = first + j;
        entries.clear();
        if (!is_zero_descriptor(descriptors, column)) {
          nearest.reset();
          nearest.offer_all(closeness.col(j).data(), static_cast<int>(closeness.rows()));
          entries.emplace_back(nearest.index(0), 1.0f);
        }
        writer.write_column(column, entries);
      }
    };
    for_each_product_block(dictionary_->atoms, descriptors, code_block);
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
