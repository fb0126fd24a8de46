// Pooler — summarises the codes of one image into one vector (paper §3.1 "Pooling", eq. 6).
//
// The spatial pyramid poolers split the image into S cells and pool the codes of the descriptors
// whose patch centre falls in each cell: φ_s = g({u_i : i ∈ Y_s}) (eq. 6), z = [φ_1 … φ_S] ∈
// R^{KS}.
//   max  g = entry-wise maximum of the codes (absent code entries count as 0, so a cell where
//        some descriptor does not use atom j pools to max(0, …));
//   avg  g = entry-wise mean of the codes.
// A cell with no descriptor pools to the zero vector. Cells are taken by the keypoint centre's
// position relative to the image size: column = floor(x / W · cols), clamped to the last column.
// The layout is a list of grids; `levels` {0,1,2} gives the standard 1×1 + 2×2 + 4×4 = 21 cells
// (level l = 2^l × 2^l), or give `grids` explicitly, e.g. {{1,1},{2,2},{3,1}} (VOC 2007 layout,
// 3×1 = three horizontal bands: cols × rows). z is ordered grid by grid, cells row-major
// (top-left first), K entries per cell.
//
// Poolers are immutable while pooling (`pool` is const and thread-safe). Supervised poolers (MWL,
// MLCW) are "trainable": `needs_fit()` is true and the pipeline calls `fit` once, on the
// training encodings, labels and a sample of training descriptors (`PoolerTrainingSet`), before
// any `pool`; after that they are immutable too. A pooler that needs per-descriptor data beyond
// codes and positions (MWL's feature-space cluster of each descriptor) overrides the two-argument
// `pool(encoded, descriptors)`, which is the form the pipeline always calls. Learned state goes
// into the model file through `save`/`load`.
//
//   auto pooler = make_pooler(PoolingOptions{.type = PoolingType::max});   // levels 0,1,2
//   Representation z = pooler->pool(encoded);                   // K · 21 entries
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "common/enum_names.hpp"
#include "recognition/archive.hpp"
#include "recognition/types.hpp"

namespace icub {
template <typename Options>
class OptionTable;
}  // namespace icub

