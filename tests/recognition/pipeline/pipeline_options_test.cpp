// The pipeline's options: one dotted name per field (the JSON keys, the check's field names),
// enumerations that round-trip every value (approximate BCE included), and model files written
// before approximate BCE was a coder type.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "common/option_table.hpp"
#include "recognition/coding/coder_test_support.hpp"
#include "recognition/pipeline.hpp"

namespace {

using namespace icub::recognition;
using icub::Error;

template <typename Names>
void expect_round_trip(const Names& names) {
  for (const auto value : names.values()) EXPECT_EQ(names.parse(names.print(value)), value);
}

TEST(PipelineOptionNames, EveryEnumerationRoundTrips) {
  expect_round_trip(kCoderTypeNames);
  expect_round_trip(kPoolingTypeNames);
  expect_round_trip(kPoolingCombineNames);
  expect_round_trip(kClassifierTypeNames);
  expect_round_trip(kDictionaryMethodNames);
  expect_round_trip(kKmeansAlgorithmNames);
  EXPECT_EQ(kCoderTypeNames.names(),
            (std::vector<std::string>{"vq", "sc", "llc", "bce", "bce-ann"}));
  EXPECT_EQ(parse_coder_type("bce-ann"), CoderType::bce_ann);
  EXPECT_EQ(to_string(CoderType::bce_ann), "bce-ann");
}

TEST(PipelineOptionNames, EveryCoderIsNamedByItsType) {
  const auto dictionary = icub::recognition::testing::unit_dictionary(16, 40, 3);
  for (const CoderType type : kCoderTypeNames.values())
    EXPECT_EQ(make_coder(CoderOptions{.type = type}, dictionary)->name(), to_string(type));
}

TEST(PipelineOptionNames, AnUnknownCoderNamesTheFieldAndListsTheCoders) {
  try {
    parse_coder_type("fisher");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.field().value_or(""), "coder.type");
    EXPECT_EQ(e.kind(), Error::Kind::bad_usage);
    EXPECT_EQ(e.message(), "unknown coder 'fisher' (expected vq, sc, llc, bce or bce-ann)");
  }
}

// The model file's keys, as the first format version wrote them (less coder.bce_approximate,
// which is now the coder type bce-ann).
const std::set<std::string> kModelKeys{"sift.step",
                                       "sift.patch_sizes",
                                       "sift.gaussian_window",
                                       "sift.contrast_threshold",
                                       "dictionary.method",
                                       "dictionary.size",
                                       "dictionary.max_samples",
                                       "dictionary.algorithm",
                                       "dictionary.max_iterations",
                                       "dictionary.seed",
                                       "coder.type",
                                       "coder.neighbours",
                                       "coder.lambda",
                                       "coder.llc_ridge",
                                       "coder.bce_comparisons",
                                       "coder.bce_trees",
                                       "pooling.type",
                                       "pooling.levels",
                                       "pooling.grids",
                                       "pooling.mwl_clusters",
                                       "pooling.mlcw_level",
                                       "pooling.mlcw_folds",
                                       "pooling.mlcw_c",
                                       "pooling.mlcw_confidence",
                                       "pooling.combine",
                                       "pooling.seed",
                                       "normalization.power",
                                       "normalization.l2",
                                       "classifier.type",
                                       "classifier.c",
                                       "classifier.dual",
                                       "classifier.bias",
                                       "classifier.epsilon",
                                       "classifier.weighted",
                                       "classifier.cross_validate",
                                       "classifier.c_grid",
                                       "classifier.folds",
                                       "classifier.seed",
                                       "classifier.lambda",
                                       "augment_flip",
                                       "threads"};

// The dotted paths of a JSON object's leaves.
void leaves(const nlohmann::json& json, const std::string& prefix, std::set<std::string>& out) {
  for (const auto& [key, value] : json.items()) {
    const std::string name = prefix.empty() ? key : prefix + "." + key;
    if (value.is_object())
      leaves(value, name, out);
    else
      out.insert(name);
  }
}

TEST(PipelineOptionNames, TheJsonKeysAreTheDottedNames) {
  std::set<std::string> names;
  for (const auto& field : PipelineOptions::table().fields()) names.insert(field.name);
  EXPECT_EQ(names, kModelKeys);
  std::set<std::string> keys;
  leaves(to_json(PipelineOptions{}), "", keys);
  EXPECT_EQ(keys, kModelKeys);
  const nlohmann::json json = to_json(PipelineOptions{});
  EXPECT_EQ(json.at("dictionary").at("size"), 1024);
  EXPECT_EQ(json.at("coder").at("type"), "bce");
  EXPECT_EQ(json.at("pooling").at("combine"), "concat");
  EXPECT_EQ(json.at("classifier").at("type"), "svm");
}

TEST(PipelineOptionNames, JsonRoundTripsEveryNonDefaultValue) {
  PipelineOptions o;
  o.sift.patch_sizes = {8, 16};
  o.dictionary.method = DictionaryOptions::Method::random;
  o.dictionary.algorithm = DictionaryOptions::KmeansAlgorithm::ann;
  o.coder.type = CoderType::bce_ann;
  o.pooling.type = PoolingType::mlcw_fsr;
  o.pooling.combine = PoolingCombine::mkl;
  o.pooling.grids = {{1, 1}, {3, 1}};
  o.pooling.mlcw_confidence = MlcwConfidence::argmax;
  o.classifier.type = ClassifierType::rls;
  o.augment_flip = true;
  const PipelineOptions back = pipeline_options_from_json(to_json(o));
  EXPECT_EQ(to_json(back), to_json(o));
  EXPECT_EQ(back.coder.type, CoderType::bce_ann);
  EXPECT_EQ(back.pooling.type, PoolingType::mlcw_fsr);
  EXPECT_EQ(back.dictionary.method, DictionaryOptions::Method::random);
}

