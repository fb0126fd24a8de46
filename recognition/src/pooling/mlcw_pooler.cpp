// MLCW: mid-level classification weights, cross-fitted, and the SPR/FSR combination (paper
// eq. 9–15; see mlcw_pooler.hpp).
#include "recognition/mlcw_pooler.hpp"

#include <algorithm>
#include <charconv>
#include <cstring>
#include <limits>

#include "common/error.hpp"
#include "common/json_errors.hpp"
#include "common/json_integer.hpp"
#include "recognition/normalization.hpp"

namespace icub::recognition {
namespace {

constexpr double kSpatialWeightGrid[] = {0.1, 0.3, 0.5, 0.7, 0.9};

Eigen::MatrixXf pooled_cells(const EncodedImage& encoded, const PyramidGrid& grid) {
  const SpatialPyramidPooler pooler(SpatialPyramidPooler::Operator::max, {grid});
  const Representation z = pooler.pool(encoded);
  Eigen::MatrixXf cells =
      Eigen::Map<const Eigen::MatrixXf>(z.data(), encoded.codes.rows(), grid.cols * grid.rows);
  for (Eigen::Index s = 0; s < cells.cols(); ++s) {
    const float norm = cells.col(s).norm();
    if (norm > 0.0f) cells.col(s) /= norm;
  }
  return cells;
}

// f_p(φ_s) for every cell s of `grid` and class p (N × cells) straight from the sparse codes:
// φ_s is max-pooled (rule of pooling.hpp) and l2-normalised, and only its non-zero entries meet
// the weights — no dense K × cells matrix (an empty cell scores b). Descriptors are bucketed by
// cell (counting sort); a K-long scratch with a per-cell stamp pools each cell in O(its entries).
Eigen::MatrixXf sparse_cell_scores(const EncodedImage& encoded, const PyramidGrid& grid,
                                   const LinearModel& model) {
  const int cells = grid.cols * grid.rows;
  const int K = static_cast<int>(encoded.codes.rows());
  const auto M = static_cast<std::size_t>(encoded.codes.cols());
  std::vector<int> cell_of(M), start(cells + 1, 0);
  for (std::size_t i = 0; i < M; ++i) {
    const auto& kp = encoded.keypoints[i];
    cell_of[i] = pyramid_cell(grid, kp.x, kp.y, encoded.image_width, encoded.image_height);
    ++start[cell_of[i] + 1];
  }
  for (int s = 0; s < cells; ++s) start[s + 1] += start[s];
  std::vector<int> order(M), next(start.begin(), start.end() - 1);
  for (std::size_t i = 0; i < M; ++i) order[next[cell_of[i]]++] = static_cast<int>(i);

  const Eigen::MatrixXf weights_t = model.weights.transpose();  // N × K: class scores per atom
  Eigen::MatrixXf scores = model.bias.replicate(1, cells);
  std::vector<float> value(K);
  std::vector<int> stamp(K, -1), stored(K, 0), atoms;
  for (int s = 0; s < cells; ++s) {
    atoms.clear();
    for (int r = start[s]; r < start[s + 1]; ++r)
      for (Codes::InnerIterator it(encoded.codes, order[r]); it; ++it) {
        const auto j = static_cast<int>(it.row());
        if (stamp[j] != s) {
          stamp[j] = s;
          value[j] = it.value();
          stored[j] = 1;
          atoms.push_back(j);
        } else {
          value[j] = std::max(value[j], it.value());
          ++stored[j];
        }
      }
    const int members = start[s + 1] - start[s];
    float squared_norm = 0;
    for (int j : atoms) {
      if (stored[j] < members) value[j] = std::max(value[j], 0.0f);
      squared_norm += value[j] * value[j];
    }
    if (squared_norm <= 0) continue;
    const float scale = 1.0f / std::sqrt(squared_norm);
    for (int j : atoms) scores.col(s) += (scale * value[j]) * weights_t.col(j);
  }
  return scores;
}

// Mid-level SVMs on the non-empty cells of the images with `use[i]`.
// The cells are kept sparse: a 16×16 grid of K-long descriptors is mostly zeros, and dense
// they take K·256 floats per image (6 GB for 6 000 training images at K = 1024).
LinearModel train_mid_level(const std::vector<Eigen::SparseMatrix<float>>& cells,
                            const std::vector<int>& labels, const std::vector<bool>& use,
                            int n_classes, double c) {
  Eigen::Index count = 0, entries = 0;
  for (std::size_t i = 0; i < cells.size(); ++i)
    if (use[i])
      for (Eigen::Index s = 0; s < cells[i].outerSize(); ++s) {
        const Eigen::Index nonzeros = cells[i].col(s).nonZeros();
        count += nonzeros > 0 ? 1 : 0;
        entries += nonzeros;
      }
  if (count == 0) throw Error("MLCW: no non-empty mid-level cell to train on").field("pooling");
  Eigen::SparseMatrix<float> X(cells.front().rows(), count);
  X.reserve(entries);
  std::vector<int> y;
  y.reserve(count);
  for (std::size_t i = 0; i < cells.size(); ++i)
    if (use[i])
      for (Eigen::Index s = 0; s < cells[i].outerSize(); ++s) {
        if (cells[i].col(s).nonZeros() == 0) continue;
        const auto column = static_cast<Eigen::Index>(y.size());
        X.startVec(column);
        for (Eigen::SparseMatrix<float>::InnerIterator it(cells[i], s); it; ++it)
          X.insertBack(it.row(), column) = it.value();
        y.push_back(labels[i]);
      }
  X.finalize();
  ClassifierOptions svm;
  svm.c = c;
  return train_linear_svm(X, y, n_classes, svm, c);
}

void write_model(ArchiveWriter& archive, const std::string& name, const LinearModel& model) {
  archive.add(name + ".weights", model.weights);
  archive.add(name + ".bias", model.bias);
}

LinearModel read_model(const ArchiveReader& archive, const std::string& name) {
  LinearModel model{archive.matrix(name + ".weights"), archive.matrix(name + ".bias")};
  if (model.bias.size() != model.weights.cols())
    throw Error("mid-level model's bias and weights disagree").file(archive.path()).field(name);
  return model;
}

}  // namespace

std::uint64_t encoding_fingerprint(const EncodedImage& encoded) {
  std::uint64_t hash = 14695981039346656037ull;
  const auto mix = [&](const void* data, std::size_t bytes) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < bytes; ++i) hash = (hash ^ p[i]) * 1099511628211ull;
  };
  const std::int64_t shape[4] = {encoded.codes.rows(), encoded.codes.cols(), encoded.image_width,
                                 encoded.image_height};
  mix(shape, sizeof shape);
  for (Eigen::Index i = 0; i < encoded.codes.outerSize(); ++i)
    for (Codes::InnerIterator it(encoded.codes, i); it; ++it) {
      const std::int64_t where[2] = {i, it.row()};
      const float value = it.value();
      mix(where, sizeof where);
      mix(&value, sizeof value);
    }
  return hash;
}

