// MWL: pooling per (spatial cell, feature-space cluster), paper eq. 8 (see mwl_pooler.hpp).
#include "recognition/mwl_pooler.hpp"

#include <algorithm>

#include "common/error.hpp"
#include "pooling/max_bins.hpp"
#include "recognition/dictionary.hpp"

namespace icub::recognition {
namespace {

constexpr int kClusterSampleCap = 200'000;  // descriptors k-means sees for P ≤ 256 centres

}  // namespace

MwlPooler::MwlPooler(const PoolingOptions& options)
    : clusters_(options.mwl_clusters), seed_(options.seed), grids_(options.layout()) {
  for (const auto& grid : grids_) cells_ += grid.cols * grid.rows;
}

int MwlPooler::output_dimension(int dictionary_size) const {
  return dictionary_size * cells_ * clusters_;
}

std::size_t MwlPooler::representation_bytes(int dictionary_size) const {
  return static_cast<std::size_t>(output_dimension(dictionary_size)) * sizeof(float);
}

void MwlPooler::fit(const PoolerTrainingSet& training) {
  DictionaryOptions kmeans;
  kmeans.size = clusters_;
  kmeans.max_samples = std::max(clusters_, kClusterSampleCap);
  kmeans.seed = seed_;
  try {
    if (clusters_ == 1) {  // k-means with one cluster converges to the mean
      if (training.descriptor_sample.cols() == 0) throw Error("no descriptors to cluster");
      centres_ = training.descriptor_sample.rowwise().mean();
    } else {
      centres_ = learn_dictionary(training.descriptor_sample, kmeans).atoms;
    }
  } catch (Error& e) {
    throw Error("MWL clustering: " + e.message()).field("pooling.mwl_clusters");
  }
  half_sq_norms_ = 0.5f * centres_.colwise().squaredNorm().transpose();
}

std::vector<int> MwlPooler::assign(const Eigen::MatrixXf& descriptors) const {
  if (centres_.size() == 0) throw Error("MWL pooler used before fit").field("pooling");
  if (descriptors.rows() != centres_.rows())
    throw Error("descriptor dimension " + std::to_string(descriptors.rows()) +
                " differs from the clusters' " + std::to_string(centres_.rows()))
        .field("descriptors");
  // argmin_p ||x − c_p||² = argmax_p (c_pᵀx − ½||c_p||²).
  const Eigen::MatrixXf scores =
      (centres_.transpose() * descriptors).colwise() - half_sq_norms_;  // P × M
  std::vector<int> cluster(descriptors.cols());
  for (Eigen::Index i = 0; i < descriptors.cols(); ++i) {
    Eigen::Index best = 0;
    scores.col(i).maxCoeff(&best);
    cluster[i] = static_cast<int>(best);
  }
  return cluster;
}

Representation MwlPooler::pool(const EncodedImage& /*encoded*/) const {
  throw Error("MWL pooling needs the descriptors: call pool(encoded, descriptors)")
      .field("pooling");
}

Representation MwlPooler::pool(const EncodedImage& encoded, const Descriptors& descriptors) const {
  const Codes& codes = encoded.codes;
  const int K = static_cast<int>(codes.rows());
  const int M = static_cast<int>(codes.cols());
  if (static_cast<int>(encoded.keypoints.size()) != M || descriptors.count() != M)
    throw Error("codes, keypoints and descriptors disagree in count").field("EncodedImage");
  if (encoded.image_width <= 0 || encoded.image_height <= 0)
    throw Error("image size must be positive").field("EncodedImage.image_width");
  const std::vector<int> cluster = assign(descriptors.values);

  detail::MaxBins bins(cells_ * clusters_, K);
  std::vector<int> bin_of = layout_cells(grids_, encoded);  // cells, then (cell, cluster) bins
  for (std::size_t g = 0; g < grids_.size(); ++g) {
    for (int i = 0; i < M; ++i) {
      int& bin = bin_of[g * M + i];
      bin = bin * clusters_ + cluster[i];
      bins.add_member(bin);
    }
  }
  for (int i = 0; i < M; ++i)
    for (Codes::InnerIterator it(codes, i); it; ++it)
      for (std::size_t g = 0; g < grids_.size(); ++g)
        bins.offer(bin_of[g * M + i], static_cast<int>(it.row()), it.value());
  return bins.finish();
}

void MwlPooler::save(ArchiveWriter& archive, const std::string& prefix) const {
  archive.header()[prefix] = {{"type", "mwl"}, {"clusters", clusters_}};
  archive.add(prefix + ".centres", centres_);
}

void MwlPooler::load(const ArchiveReader& archive, const std::string& prefix) {
  const Eigen::MatrixXf& centres = archive.matrix(prefix + ".centres");
  if (centres.cols() != clusters_)
    throw Error("MWL pooler has " + std::to_string(centres.cols()) + " clusters, the options say " +
                std::to_string(clusters_))
        .file(archive.path())
        .field(prefix + ".centres");
  centres_ = centres;
  half_sq_norms_ = 0.5f * centres_.colwise().squaredNorm().transpose();
}

}  // namespace icub::recognition
