// The option tables of the pipeline's stages (common/option_table.hpp): every field's dotted
// name, help line and check, declared once; each stage's check() is its table's.
#include <sstream>
#include <string>
#include <vector>

#include "atom_search/coding_kernels.hpp"
#include "common/json_integer.hpp"
#include "common/option_table.hpp"
#include "recognition/classifier.hpp"
#include "recognition/coder.hpp"
#include "recognition/dense_sift.hpp"
#include "recognition/dictionary.hpp"
#include "recognition/normalization.hpp"
#include "recognition/pooling.hpp"

namespace icub::recognition {
namespace {

namespace checks = option_checks;

// Pyramid grids as text "1x1,2x2,3x1" (cols x rows), in JSON and YAML as [[1, 1], [2, 2], [3, 1]].
OptionCodec<std::vector<PyramidGrid>> grid_codec() {
  using Grids = std::vector<PyramidGrid>;
  OptionCodec<Grids> codec;
  codec.kind = "COLSxROWS, comma-separated";
  codec.to_json = [](const Grids& grids) {
    nlohmann::json json = nlohmann::json::array();
    for (const auto& g : grids) json.push_back({g.cols, g.rows});
    return json;
  };
  codec.from_json = [](const nlohmann::json& json) {
    Grids grids;
    for (const auto& g : json)
      grids.push_back({json_integer<int>(g.at(0)), json_integer<int>(g.at(1))});
    return grids;
  };
  codec.parse = [](std::string_view text) {
    Grids grids;
    if (text.empty()) return grids;
    std::size_t start = 0;
    while (true) {
      const std::size_t comma = text.find(',', start);
      const std::string_view item = text.substr(start, comma - start);
      const std::size_t x = item.find('x');
      try {
        if (x == std::string_view::npos) throw Error("no x");
        grids.push_back({option_values::parse_number<int>(item.substr(0, x)),
                         option_values::parse_number<int>(item.substr(x + 1))});
      } catch (const Error&) {
        throw Error(std::string("expected grids COLSxROWS, comma-separated (e.g. 1x1,3x1), got '")
                        .append(text)
                        .append("'"),
                    Error::Kind::bad_usage);
      }
      if (comma == std::string_view::npos) break;
      start = comma + 1;
    }
    return grids;
  };
  codec.print = [](const Grids& grids) {
    std::ostringstream text;
    for (std::size_t i = 0; i < grids.size(); ++i)
      text << (i ? "," : "") << grids[i].cols << 'x' << grids[i].rows;
    return text.str();
  };
  codec.from_yaml = [](const YAML::Node& node, const std::string& field,
                       const yaml::YamlContext& context) {
    if (!node.IsSequence()) context.fail(node, field, "expected a list of [cols, rows] pairs");
    Grids grids;
    for (std::size_t i = 0; i < node.size(); ++i) {
      const std::string where = field + "[" + std::to_string(i) + "]";
      const std::vector<int> pair = yaml::as_ints(node[i], where, context);
      if (pair.size() != 2) context.fail(node[i], where, "expected [cols, rows]");
      grids.push_back({pair[0], pair[1]});
    }
    return grids;
  };
  return codec;
}

}  // namespace

const OptionTable<DenseSiftOptions>& DenseSiftOptions::table() {
  using O = DenseSiftOptions;
  static const auto table =
      OptionTable<O>()
          .add("sift.step", &O::step, "Dense SIFT grid step in pixels", checks::at_least(1))
          .add("sift.patch_sizes", &O::patch_sizes,
               "SIFT patch sides in pixels, multiples of 4 (e.g. 16 or 8,16,24,32)",
               checks::non_empty<int>(checks::require<int>(
                   [](int p) { return p >= 4 && p % 4 == 0; },
                   "every patch size must be a positive multiple of 4 (4x4 spatial bins)")))
          .add("sift.gaussian_window", &O::gaussian_window,
               "Gaussian-weighted bins instead of VLFeat's flat window")
          .add("sift.contrast_threshold", &O::contrast_threshold,
               "Patches with a smaller gradient norm become zero descriptors",
               checks::at_least(0.0f));
  return table;
}

const OptionTable<DictionaryOptions>& DictionaryOptions::table() {
  using O = DictionaryOptions;
  static const auto table =
      OptionTable<O>()
          .add_enum("dictionary.method", &O::method,
                    "k-means atoms, or atoms sampled at random from the descriptors",
                    kDictionaryMethodNames)
          // One atom would give every descriptor the same code.
          .add("dictionary.size", &O::size, "Dictionary atoms K", checks::at_least(2))
          .add("dictionary.max_samples", &O::max_samples,
               "Descriptors sampled for learning the dictionary (at least K)", checks::at_least(1))
          .add_enum("dictionary.algorithm", &O::algorithm, "k-means algorithm",
                    kKmeansAlgorithmNames)
          .add("dictionary.max_iterations", &O::max_iterations, "k-means iterations at most",
               checks::at_least(1))
          .add("dictionary.seed", &O::seed, "Seed of the descriptor sample and of k-means++")
          .rule([](const O& o) {
            if (o.max_samples < o.size)
              throw usage_error(std::string("must be ≥ dictionary.size (")
                                    .append(std::to_string(o.size))
                                    .append("), got ")
                                    .append(std::to_string(o.max_samples)),
                                "dictionary.max_samples");
          });
  return table;
}

const OptionTable<CoderOptions>& CoderOptions::table() {
  using O = CoderOptions;
  static const auto table =
      OptionTable<O>()
          .add_enum("coder.type", &O::type, "Coder", kCoderTypeNames)
          .add("coder.neighbours", &O::neighbours, "LLC and BCE: atoms k per descriptor",
               checks::in_range(1, detail::TopK::kMaxK))
          .add("coder.lambda", &O::lambda, "Sparse coding: weight λ of the l1 term",
               checks::above(0.0f))
          .add("coder.llc_ridge", &O::llc_ridge,
               "LLC: ridge added to the local covariance, times its trace", checks::at_least(0.0f))
          .add("coder.bce_comparisons", &O::bce_comparisons,
               "bce-ann: distance comparisons c per descriptor", checks::at_least(1))
          .add("coder.bce_trees", &O::bce_trees, "bce-ann: trees of the kd-forest",
               checks::at_least(1));
  return table;
}

const OptionTable<PoolingOptions>& PoolingOptions::table() {
  using O = PoolingOptions;
  const auto grid_side = [](const PyramidGrid& g) {
    return g.cols >= 1 && g.rows >= 1 && g.cols <= 64 && g.rows <= 64;
  };
  static const auto table =
      OptionTable<O>()
          .add_enum("pooling.type", &O::type, "Pooling", kPoolingTypeNames)
          .add("pooling.levels", &O::levels, "Pyramid levels l, each a 2^l x 2^l grid",
               checks::each(checks::in_range(0, kMaxPyramidLevel)))
          .add("pooling.grids", &O::grids,
               "Custom pyramid grids COLSxROWS (e.g. 1x1,2x2,3x1); replace the levels",
               checks::each(
                   checks::require<PyramidGrid>(grid_side, "grid cells per side must be in 1..64")),
               grid_codec())
          .add("pooling.mwl_clusters", &O::mwl_clusters, "MWL: feature-space clusters P",
               checks::in_range(1, 256))
          .add("pooling.mlcw_level", &O::mlcw_level, "MLCW: pyramid level of the mid-level cells",
               checks::in_range(0, kMaxPyramidLevel))
          .add("pooling.mlcw_folds", &O::mlcw_folds,
               "MLCW: cross-fitting folds of the mid-level classifiers", checks::at_least(2))
          .add("pooling.mlcw_c", &O::mlcw_c, "MLCW: SVM cost C of the mid-level classifiers",
               checks::above(0.0))
          .add_enum("pooling.combine", &O::combine,
                    "MLCW block weights: halves, or d_S validated on held-out training data",
                    kPoolingCombineNames)
          .add_enum("pooling.mlcw_confidence", &O::mlcw_confidence,
                    "MLCW: map of mid-level scores to confidences", kMlcwConfidenceNames)
          .absent_means_default()  // models saved before the map could be chosen
          .add("pooling.seed", &O::seed, "Seed of MWL's k-means and MLCW's folds")
          .rule([](const O& o) {
            if (o.grids.empty() && o.levels.empty())
              throw usage_error("the pyramid needs at least one level or grid", "pooling.levels");
          });
  return table;
}

const OptionTable<NormalizationOptions>& NormalizationOptions::table() {
  using O = NormalizationOptions;
  static const auto table =
      OptionTable<O>()
          .add("normalization.power", &O::power, "Power-normalisation exponent α (1: none)",
               checks::in_range(0.0f, 1.0f))
          .add("normalization.l2", &O::l2, "Divide by the global l2 norm afterwards");
  return table;
}

const OptionTable<ClassifierOptions>& ClassifierOptions::table() {
  using O = ClassifierOptions;
  static const auto table =
      OptionTable<O>()
          .add_enum("classifier.type", &O::type, "Classifier", kClassifierTypeNames)
          .add("classifier.c", &O::c, "SVM cost C", checks::above(0.0))
          .add("classifier.dual", &O::dual, "SVM: dual solver (false: primal)")
          .add("classifier.bias", &O::bias, "SVM: append the bias feature")
          .add("classifier.epsilon", &O::epsilon,
               "SVM stopping tolerance (0: the solver's default)", checks::at_least(0.0))
          .add("classifier.weighted", &O::weighted, "Weighted SVM for unbalanced classes (eq. 17)")
          .add("classifier.cross_validate", &O::cross_validate,
               "Pick C by k-fold cross-validation over classifier.c_grid")
          .add("classifier.c_grid", &O::c_grid, "Candidate C values of the cross-validation")
          .add("classifier.folds", &O::folds, "Folds k of the cross-validation")
          .add("classifier.seed", &O::seed, "Seed of the cross-validation folds")
          .add("classifier.lambda", &O::lambda, "RLS ridge λ", checks::above(0.0))
          .rule([](const O& o) {
            if (!o.cross_validate) return;
            try {
              checks::non_empty<double>(checks::above(0.0))(o.c_grid);
            } catch (const Error& e) {
              throw usage_error(e.message(), "classifier.c_grid");
            }
            if (o.folds < 2)
              throw usage_error("cross-validation needs at least 2 folds", "classifier.folds");
          });
  return table;
}

void DenseSiftOptions::check() const {
  table().check(*this);
}
void DictionaryOptions::check() const {
  table().check(*this);
}
void CoderOptions::check() const {
  table().check(*this);
}
void PoolingOptions::check() const {
  table().check(*this);
}
void NormalizationOptions::check() const {
  table().check(*this);
}
void ClassifierOptions::check() const {
  table().check(*this);
}

}  // namespace icub::recognition