Representation weighted_feature_space_pool(const EncodedImage& encoded, const PyramidGrid& grid,
                                           const Eigen::MatrixXf& weights) {
  const Codes& codes = encoded.codes;
  const int K = static_cast<int>(codes.rows());
  const int M = static_cast<int>(codes.cols());
  const int N = static_cast<int>(weights.rows());
  if (weights.cols() != grid.cols * grid.rows)
    throw Error("one weight column per mid-level cell is needed").field("weights");
  if (static_cast<int>(encoded.keypoints.size()) != M)
    throw Error("codes and keypoints disagree in count").field("EncodedImage.keypoints");
  // Atom-major scratch (the N class bins of atom j side by side); every descriptor is a member
  // of every bin (X_p: all descriptors, eq. 13), so one stored-count per atom serves all bins.
  Eigen::MatrixXf best = Eigen::MatrixXf::Constant(N, K, -std::numeric_limits<float>::infinity());
  std::vector<int> stored(K, 0);
  for (int i = 0; i < M; ++i) {
    const auto& kp = encoded.keypoints[i];
    const int cell = pyramid_cell(grid, kp.x, kp.y, encoded.image_width, encoded.image_height);
    const auto w = weights.col(cell);
    for (Codes::InnerIterator it(codes, i); it; ++it) {
      best.col(it.row()) = best.col(it.row()).cwiseMax(w * it.value());
      ++stored[it.row()];
    }
  }
  for (int j = 0; j < K; ++j)
    if (M == 0 || stored[j] < M) best.col(j) = best.col(j).cwiseMax(0.0f);
  Representation psi(static_cast<Eigen::Index>(N) * K);  // [Ψ_1 … Ψ_N], K entries each
  Eigen::Map<Eigen::MatrixXf>(psi.data(), K, N) = best.transpose();
  return psi;
}

