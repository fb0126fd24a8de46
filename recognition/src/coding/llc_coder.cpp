// Locality-constrained linear coding, eq. 5, in the approximated form of Wang et al. (2010):
// take the k atoms B = [μ_1 … μ_k] nearest to x (Euclidean, from one matrix product Dᵀ X), solve
//   C w = 1,  C = (B − x 1ᵀ)ᵀ (B − x 1ᵀ) + ridge · trace(C) · I,
// and normalise w to sum 1 (the constraint 1ᵀu = 1); the other K − k entries are 0.
#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "atom_search/coding_kernels.hpp"
#include "coding/coders.hpp"

namespace icub::recognition::detail {
namespace {

class LlcCoder final : public Coder {
 public:
  LlcCoder(const CoderOptions& options, std::shared_ptr<const Dictionary> dictionary)
      : neighbours_(options.neighbours),
        ridge_(options.llc_ridge),
        dictionary_(std::move(dictionary)),
        squared_norms_(dictionary_->atoms.colwise().squaredNorm().transpose()) {}

  Codes encode(const Eigen::MatrixXf& descriptors) const override {
    const int columns = static_cast<int>(descriptors.cols());
    CodeWriter writer(dictionary_->size(), columns, neighbours_);
    std::vector<std::pair<int, float>> entries;
    Scratch scratch(dictionary_->dimension(), neighbours_);
    Eigen::MatrixXf closeness;
    const auto code_block = [&](int first, const Eigen::MatrixXf& products) {
      // Nearest atom = largest 2 μᵀx − ||μ||² (= ||x||² − ||x − μ||²).
      closeness = (2.0f * products).colwise() - squared_norms_;
      for (int j = 0; j < products.cols(); ++j) {
        const int column = first + j;
        entries.clear();
        if (!is_zero_descriptor(descriptors, column)) {
          scratch.nearest.reset();
          scratch.nearest.offer_all(closeness.col(j).data(), static_cast<int>(closeness.rows()));
          local_weights(descriptors.col(column), scratch);
          for (int i = 0; i < scratch.nearest.size(); ++i)
            entries.emplace_back(scratch.nearest.index(i), static_cast<float>(scratch.weights[i]));
        }
        writer.write_column(column, entries);
      }
    };
    for_each_product_block(dictionary_->atoms, descriptors, code_block);
    return writer.finish();
  }
  std::string name() const override { return "llc"; }
  int dictionary_size() const override { return dictionary_->size(); }

 private:
  struct Scratch {
    Scratch(int dimension, int k) : nearest(k), shifted(dimension, k) {}
    TopK nearest;
    Eigen::MatrixXd shifted;     // B − x 1ᵀ, d × k
    Eigen::MatrixXd covariance;  // k × k
    Eigen::VectorXd weights;     // k
  };

  // Solves C w = 1 on the k nearest atoms and normalises w to sum 1.
  void local_weights(const Eigen::Ref<const Eigen::VectorXf>& x, Scratch& s) const {
    const int count = s.nearest.size();
    for (int i = 0; i < count; ++i)
      s.shifted.col(i) = (dictionary_->atoms.col(s.nearest.index(i)) - x).cast<double>();
    s.covariance.noalias() = s.shifted.leftCols(count).transpose() * s.shifted.leftCols(count);
    const double trace = s.covariance.trace();
    s.covariance.diagonal().array() += ridge_ * (trace > 0 ? trace : 1.0);
    const Eigen::VectorXd ones = Eigen::VectorXd::Ones(count);
    s.weights = s.covariance.ldlt().solve(ones);
    if (!s.weights.allFinite() || s.weights.sum() == 0.0)
      s.weights = s.covariance.fullPivLu().solve(ones);
    s.weights /= s.weights.sum();
  }

  int neighbours_;
  double ridge_;
  std::shared_ptr<const Dictionary> dictionary_;
  Eigen::VectorXf squared_norms_;
};

}  // namespace

std::unique_ptr<Coder> make_llc_coder(const CoderOptions& options,
                                      std::shared_ptr<const Dictionary> dictionary) {
  return std::make_unique<LlcCoder>(options, std::move(dictionary));
}

}  // namespace icub::recognition::detail