namespace icub::recognition {

// The registry's poolers: spatial-pyramid max and average, MWL, MLCW and MLCW without the
// spatial pyramid (feature-space regions only).
enum class PoolingType { max, avg, mwl, mlcw, mlcw_fsr };
inline constexpr auto kPoolingTypeNames =
    enum_names<PoolingType>("pooling", {{PoolingType::max, "max"},
                                        {PoolingType::avg, "avg"},
                                        {PoolingType::mwl, "mwl"},
                                        {PoolingType::mlcw, "mlcw"},
                                        {PoolingType::mlcw_fsr, "mlcw-fsr"}});
inline std::string to_string(PoolingType type) {
  return kPoolingTypeNames.print(type);
}

// MLCW's block weights: fixed halves, or d_S validated on held-out training data.
enum class PoolingCombine { concat, mkl };
inline constexpr auto kPoolingCombineNames = enum_names<PoolingCombine>(
    "combine", {{PoolingCombine::concat, "concat"}, {PoolingCombine::mkl, "mkl"}});
inline std::string to_string(PoolingCombine combine) {
  return kPoolingCombineNames.print(combine);
}

// MLCW's map from a mid-level score f to a confidence w (mlcw_pooler.hpp): "shifted"
// clamp((f + 1)/2, 0, 1); "positive" clamp(f, 0, 1), the scores themselves as the paper uses them,
// negatives cut; "softmax" exp(f_p) / sum_q exp(f_q) over the classes of one cell; "argmax" 1 for
// the cell's best class, 0 for the others (a hard partition of the cells into N bins).
enum class MlcwConfidence { shifted, positive, softmax, argmax };
inline constexpr auto kMlcwConfidenceNames =
    enum_names<MlcwConfidence>("confidence", {{MlcwConfidence::shifted, "shifted"},
                                              {MlcwConfidence::positive, "positive"},
                                              {MlcwConfidence::softmax, "softmax"},
                                              {MlcwConfidence::argmax, "argmax"}});
inline std::string to_string(MlcwConfidence confidence) {
  return kMlcwConfidenceNames.print(confidence);
}

// Pyramid levels 0..6 (64 × 64 cells at most; more would be finer than the descriptor grid).
constexpr int kMaxPyramidLevel = 6;

struct PyramidGrid {
  int cols = 1;  // cells along x
  int rows = 1;  // cells along y
};

struct PoolingOptions {
  PoolingType type = PoolingType::max;
  std::vector<int> levels{0, 1, 2};  // pyramid levels l, each a 2^l × 2^l grid (paper §4: 0,1,2)
  std::vector<PyramidGrid> grids;    // custom layout; when non-empty it replaces `levels`
  // Supervised poolers (mwl_pooler.hpp, mlcw_pooler.hpp):
  int mwl_clusters = 16;  // MWL: P feature-space clusters (paper §4: 16)
  int mlcw_level = 4;     // MLCW: level of the mid-level cells, 2^l × 2^l (paper §4: 4)
  int mlcw_folds = 3;     // MLCW: cross-fitting folds of the mid-level classifiers (≥ 2)
  double mlcw_c = 1.0;    // MLCW: cost C of the mid-level linear SVMs
  PoolingCombine combine = PoolingCombine::concat;           // MLCW: concat (d_S = d_P = ½) | mkl
  MlcwConfidence mlcw_confidence = MlcwConfidence::shifted;  // MLCW: score → confidence map
  std::uint64_t seed = 1;  // MWL k-means initialisation, MLCW fold assignment
  void check() const;      // throws icub::Error naming the dotted field ("pooling.levels")
  static const OptionTable<PoolingOptions>& table();
  std::vector<PyramidGrid> layout() const;  // the grids actually used
  int cell_count() const;                   // S
};

// Folds that keep related images together: the cross-fitting of MLCW's mid-level classifiers
// (mlcw_pooler.hpp) and its d_S validation deal GROUPS of training images to folds, not images.
//
// Why: frames of one video sequence (or photographs of one product) are near-duplicates. Dealt
// one by one, a frame's neighbours land in the other folds, so the mid-level classifiers that
// weight it have seen almost the same image, and its training-time confidences are far higher
// than a test image's; the final classifier then learns to trust the feature-space block more
// than it deserves. A group is whatever makes images related: the sequence, the instance, the
// image and its flipped copy (docs/tuning.md#mlcw-cross-fitting-by-group).
//
// A class with fewer groups than folds (a twin class folder that is one sequence) has each of its
// groups cut into `folds` blocks of consecutive items (frames in file order), so only the frames
// at the blocks' borders have a near neighbour on the other side.
//
//   std::vector<int> fold = grouped_folds(labels, folder.groups(), n_classes, 3, seed);

// The groups refined so that every class has at least `folds` of them where it has that many
// items: a class with fewer distinct groups has each cut into `folds` blocks of consecutive
// items. Returns one unit id per item (0, 1, ... in order of first appearance). Empty `groups`:
// every item its own unit. Throws icub::Error when the sizes disagree or folds < 1.
std::vector<int> fold_units(const std::vector<int>& labels, const std::vector<int>& groups,
                            int folds);

// The fold of each item: per class, its units (fold_units) shuffled (seeded), then dealt largest
// first, each to the fold holding the fewest items of the class (ties: fewest items overall,
// then the lowest fold), so a unit is never split and the classes stay balanced across folds.
std::vector<int> grouped_folds(const std::vector<int>& labels, const std::vector<int>& groups,
                               int n_classes, int folds, std::uint64_t seed);

struct PoolerTrainingSet {
  const std::vector<EncodedImage>& encoded;  // training encodings, one per image
  const std::vector<int>& labels;            // class index of each image
  int n_classes = 0;
  const Eigen::MatrixXf& descriptor_sample;  // d × N sample of training descriptors
  // Related images (one sequence, one instance, an image and its flip) share a group id, and
  // MLCW's cross-fitting keeps a group in one fold (grouped_folds above); empty: every image alone.
  std::vector<int> groups{};
};

class Pooler {
 public:
  virtual ~Pooler() = default;
  virtual Representation pool(const EncodedImage& encoded) const = 0;
  virtual Representation pool(const EncodedImage& encoded,
                              const Descriptors& /*descriptors*/) const {
    return pool(encoded);
  }
  // Length of z for a dictionary of K atoms.
  virtual int output_dimension(int dictionary_size) const = 0;
  virtual std::string name() const = 0;

  // Trainable poolers only (default: nothing to learn).
  virtual bool needs_fit() const { return false; }
  virtual void fit(const PoolerTrainingSet& /*training*/) {}
  virtual void save(ArchiveWriter& /*archive*/, const std::string& /*prefix*/) const {}
  virtual void load(const ArchiveReader& /*archive*/, const std::string& /*prefix*/) {}
};

// Builds the pooler of `options.type`. Options are checked first.
std::unique_ptr<Pooler> make_pooler(const PoolingOptions& options);

// Spatial-pyramid max or average pooling (the registry's "max" and "avg").
class SpatialPyramidPooler : public Pooler {
 public:
  enum class Operator { max, average };
  SpatialPyramidPooler(Operator op, std::vector<PyramidGrid> grids);
  Representation pool(const EncodedImage& encoded) const override;
  int output_dimension(int dictionary_size) const override;
  std::string name() const override { return op_ == Operator::max ? "max" : "avg"; }

 private:
  Operator op_;
  std::vector<PyramidGrid> grids_;
  int cells_ = 0;
};

// Index of the cell of `grid` holding a point at (x, y) in a width × height image.
int pyramid_cell(const PyramidGrid& grid, float x, float y, int width, int height);

// The cell of every descriptor in every grid of `grids`, as a global cell index over the whole
// layout (grid by grid, cells row-major): entry g·M + i is descriptor i's cell in grid g.
std::vector<int> layout_cells(const std::vector<PyramidGrid>& grids, const EncodedImage& encoded);

}  // namespace icub::recognition