MlcwPooler::MlcwPooler(const PoolingOptions& options, bool with_spatial_pyramid)
    : options_(options),
      with_pyramid_(with_spatial_pyramid),
      mid_grid_{1 << options.mlcw_level, 1 << options.mlcw_level},
      cells_(options.cell_count()) {
  if (!with_pyramid_) spatial_weight_ = 0.0;
}

int MlcwPooler::output_dimension(int dictionary_size) const {
  if (n_classes_ == 0) throw Error("MLCW pooler used before fit").field("pooling");
  return dictionary_size * ((with_pyramid_ ? cells_ : 0) + n_classes_);
}

Eigen::MatrixXf MlcwPooler::cell_descriptors(const EncodedImage& encoded) const {
  return pooled_cells(encoded, mid_grid_);
}

int MlcwPooler::training_fold_of(const EncodedImage& encoded) const {
  if (fold_by_fingerprint_.empty()) return -1;
  const auto found = fold_by_fingerprint_.find(encoding_fingerprint(encoded));
  return found == fold_by_fingerprint_.end() ? -1 : found->second;
}

const LinearModel& MlcwPooler::model_for(const EncodedImage& encoded) const {
  if (n_classes_ == 0) throw Error("MLCW pooler used before fit").field("pooling");
  const int fold = training_fold_of(encoded);
  return fold < 0 ? full_model_ : fold_models_.at(fold);
}

Eigen::MatrixXf MlcwPooler::cell_weights(const EncodedImage& encoded) const {
  const LinearModel& model = model_for(encoded);
  if (model.dimension() != encoded.codes.rows())
    throw Error("codes have " + std::to_string(encoded.codes.rows()) +
                " atoms, the mid-level classifiers " + std::to_string(model.dimension()))
        .field("EncodedImage.codes");
  if (static_cast<Eigen::Index>(encoded.keypoints.size()) != encoded.codes.cols())
    throw Error("codes and keypoints disagree in count").field("EncodedImage.keypoints");
  return mlcw_confidences(sparse_cell_scores(encoded, mid_grid_, model), options_.mlcw_confidence);
}

Eigen::MatrixXf mlcw_confidences(const Eigen::MatrixXf& scores, MlcwConfidence map) {
  switch (map) {
    case MlcwConfidence::shifted:
      return scores.unaryExpr([](float s) { return mlcw_confidence(s); });
    case MlcwConfidence::positive:
      return scores.cwiseMax(0.0f).cwiseMin(1.0f);
    case MlcwConfidence::softmax: {
      // Shifted by the column's maximum so that exp never overflows.
      Eigen::MatrixXf w = (scores.rowwise() - scores.colwise().maxCoeff()).array().exp().matrix();
      return w.array().rowwise() / w.colwise().sum().array();
    }
    case MlcwConfidence::argmax: {
      Eigen::MatrixXf w = Eigen::MatrixXf::Zero(scores.rows(), scores.cols());
      if (scores.rows() == 0) return w;
      for (Eigen::Index s = 0; s < scores.cols(); ++s) {
        Eigen::Index best = 0;
        scores.col(s).maxCoeff(&best);
        w(best, s) = 1.0f;
      }
      return w;
    }
  }
  throw Error("unknown MLCW confidence map").field("pooling.mlcw_confidence");
}

nlohmann::json to_json(const MidLevelAgreement& agreement) {
  return {{"own", agreement.own},
          {"best_other", agreement.best_other},
          {"own_on_top", agreement.own_on_top},
          {"cells", agreement.cells},
          {"images", agreement.images}};
}

MidLevelAgreement MlcwPooler::agreement(const std::vector<EncodedImage>& encoded,
                                        const std::vector<int>& labels) const {
  if (labels.size() != encoded.size())
    throw Error("one label per encoding is needed").field("labels");
  if (n_classes_ < 2) throw Error("agreement needs two classes or more").field("n_classes");
  MidLevelAgreement result;
  for (std::size_t i = 0; i < encoded.size(); ++i) {
    const int label = labels[i];
    if (label < 0 || label >= n_classes_)
      throw Error("label " + std::to_string(label) + " is not a class of the pooler")
          .field("labels");
    const Eigen::MatrixXf cells = cell_descriptors(encoded[i]);
    const Eigen::MatrixXf weights = cell_weights(encoded[i]);
    for (Eigen::Index s = 0; s < cells.cols(); ++s) {
      if (!cells.col(s).any()) continue;
      float other = -1;
      for (int p = 0; p < n_classes_; ++p)
        if (p != label) other = std::max(other, weights(p, s));
      result.own += weights(label, s);
      result.best_other += other;
      result.own_on_top += weights(label, s) > other ? 1 : 0;
      ++result.cells;
    }
    ++result.images;
  }
  if (result.cells > 0) {
    const auto n = static_cast<double>(result.cells);
    result.own /= n;
    result.best_other /= n;
    result.own_on_top /= n;
  }
  return result;
}

