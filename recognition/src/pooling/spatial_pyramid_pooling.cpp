#include <algorithm>
#include <cmath>
#include <limits>

#include "common/error.hpp"
#include "recognition/mlcw_pooler.hpp"
#include "recognition/mwl_pooler.hpp"
#include "recognition/pooling.hpp"

namespace icub::recognition {

std::vector<PyramidGrid> PoolingOptions::layout() const {
  if (!grids.empty()) return grids;
  std::vector<PyramidGrid> result;
  for (int level : levels) result.push_back({1 << level, 1 << level});
  return result;
}

int PoolingOptions::cell_count() const {
  int cells = 0;
  for (const auto& grid : layout()) cells += grid.cols * grid.rows;
  return cells;
}

// The pooler registry: one case per PoolingType.
std::unique_ptr<Pooler> make_pooler(const PoolingOptions& options) {
  options.check();
  switch (options.type) {
    case PoolingType::max:
      return std::make_unique<SpatialPyramidPooler>(SpatialPyramidPooler::Operator::max,
                                                    options.layout());
    case PoolingType::avg:
      return std::make_unique<SpatialPyramidPooler>(SpatialPyramidPooler::Operator::average,
                                                    options.layout());
    case PoolingType::mwl:
      return std::make_unique<MwlPooler>(options);
    case PoolingType::mlcw:
      return std::make_unique<MlcwPooler>(options, true);
    case PoolingType::mlcw_fsr:
      return std::make_unique<MlcwPooler>(options, false);
  }
  throw usage_error("unknown pooling type", "pooling.type");
}

int pyramid_cell(const PyramidGrid& grid, float x, float y, int width, int height) {
  const auto index = [](float position, int extent, int cells) {
    const int i = static_cast<int>(std::floor(position / static_cast<float>(extent) * cells));
    return std::clamp(i, 0, cells - 1);
  };
  return index(y, height, grid.rows) * grid.cols + index(x, width, grid.cols);
}

SpatialPyramidPooler::SpatialPyramidPooler(Operator op, std::vector<PyramidGrid> grids)
    : op_(op), grids_(std::move(grids)) {
  for (const auto& grid : grids_) cells_ += grid.cols * grid.rows;
}

int SpatialPyramidPooler::output_dimension(int dictionary_size) const {
  return dictionary_size * cells_;
}

std::vector<int> layout_cells(const std::vector<PyramidGrid>& grids, const EncodedImage& encoded) {
  const std::size_t M = encoded.keypoints.size();
  std::vector<int> cell_of(M * grids.size());
  int first_cell = 0;
  for (std::size_t g = 0; g < grids.size(); ++g) {
    for (std::size_t i = 0; i < M; ++i) {
      const auto& kp = encoded.keypoints[i];
      cell_of[g * M + i] = first_cell + pyramid_cell(grids[g], kp.x, kp.y, encoded.image_width,
                                                     encoded.image_height);
    }
    first_cell += grids[g].cols * grids[g].rows;
  }
  return cell_of;
}

Representation SpatialPyramidPooler::pool(const EncodedImage& encoded) const {
  const Codes& codes = encoded.codes;
  const int K = static_cast<int>(codes.rows());
  const int M = static_cast<int>(codes.cols());
  if (static_cast<int>(encoded.keypoints.size()) != M)
    throw Error("codes and keypoints disagree in count").field("EncodedImage.keypoints");
  if (encoded.image_width <= 0 || encoded.image_height <= 0)
    throw Error("image size must be positive").field("EncodedImage.image_width");

  const std::vector<int> cell_of = layout_cells(grids_, encoded);
  std::vector<int> members(cells_, 0);
  for (const int cell : cell_of) ++members[cell];

  Representation z = Representation::Zero(static_cast<Eigen::Index>(K) * cells_);
  if (op_ == Operator::average) {
    for (int i = 0; i < M; ++i)
      for (Codes::InnerIterator it(codes, i); it; ++it)
        for (std::size_t g = 0; g < grids_.size(); ++g)
          z[static_cast<Eigen::Index>(cell_of[g * M + i]) * K + it.row()] += it.value();
    for (int cell = 0; cell < cells_; ++cell)
      if (members[cell] > 0) z.segment(static_cast<Eigen::Index>(cell) * K, K) /= members[cell];
    return z;
  }

  // Max: track the largest stored value and how many descriptors stored one, per (cell, atom);
  // if fewer than all members stored a value, the implicit zeros take part in the max.
  z.setConstant(-std::numeric_limits<float>::infinity());
  std::vector<int> stored(static_cast<std::size_t>(K) * cells_, 0);
  for (int i = 0; i < M; ++i)
    for (Codes::InnerIterator it(codes, i); it; ++it)
      for (std::size_t g = 0; g < grids_.size(); ++g) {
        const std::size_t slot = static_cast<std::size_t>(cell_of[g * M + i]) * K + it.row();
        z[slot] = std::max(z[slot], it.value());
        ++stored[slot];
      }
  for (int cell = 0; cell < cells_; ++cell)
    for (int j = 0; j < K; ++j) {
      const std::size_t slot = static_cast<std::size_t>(cell) * K + j;
      if (members[cell] == 0 || stored[slot] < members[cell]) z[slot] = std::max(z[slot], 0.0f);
    }
  return z;
}

}  // namespace icub::recognition
