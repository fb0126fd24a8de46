// The values that flow between the recognition stages
// (docs/architecture.md#one-frame-from-physics-to-label).
//
//   image ─▶ DenseSift ─▶ Descriptors ─▶ Coder ─▶ Codes ─▶ Pooler ─▶ Representation ─▶ Classifier
//
// Matrices are column-major with one item per column: a descriptor x_i ∈ R^d is column i of
// Descriptors::values (d × M), its code u_i ∈ R^K is column i of Codes (K × M, sparse), as in the
// paper's X = [x_1 … x_M] and U = [u_1 … u_M] (§3.1).
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <vector>

namespace icub::recognition {

// Where a descriptor was taken: the patch centre in image pixels (x right, y down, origin at the
// top-left pixel's corner, so the centre of pixel (0,0) is (0.5,0.5)), the patch side in pixels,
// and the integer grid coordinate of the sample on its scale's grid (used to pair descriptors of
// two shifted grids in the stability experiment).
struct Keypoint {
  float x = 0;
  float y = 0;
  float patch_size = 0;
  int grid_x = 0;
  int grid_y = 0;
  int scale_index = 0;  // index into DenseSiftOptions::patch_sizes
};

// Local descriptors of one image.
struct Descriptors {
  Eigen::MatrixXf values;           // d × M, one descriptor per column (d = 128 for SIFT)
  std::vector<Keypoint> keypoints;  // M, same order as the columns
  int image_width = 0;
  int image_height = 0;

  int count() const { return static_cast<int>(values.cols()); }
  int dimension() const { return static_cast<int>(values.rows()); }
};

// Codes of one image: K × M, column i is the (sparse) code of descriptor i.
using Codes = Eigen::SparseMatrix<float, Eigen::ColMajor>;

// An image after coding: what a pooler needs.
struct EncodedImage {
  Codes codes;                      // K × M
  std::vector<Keypoint> keypoints;  // M
  int image_width = 0;
  int image_height = 0;
};

// The pooled, normalised representation of one image (z in the paper), dense.
using Representation = Eigen::VectorXf;

}  // namespace icub::recognition