Representation MlcwPooler::spatial_block(const EncodedImage& encoded) const {
  return SpatialPyramidPooler(SpatialPyramidPooler::Operator::max, options_.layout()).pool(encoded);
}

Representation MlcwPooler::feature_space_block(const EncodedImage& encoded) const {
  return weighted_feature_space_pool(encoded, mid_grid_, cell_weights(encoded));
}

Representation MlcwPooler::combine(const Representation& phi, const Representation& psi) const {
  if (!with_pyramid_) return psi;
  Representation z(phi.size() + psi.size());
  Representation a = phi, b = psi;
  l2_normalize(a);
  l2_normalize(b);
  z << std::sqrt(static_cast<float>(spatial_weight_)) * a,
      std::sqrt(static_cast<float>(1.0 - spatial_weight_)) * b;
  return z;
}

Representation MlcwPooler::pool(const EncodedImage& encoded) const {
  const Representation psi = feature_space_block(encoded);
  if (!with_pyramid_) return psi;
  return combine(spatial_block(encoded), psi);
}

void MlcwPooler::fit(const PoolerTrainingSet& training) {
  const std::size_t n = training.encoded.size();
  if (n == 0 || training.labels.size() != n)
    throw Error("MLCW needs one label per training encoding").field("labels");
  if (training.n_classes < 1) throw Error("MLCW needs at least one class").field("n_classes");
  std::vector<Eigen::SparseMatrix<float>> cells(n);
  for (std::size_t i = 0; i < n; ++i) cells[i] = cell_descriptors(training.encoded[i]).sparseView();

  const int folds = options_.mlcw_folds;
  training_folds_ =
      grouped_folds(training.labels, training.groups, training.n_classes, folds, options_.seed);
  fold_models_.clear();
  for (int f = 0; f < folds; ++f) {
    std::vector<bool> use(n);
    for (std::size_t i = 0; i < n; ++i) use[i] = training_folds_[i] != f;
    fold_models_.push_back(
        train_mid_level(cells, training.labels, use, training.n_classes, options_.mlcw_c));
  }
  full_model_ = train_mid_level(cells, training.labels, std::vector<bool>(n, true),
                                training.n_classes, options_.mlcw_c);
  n_classes_ = training.n_classes;
  fold_by_fingerprint_.clear();
  for (std::size_t i = 0; i < n; ++i)
    fold_by_fingerprint_[encoding_fingerprint(training.encoded[i])] = training_folds_[i];
  validation_.clear();
  spatial_weight_ = with_pyramid_ ? 0.5 : 0.0;
  if (with_pyramid_ && options_.combine == PoolingCombine::mkl) learn_spatial_weight(training);
}

// Validated grid over d_S (the MKL approximation described at the top of mlcw_pooler.hpp).
void MlcwPooler::learn_spatial_weight(const PoolerTrainingSet& training) {
  const std::size_t n = training.encoded.size();
  std::vector<Representation> phi(n), psi(n);
  for (std::size_t i = 0; i < n; ++i) {
    phi[i] = spatial_block(training.encoded[i]);
    psi[i] = feature_space_block(training.encoded[i]);  // cross-fitted weights
    l2_normalize(phi[i]);
    l2_normalize(psi[i]);
  }
  const std::vector<int> fold = grouped_folds(training.labels, training.groups, training.n_classes,
                                              options_.mlcw_folds, options_.seed + 1);
  double best = -1;
  for (double d : kSpatialWeightGrid) {
    const float a = std::sqrt(static_cast<float>(d)), b = std::sqrt(static_cast<float>(1 - d));
    std::vector<int> correct(training.n_classes, 0), total(training.n_classes, 0);
    for (int f = 0; f < options_.mlcw_folds; ++f) {
      std::vector<std::size_t> train_index, test_index;
      for (std::size_t i = 0; i < n; ++i) (fold[i] == f ? test_index : train_index).push_back(i);
      if (train_index.empty() || test_index.empty()) continue;
      Eigen::MatrixXf X(phi[0].size() + psi[0].size(), train_index.size());
      std::vector<int> y;
      for (std::size_t r = 0; r < train_index.size(); ++r) {
        X.col(r) << a * phi[train_index[r]], b * psi[train_index[r]];
        y.push_back(training.labels[train_index[r]]);
      }
      const LinearModel model = train_linear_svm(X, y, training.n_classes, {}, 1.0);
      for (std::size_t i : test_index) {
        Representation z(X.rows());
        z << a * phi[i], b * psi[i];
        Eigen::Index predicted = 0;
        model.scores(z).maxCoeff(&predicted);
        ++total[training.labels[i]];
        correct[training.labels[i]] += predicted == training.labels[i] ? 1 : 0;
      }
    }
    double score = 0;
    int counted = 0;
    for (int k = 0; k < training.n_classes; ++k)
      if (total[k] > 0) score += static_cast<double>(correct[k]) / total[k], ++counted;
    score /= std::max(counted, 1);
    validation_.emplace_back(d, score);
    const bool closer = std::abs(d - 0.5) < std::abs(spatial_weight_ - 0.5);
    if (score > best + 1e-12 || (std::abs(score - best) <= 1e-12 && closer)) {
      best = score;
      spatial_weight_ = d;
    }
  }
}