TEST(PipelineOptionNames, OldModelFilesWithoutTheConfidenceMapLoadWithTheDefault) {
  PipelineOptions o;
  o.pooling.type = PoolingType::mlcw;
  nlohmann::json old = to_json(o);
  old["pooling"].erase("mlcw_confidence");
  const PipelineOptions back = pipeline_options_from_json(old);
  EXPECT_EQ(back.pooling.mlcw_confidence, MlcwConfidence::shifted);
  EXPECT_EQ(back.pooling.type, PoolingType::mlcw);
  old["pooling"].erase("mlcw_level");  // the older fields stay required
  EXPECT_THROW(pipeline_options_from_json(old), Error);
}

TEST(PipelineOptionNames, OldModelFilesWithBceApproximateStillLoad) {
  nlohmann::json old = to_json(PipelineOptions{});
  old["coder"]["bce_approximate"] = true;  // and "type": "bce"
  EXPECT_EQ(pipeline_options_from_json(old).coder.type, CoderType::bce_ann);
  old["coder"]["bce_approximate"] = false;
  EXPECT_EQ(pipeline_options_from_json(old).coder.type, CoderType::bce);
  old["coder"]["type"] = "llc";
  old["coder"]["bce_approximate"] = true;  // ignored for other coders, as before
  EXPECT_EQ(pipeline_options_from_json(old).coder.type, CoderType::llc);
  old["coder"]["type"] = "fancy";
  try {
    pipeline_options_from_json(old);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.field().value_or(""), "coder.type");
    EXPECT_NE(e.message().find("unknown coder 'fancy'"), std::string::npos) << e.what();
  }
}

TEST(PipelineOptionNames, ModelFileIntegersRefuseFractionsAndOutOfRangeNumbers) {
  // Read with a plain cast these were undefined behaviour (UBSan) or silently truncated.
  const auto field_of = [](const nlohmann::json& json) {
    try {
      pipeline_options_from_json(json);
    } catch (const Error& e) {
      EXPECT_NE(e.message().find("whole number"), std::string::npos) << e.what();
      return e.field().value_or("");
    }
    ADD_FAILURE() << "no error for " << json.dump();
    return std::string();
  };
  nlohmann::json bad = to_json(PipelineOptions{});
  bad["dictionary"]["size"] = 64.5;
  EXPECT_EQ(field_of(bad), "dictionary.size");
  bad["dictionary"]["size"] = 1e300;
  EXPECT_EQ(field_of(bad), "dictionary.size");
  bad = to_json(PipelineOptions{});
  bad["pooling"]["grids"] = nlohmann::json::array({nlohmann::json::array({1.5, 1})});
  EXPECT_EQ(field_of(bad), "pooling.grids");
}

TEST(PipelineOptionNames, CheckErrorsNameTheDottedFieldAndTheRange) {
  const auto error_of = [](const PipelineOptions& o) {
    try {
      o.check();
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), Error::Kind::bad_usage);
      return std::string(e.what());
    }
    return std::string("no error");
  };
  PipelineOptions o;
  o.dictionary.size = 1;
  EXPECT_EQ(error_of(o), "dictionary.size: must be ≥ 2, got 1");
  o = {};
  o.dictionary.size = 2048;
  o.dictionary.max_samples = 1000;
  EXPECT_EQ(error_of(o), "dictionary.max_samples: must be ≥ dictionary.size (2048), got 1000");
  o = {};
  o.coder.neighbours = 0;
  EXPECT_EQ(error_of(o), "coder.neighbours: must lie in [1, 64], got 0");
  o = {};
  o.sift.patch_sizes = {16, 10};
  EXPECT_EQ(error_of(o),
            "sift.patch_sizes: every patch size must be a positive multiple of 4 (4x4 spatial "
            "bins)");
  o = {};
  o.pooling.levels = {0, 7};
  EXPECT_EQ(error_of(o), "pooling.levels: must lie in [0, 6], got 7");
  o = {};
  o.classifier.cross_validate = true;
  o.classifier.folds = 1;
  EXPECT_EQ(error_of(o), "classifier.folds: cross-validation needs at least 2 folds");
  o.classifier.cross_validate = false;  // folds only matter with cross-validation
  EXPECT_EQ(error_of(o), "no error");
}

TEST(PipelineOptionNames, TextSetsTheSameOptionsAsTheMembers) {
  PipelineOptions by_text;
  const auto& table = PipelineOptions::table();
  table.set(by_text, "dictionary.size", "64");
  table.set(by_text, "coder.type", "bce-ann");
  table.set(by_text, "pooling.grids", "1x1,3x1");
  table.set(by_text, "sift.patch_sizes", "8,16");
  table.set(by_text, "classifier.weighted", "true");
  PipelineOptions by_member;
  by_member.dictionary.size = 64;
  by_member.coder.type = CoderType::bce_ann;
  by_member.pooling.grids = {{1, 1}, {3, 1}};
  by_member.sift.patch_sizes = {8, 16};
  by_member.classifier.weighted = true;
  EXPECT_EQ(to_json(by_text), to_json(by_member));
  EXPECT_EQ(table.find("pooling.grids")->print(by_text), "1x1,3x1");
  EXPECT_THROW(table.set(by_text, "pooling.grids", "1x"), Error);
}

}  // namespace
