// MLCW pooling on hand-built codes: confidences, weighted max per class bin (eq. 13–14), sizes
// K·(S+N) and K·N, cross-fitting folds, the SPR/FSR combination (eq. 15), save/load.
#include "recognition/mlcw_pooler.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <random>
#include <set>

#include "common/error.hpp"
#include "common/option_table.hpp"

namespace {

using namespace icub::recognition;

constexpr int kAtoms = 4;

// A 64 × 64 image with descriptors every 8 px (8 × 8 = 64). Class c puts atom c (value in
// [0.6, 1]) on the descriptors of its top-left quadrant; every descriptor also has a random
// background atom 2 or 3.
EncodedImage synthetic_image(int label, std::mt19937& random) {
  std::uniform_real_distribution<float> strong(0.6f, 1.0f), weak(0.1f, 0.5f);
  EncodedImage e;
  e.image_width = e.image_height = 64;
  Eigen::MatrixXf dense = Eigen::MatrixXf::Zero(kAtoms, 64);
  for (int gy = 0; gy < 8; ++gy)
    for (int gx = 0; gx < 8; ++gx) {
      const int i = gy * 8 + gx;
      Keypoint k;
      k.x = 4.0f + 8.0f * gx;
      k.y = 4.0f + 8.0f * gy;
      e.keypoints.push_back(k);
      dense(2 + static_cast<int>(random() % 2), i) = weak(random);
      if (gx < 4 && gy < 4 && random() % 2 == 0) dense(label, i) = strong(random);
    }
  e.codes = dense.sparseView();
  return e;
}

struct Training {
  std::vector<EncodedImage> encoded;
  std::vector<int> labels;
  Eigen::MatrixXf sample = Eigen::MatrixXf::Zero(2, 1);
};

Training make_training(int per_class) {
  Training t;
  std::mt19937 random(11);
  for (int i = 0; i < per_class; ++i)
    for (int c = 0; c < 2; ++c) {
      t.encoded.push_back(synthetic_image(c, random));
      t.labels.push_back(c);
    }
  return t;
}

// The mid-level scores f_p(φ_s) from the dense cell descriptors: the reference for the pooler's
// sparse computation (N × cells).
Eigen::MatrixXf dense_cell_scores(const MlcwPooler& mlcw, const LinearModel& model,
                                  const EncodedImage& encoded) {
  return (model.weights.transpose() * mlcw.cell_descriptors(encoded)).colwise() + model.bias;
}

PoolingOptions mlcw_options(PoolingType type = PoolingType::mlcw) {
  PoolingOptions o;
  o.type = type;
  o.levels = {0, 1};  // S = 5
  o.mlcw_level = 1;   // 2 × 2 mid-level cells
  o.mlcw_folds = 3;
  return o;
}

TEST(MlcwPooler, ConfidenceMapsScoresToZeroOne) {
  EXPECT_FLOAT_EQ(mlcw_confidence(-3.0f), 0.0f);
  EXPECT_FLOAT_EQ(mlcw_confidence(-1.0f), 0.0f);
  EXPECT_FLOAT_EQ(mlcw_confidence(0.0f), 0.5f);
  EXPECT_FLOAT_EQ(mlcw_confidence(0.5f), 0.75f);
  EXPECT_FLOAT_EQ(mlcw_confidence(2.0f), 1.0f);
}

TEST(MlcwPooler, EveryConfidenceMapOnHandComputedScores) {
  // Three classes, two cells: scores per column.
  Eigen::MatrixXf scores(3, 2);
  scores << 0.5f, -2.0f,  //
      -0.5f, 1.5f,        //
      0.0f, 1.5f;
  Eigen::MatrixXf shifted(3, 2), positive(3, 2), argmax(3, 2);
  shifted << 0.75f, 0.0f, 0.25f, 1.0f, 0.5f, 1.0f;
  positive << 0.5f, 0.0f, 0.0f, 1.0f, 0.0f, 1.0f;
  argmax << 1, 0, 0, 1, 0, 0;  // the tie in cell 1 goes to the lower class
  EXPECT_TRUE(mlcw_confidences(scores, MlcwConfidence::shifted).isApprox(shifted));
  EXPECT_TRUE(mlcw_confidences(scores, MlcwConfidence::positive).isApprox(positive));
  EXPECT_TRUE(mlcw_confidences(scores, MlcwConfidence::argmax).isApprox(argmax));
  const Eigen::MatrixXf soft = mlcw_confidences(scores, MlcwConfidence::softmax);
  const float z0 = std::exp(0.5f) + std::exp(-0.5f) + 1.0f;
  EXPECT_NEAR(soft(0, 0), std::exp(0.5f) / z0, 1e-6);
  EXPECT_NEAR(soft(2, 0), 1.0f / z0, 1e-6);
  const float z1 = std::exp(-2.0f) + 2 * std::exp(1.5f);
  EXPECT_NEAR(soft(1, 1), std::exp(1.5f) / z1, 1e-6);
  EXPECT_NEAR(soft.col(1).sum(), 1.0f, 1e-6);
  // A huge score does not overflow the softmax.
  Eigen::MatrixXf large(2, 1);
  large << 1000.0f, 0.0f;
  EXPECT_NEAR(mlcw_confidences(large, MlcwConfidence::softmax)(0, 0), 1.0f, 1e-6);
}

TEST(MlcwPooler, TheChosenConfidenceMapWeighsTheCodes) {
  const Training t = make_training(12);
  PoolingOptions options = mlcw_options();
  options.mlcw_confidence = MlcwConfidence::argmax;
  MlcwPooler mlcw(options, true);
  mlcw.fit({t.encoded, t.labels, 2, t.sample});
  std::mt19937 random(5);
  const EncodedImage fresh = synthetic_image(0, random);
  const Eigen::MatrixXf scores = dense_cell_scores(mlcw, mlcw.mid_level_model(), fresh);
  const Eigen::MatrixXf w = mlcw.cell_weights(fresh);
  EXPECT_TRUE(w.isApprox(mlcw_confidences(scores, MlcwConfidence::argmax)));
  EXPECT_FALSE(w.isApprox(mlcw_confidences(scores, MlcwConfidence::shifted)));
  for (Eigen::Index s = 0; s < w.cols(); ++s) EXPECT_FLOAT_EQ(w.col(s).sum(), 1.0f);
}

TEST(MlcwPooler, WeightedMaxPerClassBin) {
  // Two cells side by side (grid 2 × 1), K = 3, N = 2 classes.
  EncodedImage e;
  e.image_width = e.image_height = 100;
  Eigen::MatrixXf dense(3, 3);
  dense << 1.0f, 0.2f, 0.0f,  //
      0.0f, 0.5f, 0.8f,       //
      0.4f, 0.0f, 0.6f;
  e.codes = dense.sparseView();
  for (float x : {10.0f, 30.0f, 80.0f}) {  // descriptors 0, 1 in the left cell, 2 in the right
    Keypoint k;
    k.x = x;
    k.y = 50;
    e.keypoints.push_back(k);
  }
  Eigen::MatrixXf w(2, 2);  // w(p, cell)
  w << 0.5f, 1.0f,          // class 0: left 0.5, right 1
      0.25f, 0.0f;          // class 1: left 0.25, right 0
  const Representation psi = weighted_feature_space_pool(e, {2, 1}, w);
  ASSERT_EQ(psi.size(), 3 * 2);
  // Class 0: max(0.5·u0, 0.5·u1, 1·u2) = (0.5, 0.8, 0.6).
  EXPECT_TRUE(Eigen::Vector3f(psi.head(3)).isApprox(Eigen::Vector3f(0.5f, 0.8f, 0.6f)));
  // Class 1: max(0.25·u0, 0.25·u1, 0·u2) = (0.25, 0.125, 0.1).
  EXPECT_TRUE(Eigen::Vector3f(psi.tail(3)).isApprox(Eigen::Vector3f(0.25f, 0.125f, 0.1f)));
  EXPECT_THROW(weighted_feature_space_pool(e, {3, 1}, w), icub::Error);  // 3 cells, 2 columns
}

// Near-duplicate images in groups (frames of one sequence): a group's prototype draws every
// descriptor's texture atom from its own palette of 6 of 254 atoms (K = 256: palettes of two
// groups rarely meet) and has a weak class atom on a quarter of them; its members are the
// prototype with 5% noise on the values.
struct GroupedSet {
  std::vector<EncodedImage> encoded;
  std::vector<int> labels, groups;
};

GroupedSet near_duplicate_groups(int groups_per_class, int members, std::uint32_t seed) {
  constexpr int kAtomsInAll = 256, kPalette = 6;
  std::mt19937 random(seed);
  std::uniform_real_distribution<float> value(0.3f, 1.0f), noise(0.95f, 1.05f);
  GroupedSet set;
  for (int c = 0; c < 2; ++c)
    for (int g = 0; g < groups_per_class; ++g) {
      int palette[kPalette];
      for (int& atom : palette) atom = 2 + static_cast<int>(random() % (kAtomsInAll - 2));
      Eigen::MatrixXf prototype = Eigen::MatrixXf::Zero(kAtomsInAll, 64);
      for (int i = 0; i < 64; ++i) {
        prototype(palette[random() % kPalette], i) = value(random);
        if (random() % 4 == 0) prototype(c, i) = 0.3f;
      }
      for (int m = 0; m < members; ++m) {
        EncodedImage e;
        e.image_width = e.image_height = 64;
        for (int i = 0; i < 64; ++i) {
          Keypoint k;
          k.x = 4.0f + 8.0f * static_cast<float>(i % 8);
          k.y = 4.0f + 8.0f * static_cast<float>(i / 8);
          e.keypoints.push_back(k);
        }
        e.codes = prototype.unaryExpr([&](float v) { return v * noise(random); }).sparseView();
        set.encoded.push_back(e);
        set.labels.push_back(c);
        set.groups.push_back(c * groups_per_class + g);
      }
    }
  return set;
}

TEST(MlcwPooler, CrossFittingByGroupRemovesTheLeakOfNearDuplicates) {
  const GroupedSet train = near_duplicate_groups(6, 8, 21);
  const GroupedSet test = near_duplicate_groups(6, 8, 22);  // new sequences
  const Eigen::MatrixXf sample = Eigen::MatrixXf::Zero(2, 1);
  PoolingOptions o = mlcw_options();
  MlcwPooler by_image(o, true), by_group(o, true);
  by_image.fit({train.encoded, train.labels, 2, sample});
  by_group.fit({train.encoded, train.labels, 2, sample, train.groups});
  const MidLevelAgreement leaky = by_image.agreement(train.encoded, train.labels);
  const MidLevelAgreement fair = by_group.agreement(train.encoded, train.labels);
  const MidLevelAgreement tested = by_group.agreement(test.encoded, test.labels);
  const MidLevelAgreement tested_leaky = by_image.agreement(test.encoded, test.labels);
  EXPECT_EQ(fair.images, train.encoded.size());
  EXPECT_EQ(fair.cells, 4 * train.encoded.size());  // 2 × 2 cells, none empty
  // Image folds: a training frame's neighbours trained its weights, so they are far more sure of
  // its class than of a new sequence's. Group folds: training and test look alike.
  EXPECT_GT(leaky.own - tested_leaky.own, 0.1) << leaky.own << " vs " << tested_leaky.own;
  EXPECT_LT(std::abs(fair.own - tested.own), 0.5 * (leaky.own - tested_leaky.own))
      << fair.own << " vs " << tested.own;
  EXPECT_LT(std::abs(fair.own_on_top - tested.own_on_top), 0.1);
  // Every image of a group is in one fold.
  std::map<int, std::set<int>> folds_of_group;
  for (std::size_t i = 0; i < train.groups.size(); ++i)
    folds_of_group[train.groups[i]].insert(by_group.training_folds()[i]);
  for (const auto& [group, folds] : folds_of_group) EXPECT_EQ(folds.size(), 1u);
  EXPECT_THROW(by_group.agreement(train.encoded, {0}), icub::Error);
}

TEST(MlcwPooler, SizesAreKTimesCellsPlusClassesAndKTimesClasses) {
  const Training t = make_training(9);
  MlcwPooler mlcw(mlcw_options(), true);
  EXPECT_THROW(mlcw.output_dimension(kAtoms), icub::Error);  // N unknown before fit
  mlcw.fit({t.encoded, t.labels, 2, t.sample});
  EXPECT_EQ(mlcw.output_dimension(1024), 1024 * (5 + 2));
  EXPECT_EQ(mlcw.pool(t.encoded[0]).size(), kAtoms * (5 + 2));
  MlcwPooler fsr(mlcw_options(PoolingType::mlcw_fsr), false);
  fsr.fit({t.encoded, t.labels, 2, t.sample});
  EXPECT_EQ(fsr.output_dimension(1024), 1024 * 2);
  EXPECT_EQ(fsr.pool(t.encoded[0]).size(), kAtoms * 2);
  EXPECT_EQ(fsr.name(), "mlcw-fsr");
  // Paper defaults: K = 1024, S = 21, N = 7 (iCubWorld 1.0) → 1024 · 28 = 28 672.
  PoolingOptions defaults;
  EXPECT_EQ(defaults.mlcw_level, 4);
}

TEST(MlcwPooler, MidLevelClassifiersWeightTheClassThatSeesTheCell) {
  const Training t = make_training(12);
  MlcwPooler mlcw(mlcw_options(), true);
  mlcw.fit({t.encoded, t.labels, 2, t.sample});
  std::mt19937 random(99);
  const EncodedImage test0 = synthetic_image(0, random), test1 = synthetic_image(1, random);
  const Eigen::MatrixXf w0 = mlcw.cell_weights(test0), w1 = mlcw.cell_weights(test1);
  ASSERT_EQ(w0.rows(), 2);
  ASSERT_EQ(w0.cols(), 4);
  EXPECT_GT(w0(0, 0), w0(1, 0) + 0.3f);  // top-left cell of a class-0 image: class 0 confident
  EXPECT_GT(w1(1, 0), w1(0, 0) + 0.3f);
  EXPECT_TRUE((w0.array() >= 0).all() && (w0.array() <= 1).all());
  // Ψ of a class-0 image: bin 0 keeps atom 0 strong, bin 1 damps it.
  const Representation psi = mlcw.feature_space_block(test0);
  EXPECT_GT(psi[0], psi[kAtoms + 0] + 0.2f);
}

TEST(MlcwPooler, CrossFittingUsesTheModelThatDidNotSeeTheImage) {
  const Training t = make_training(12);
  MlcwPooler mlcw(mlcw_options(), true);
  mlcw.fit({t.encoded, t.labels, 2, t.sample});
  const std::vector<int>& folds = mlcw.training_folds();
  ASSERT_EQ(folds.size(), t.encoded.size());
  for (int f = 0; f < 3; ++f) EXPECT_EQ(std::count(folds.begin(), folds.end(), f), 8);
  for (std::size_t i = 0; i < t.encoded.size(); ++i) {
    const int f = mlcw.training_fold_of(t.encoded[i]);
    ASSERT_EQ(f, folds[i]);
    const Eigen::MatrixXf expected =
        dense_cell_scores(mlcw, mlcw.fold_model(f), t.encoded[i]).unaryExpr([](float s) {
          return mlcw_confidence(s);
        });
    EXPECT_TRUE(mlcw.cell_weights(t.encoded[i]).isApprox(expected));
  }
  // The fold models differ from the all-data model; a new image uses the all-data model.
  EXPECT_FALSE(mlcw.fold_model(0).weights.isApprox(mlcw.mid_level_model().weights));
  std::mt19937 random(5);
  const EncodedImage fresh = synthetic_image(1, random);
  EXPECT_EQ(mlcw.training_fold_of(fresh), -1);
  const Eigen::MatrixXf expected =
      dense_cell_scores(mlcw, mlcw.mid_level_model(), fresh).unaryExpr([](float s) {
        return mlcw_confidence(s);
      });
  EXPECT_TRUE(mlcw.cell_weights(fresh).isApprox(expected));
}

TEST(MlcwPooler, ConcatenationWeighsTheUnitBlocksEqually) {
  const Training t = make_training(9);
  MlcwPooler mlcw(mlcw_options(), true);
  mlcw.fit({t.encoded, t.labels, 2, t.sample});
  EXPECT_DOUBLE_EQ(mlcw.spatial_weight(), 0.5);
  const Representation z = mlcw.pool(t.encoded[3]);
  const int spatial = kAtoms * 5;
  EXPECT_NEAR(z.head(spatial).squaredNorm(), 0.5f, 1e-5f);
  EXPECT_NEAR(z.tail(kAtoms * 2).squaredNorm(), 0.5f, 1e-5f);
  // Φ is plain max pooling over the levels.
  PoolingOptions max_options = mlcw_options(PoolingType::max);
  Representation phi = make_pooler(max_options)->pool(t.encoded[3]);
  phi.normalize();
  EXPECT_TRUE(Representation(z.head(spatial) / std::sqrt(0.5f)).isApprox(phi));
}

TEST(MlcwPooler, MklPicksASpatialWeightFromTheGrid) {
  const Training t = make_training(9);
  PoolingOptions options = mlcw_options();
  options.combine = PoolingCombine::mkl;
  MlcwPooler mlcw(options, true);
  mlcw.fit({t.encoded, t.labels, 2, t.sample});
  ASSERT_EQ(mlcw.mkl_validation().size(), 5u);
  std::set<double> grid;
  double best = 0;
  for (const auto& [d, accuracy] : mlcw.mkl_validation()) {
    grid.insert(d);
    best = std::max(best, accuracy);
    EXPECT_GE(accuracy, 0.0);
    EXPECT_LE(accuracy, 1.0);
  }
  EXPECT_TRUE(grid.count(mlcw.spatial_weight()));
  for (const auto& [d, accuracy] : mlcw.mkl_validation())
    if (d == mlcw.spatial_weight()) {
      EXPECT_DOUBLE_EQ(accuracy, best);
    }
  const double d = mlcw.spatial_weight();
  const Representation z = mlcw.pool(t.encoded[0]);
  EXPECT_NEAR(z.head(kAtoms * 5).squaredNorm(), d, 1e-5);
  EXPECT_NEAR(z.tail(kAtoms * 2).squaredNorm(), 1 - d, 1e-5);
}

TEST(MlcwPooler, BadOptionsAreNamed) {
  const auto field_of = [](PoolingOptions o) {
    try {
      o.check();
    } catch (const icub::Error& e) {
      return e.field().value_or("");
    }
    return std::string("no error");
  };
  PoolingOptions o = mlcw_options();
  try {
    PoolingOptions::table().set(o, "pooling.combine", "sum");
    ADD_FAILURE() << "expected an error";
  } catch (const icub::Error& e) {
    EXPECT_EQ(e.field().value_or(""), "pooling.combine");
    EXPECT_EQ(e.message(), "unknown combine 'sum' (expected concat or mkl)");
  }
  o = mlcw_options();
  o.mlcw_folds = 1;
  EXPECT_EQ(field_of(o), "pooling.mlcw_folds");
  o = mlcw_options();
  o.mlcw_level = 9;
  EXPECT_EQ(field_of(o), "pooling.mlcw_level");
  EXPECT_EQ(make_pooler(mlcw_options())->name(), "mlcw");
  EXPECT_EQ(make_pooler(mlcw_options(PoolingType::mlcw_fsr))->name(), "mlcw-fsr");
}

TEST(MlcwPooler, SaveLoadPoolsAlike) {
  const Training t = make_training(9);
  PoolingOptions options = mlcw_options();
  MlcwPooler mlcw(options, true);
  mlcw.fit({t.encoded, t.labels, 2, t.sample});
  const std::string path =
      (std::filesystem::temp_directory_path() / "icub_mlcw_roundtrip.icubrec").string();
  ArchiveWriter out("pooler-test", 1);
  mlcw.save(out, "pooler");
  out.write(path);
  MlcwPooler again(options, true);
  again.load(ArchiveReader::read(path, "pooler-test", 1), "pooler");
  MlcwPooler wrong(mlcw_options(PoolingType::mlcw_fsr), false);
  EXPECT_THROW(wrong.load(ArchiveReader::read(path, "pooler-test", 1), "pooler"), icub::Error);
  std::filesystem::remove(path);
  std::mt19937 random(8);
  const EncodedImage fresh = synthetic_image(0, random);
  EXPECT_TRUE(again.pool(t.encoded[4]).isApprox(mlcw.pool(t.encoded[4])));  // fold model
  EXPECT_TRUE(again.pool(fresh).isApprox(mlcw.pool(fresh)));                // all-data model
  EXPECT_EQ(again.output_dimension(kAtoms), mlcw.output_dimension(kAtoms));
}

TEST(MlcwPooler, AHeaderWithFractionsOrBadFingerprintsIsOurError) {
  // Once std::stoull's exceptions ("x"), a silently read "-5", or an undefined cast (1e300).
  const Training t = make_training(9);
  const PoolingOptions options = mlcw_options();
  MlcwPooler mlcw(options, true);
  mlcw.fit({t.encoded, t.labels, 2, t.sample});
  const std::string path =
      (std::filesystem::temp_directory_path() / "icub_mlcw_hostile.icubrec").string();
  ArchiveWriter good("pooler-test", 1);
  mlcw.save(good, "pooler");
  good.write(path);
  const ArchiveReader saved = ArchiveReader::read(path, "pooler-test", 1);
  const auto refused = [&](const std::function<void(nlohmann::json&)>& edit) {
    ArchiveWriter out("pooler-test", 1);
    out.header() = saved.header();
    edit(out.header()["pooler"]);
    for (const std::string& name : saved.names()) out.add(name, saved.matrix(name));
    out.write(path);
    try {
      MlcwPooler(options, true).load(ArchiveReader::read(path, "pooler-test", 1), "pooler");
      ADD_FAILURE() << "no error for " << out.header()["pooler"].dump().substr(0, 200);
    } catch (const icub::Error& e) {
      EXPECT_EQ(e.file().value_or(""), path);
      EXPECT_NE(e.message().find("bad MLCW pooler header"), std::string::npos) << e.what();
    }
  };
  ASSERT_FALSE(saved.header()["pooler"]["fingerprints"].empty());
  refused([](nlohmann::json& h) { h["fingerprints"][0][0] = "x"; });
  refused([](nlohmann::json& h) { h["fingerprints"][0][0] = "-5"; });
  refused([](nlohmann::json& h) { h["fingerprints"][0][1] = 1e300; });
  refused([](nlohmann::json& h) { h["n_classes"] = 2.5; });
  refused([](nlohmann::json& h) { h["folds"] = "three"; });
  std::filesystem::remove(path);
}

}  // namespace
