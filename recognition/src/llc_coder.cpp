// Locality-constrained linear coding, eq. 5, in the approximated form of Wang et al. (2010):
// take the k atoms B = [μ_1 … μ_k] nearest to x (Euclidean, from one matrix product Dᵀ X), solve
//   C w = 1,  C = (B − x 1ᵀ)ᵀ (B − x 1ᵀ) + ridge · trace(C) · I,
// and normalise w to sum 1 (the constraint 1ᵀu = 1); the other K − k entries are 0.
#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "coders.hpp"
#include "coding_kernels.hpp"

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
    const int d = dictionary_->dimension();
    CodeWriter writer(dictionary_->size(), columns, neighbours_);
    std::vector<std::pair<int, float>> entries;
    TopK nearest(neighbours_);
    Eigen::MatrixXd shifted(d, neighbours_);
    for_each_product_block(
        dictionary_->atoms, descriptors, [&](int first, const Eigen::MatrixXf& p) {
          for (int j = 0; j < p.cols(); ++j) {
            const int column = first + j;
            entries.clear();
            if (!is_zero_descriptor(descriptors, column)) {
              // Nearest = largest −(||μ||² − 2 μᵀx).
              nearest.reset();
              const float* products = p.col(j).data();
              for (int k = 0; k < p.rows(); ++k)
                nearest.offer(k, 2.0f * products[k] - squared_norms_[k]);
              const int count = nearest.size();
              const Eigen::VectorXd x = descriptors.col(column).cast<double>();
              for (int i = 0; i < count; ++i)
                shifted.col(i) = dictionary_->atoms.col(nearest.index(i)).cast<double>() - x;
              Eigen::MatrixXd covariance =
                  shifted.leftCols(count).transpose() * shifted.leftCols(count);
              const double trace = covariance.trace();
              covariance.diagonal().array() += ridge_ * (trace > 0 ? trace : 1.0);
              Eigen::VectorXd w = covariance.ldlt().solve(Eigen::VectorXd::Ones(count));
              if (!w.allFinite() || w.sum() == 0.0)
                w = covariance.fullPivLu().solve(Eigen::VectorXd::Ones(count));
              w /= w.sum();
              for (int i = 0; i < count; ++i)
                entries.emplace_back(nearest.index(i), static_cast<float>(w[i]));
            }
            writer.write_column(column, entries);
          }
        });
    return writer.finish();
  }
  std::string name() const override { return "llc"; }
  int dictionary_size() const override { return dictionary_->size(); }

 private:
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