void MlcwPooler::save(ArchiveWriter& archive, const std::string& prefix) const {
  nlohmann::json fingerprints = nlohmann::json::array();
  for (const auto& [fingerprint, fold] : fold_by_fingerprint_)
    fingerprints.push_back({std::to_string(fingerprint), fold});
  nlohmann::json validation = nlohmann::json::array();
  for (const auto& [d, accuracy] : validation_) validation.push_back({d, accuracy});
  archive.header()[prefix] = {{"type", name()},
                              {"n_classes", n_classes_},
                              {"spatial_weight", spatial_weight_},
                              {"mkl_validation", validation},
                              {"folds", static_cast<int>(fold_models_.size())},
                              {"training_folds", training_folds_},
                              {"fingerprints", fingerprints}};
  write_model(archive, prefix + ".mid_level", full_model_);
  for (std::size_t f = 0; f < fold_models_.size(); ++f)
    write_model(archive, prefix + ".fold" + std::to_string(f), fold_models_[f]);
}

namespace {

// A fingerprint as saved: the decimal digits of a 64-bit number (std::stoull would also take a
// sign, spaces or trailing text, and throws exceptions of its own).
std::uint64_t parse_fingerprint(const std::string& text) {
  std::uint64_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size())
    throw Error("a fingerprint must be a 64-bit decimal number, got '" + text.substr(0, 40) + "'");
  return value;
}

}  // namespace

void MlcwPooler::load(const ArchiveReader& archive, const std::string& prefix) {
  try {
    const nlohmann::json& h = archive.header().at(prefix);
    if (h.at("type").get<std::string>() != name())
      throw Error("the model's pooler is " + h.at("type").get<std::string>() + ", not " + name())
          .file(archive.path())
          .field(prefix);
    full_model_ = read_model(archive, prefix + ".mid_level");
    fold_models_.clear();
    const int folds = json_integer<int>(h.at("folds"));
    for (int f = 0; f < folds; ++f)
      fold_models_.push_back(read_model(archive, prefix + ".fold" + std::to_string(f)));
    spatial_weight_ = h.at("spatial_weight").get<double>();
    validation_.clear();
    for (const auto& v : h.at("mkl_validation"))
      validation_.emplace_back(v.at(0).get<double>(), v.at(1).get<double>());
    training_folds_.clear();
    for (const auto& fold : h.at("training_folds"))
      training_folds_.push_back(json_integer<int>(fold));
    fold_by_fingerprint_.clear();
    for (const auto& entry : h.at("fingerprints"))
      fold_by_fingerprint_[parse_fingerprint(entry.at(0).get<std::string>())] =
          json_integer<int>(entry.at(1));
    n_classes_ = json_integer<int>(h.at("n_classes"));
  } catch (const nlohmann::json::exception& e) {
    throw Error("bad MLCW pooler header: " + describe_json_error(e))
        .file(archive.path())
        .field(prefix);
  } catch (const Error& e) {
    if (e.file()) throw;
    throw Error("bad MLCW pooler header: " + e.message()).file(archive.path()).field(prefix);
  }
  if (full_model_.n_classes() != n_classes_)
    throw Error("MLCW mid-level model disagrees with its class count")
        .file(archive.path())
        .field(prefix);
}

}  // namespace icub::recognition
