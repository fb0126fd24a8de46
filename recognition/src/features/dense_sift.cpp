// DenseSift on VLFeat's vl_dsift (see dense_sift.hpp).
//
// Geometry. VLFeat places the 4×4 bin centres of a frame at framex + i·b (i = 0..3, b = bin size =
// P/4) in coordinates where pixel centres are integers; bin i nominally covers [c_i − b/2, c_i +
// b/2], so the patch is [framex − b/2, framex + 3.5 b] and its centre framex + 1.5 b. We set the
// frame bounds to [⌊b/2⌋ + dx, W − b + ⌊b/2⌋] so that the first patch starts at the centre of pixel
// dx and a W-pixel row holds floor((W − P − dx)/step) + 1 patches; keypoint centres are converted
// to the header's convention (pixel (0,0) centred at (0.5, 0.5)) by adding 0.5.
#include "recognition/dense_sift.hpp"

extern "C" {
#include <vl/dsift.h>
}

#include <algorithm>
#include <memory>
#include <string>

#include "common/error.hpp"
#include "recognition/image.hpp"

namespace icub::recognition {

DenseSift::DenseSift(DenseSiftOptions options) : options_(std::move(options)) {
  options_.check();
}

Descriptors DenseSift::compute(const cv::Mat& image) const {
  return compute_shifted(image, 0, 0);
}

namespace {

struct FilterDeleter {
  void operator()(VlDsiftFilter* filter) const { vl_dsift_delete(filter); }
};

}  // namespace

Descriptors DenseSift::compute_shifted(const cv::Mat& image, int dx, int dy) const {
  if (dx < 0 || dy < 0)
    throw usage_error("grid shift must be ≥ 0 pixels, got (" + std::to_string(dx) + ", " +
                          std::to_string(dy) + ")",
                      "shift");
  cv::Mat grey = to_grey_float(image);
  if (!grey.isContinuous()) grey = grey.clone();
  const int width = grey.cols;
  const int height = grey.rows;
  const int largest = *std::max_element(options_.patch_sizes.begin(), options_.patch_sizes.end());
  if (width < largest + dx || height < largest + dy)
    throw Error("image " + std::to_string(width) + "×" + std::to_string(height) +
                " is smaller than one " + std::to_string(largest) + "-pixel patch" +
                (dx || dy ? " after the grid shift" : ""))
        .field("image");

  constexpr int descriptor_size = kSiftDescriptorSize;
  struct Scale {
    std::unique_ptr<VlDsiftFilter, FilterDeleter> filter;
    int columns = 0;
  };
  std::vector<Scale> scales;
  int total = 0;
  for (int patch : options_.patch_sizes) {
    const int bin = patch / 4;
    std::unique_ptr<VlDsiftFilter, FilterDeleter> filter(vl_dsift_new(width, height));
    if (!filter) throw Error("VLFeat could not allocate a dense SIFT filter");
    VlDsiftDescriptorGeometry geometry{8, 4, 4, bin, bin};
    vl_dsift_set_geometry(filter.get(), &geometry);
    vl_dsift_set_steps(filter.get(), options_.step, options_.step);
    // max − min = W − b − dx, so that (max − min − 3b)/step + 1 = (W − P − dx)/step + 1 frames.
    vl_dsift_set_bounds(filter.get(), bin / 2 + dx, bin / 2 + dy, width - bin + bin / 2,
                        height - bin + bin / 2);
    vl_dsift_set_flat_window(filter.get(), !options_.gaussian_window);
    total += vl_dsift_get_keypoint_num(filter.get());
    const int columns = (width - patch - dx) / options_.step + 1;
    scales.push_back({std::move(filter), columns});
  }

  Descriptors result;
  result.image_width = width;
  result.image_height = height;
  result.values.resize(descriptor_size, total);
  result.keypoints.reserve(total);
  int column = 0;
  for (size_t s = 0; s < scales.size(); ++s) {
    VlDsiftFilter* filter = scales[s].filter.get();
    vl_dsift_process(filter, grey.ptr<float>());
    const int count = vl_dsift_get_keypoint_num(filter);
    if (count % scales[s].columns != 0)
      throw Error("internal: VLFeat grid of " + std::to_string(count) +
                  " frames is not a multiple of " + std::to_string(scales[s].columns) + " columns");
    const float* descriptors = vl_dsift_get_descriptors(filter);
    const VlDsiftKeypoint* keypoints = vl_dsift_get_keypoints(filter);
    const float patch = static_cast<float>(options_.patch_sizes[s]);
    for (int i = 0; i < count; ++i, ++column) {
      const VlDsiftKeypoint& k = keypoints[i];
      if (k.norm < options_.contrast_threshold) {
        result.values.col(column).setZero();
      } else {
        result.values.col(column) = Eigen::Map<const Eigen::VectorXf>(
            descriptors + static_cast<size_t>(i) * descriptor_size, descriptor_size);
      }
      Keypoint point;
      point.x = static_cast<float>(k.x) + 0.5f;
      point.y = static_cast<float>(k.y) + 0.5f;
      point.patch_size = patch;
      point.grid_x = i % scales[s].columns;
      point.grid_y = i / scales[s].columns;
      point.scale_index = static_cast<int>(s);
      result.keypoints.push_back(point);
    }
  }
  return result;
}

}  // namespace icub::recognition
