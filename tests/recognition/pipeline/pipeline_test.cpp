// The whole pipeline on small synthetic images: options check, fit/predict, thread-count
// independence, save → load → same predictions, refused model files, learning on the fly.
#include "recognition/pipeline.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <random>

#include "common/error.hpp"
#include "recognition/archive.hpp"
#include "recognition/mlcw_pooler.hpp"

namespace {

using namespace icub::recognition;

// Class 0: horizontal stripes, 1: vertical stripes, 2: checkerboard, 3: diagonal stripes; random
// phase, period and noise per image (seeded).
cv::Mat pattern_image(int kind, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_int_distribution<int> period(6, 10), phase(0, 9);
  std::normal_distribution<float> noise(0.0f, 20.0f);
  const int p = period(random), offset = phase(random);
  cv::Mat image(64, 64, CV_8UC3);
  for (int y = 0; y < image.rows; ++y)
    for (int x = 0; x < image.cols; ++x) {
      bool on = false;
      switch (kind) {
        case 0:
          on = ((y + offset) / p) % 2 == 0;
          break;
        case 1:
          on = ((x + offset) / p) % 2 == 0;
          break;
        case 2:
          on = (((x + offset) / p) + ((y + offset) / p)) % 2 == 0;
          break;
        default:
          on = ((x + y + offset) / p) % 2 == 0;
          break;
      }
      const int value = std::clamp(static_cast<int>((on ? 200 : 50) + noise(random)), 0, 255);
      image.at<cv::Vec3b>(y, x) = cv::Vec3b(value, value, value);
    }
  return image;
}

struct Set {
  std::vector<cv::Mat> images;
  std::vector<int> labels;
};

Set make_set(const std::vector<int>& kinds, int per_class, unsigned seed) {
  Set set;
  for (std::size_t c = 0; c < kinds.size(); ++c)
    for (int i = 0; i < per_class; ++i) {
      set.images.push_back(pattern_image(kinds[c], seed + 1000 * static_cast<unsigned>(c) + i));
      set.labels.push_back(static_cast<int>(c));
    }
  return set;
}

PipelineOptions small_options() {
  PipelineOptions options;
  options.dictionary.size = 32;
  options.dictionary.max_samples = 20'000;
  options.dictionary.max_iterations = 20;
  options.sift.step = 8;
  options.coder.type = CoderType::bce;
  options.threads = 2;
  return options;
}

double accuracy(const Pipeline& pipeline, const Set& test) {
  int correct = 0;
  for (std::size_t i = 0; i < test.images.size(); ++i)
    correct += pipeline.predict(test.images[i]).label == test.labels[i] ? 1 : 0;
  return static_cast<double>(correct) / test.images.size();
}

std::string temp_path(const std::string& name) {
  return ::testing::TempDir() + name + "-" + std::to_string(::getpid());
}

class PipelineTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    train_ = new Set(make_set({0, 1, 2}, 8, 1));
    test_ = new Set(make_set({0, 1, 2}, 6, 500));
    trained_ = new Pipeline(small_options());
    trained_->fit(train_->images, train_->labels, {"horizontal", "vertical", "checker"});
  }
  static void TearDownTestSuite() {
    delete trained_;
    delete train_;
    delete test_;
  }
  static Set* train_;
  static Set* test_;
  static Pipeline* trained_;
};
Set* PipelineTest::train_ = nullptr;
Set* PipelineTest::test_ = nullptr;
Pipeline* PipelineTest::trained_ = nullptr;

TEST(PipelineOptions, CheckNamesTheStageAndField) {
  const auto expect_field = [](PipelineOptions options, const std::string& field) {
    try {
      options.check();
      FAIL() << "expected an error for " << field;
    } catch (const icub::Error& e) {
      EXPECT_EQ(e.field().value_or(""), field) << e.what();
      EXPECT_EQ(e.kind(), icub::Error::Kind::bad_usage);
    }
  };
  PipelineOptions o;
  o.coder.neighbours = 0;
  expect_field(o, "coder.neighbours");
  o = {};
  o.sift.step = 0;
  expect_field(o, "sift.step");
  o = {};
  o.normalization.power = 2;
  expect_field(o, "normalization.power");
  o = {};
  o.classifier.c = 0;
  expect_field(o, "classifier.c");
  o = {};
  o.pooling.levels = {};
  expect_field(o, "pooling.levels");
  EXPECT_NO_THROW(PipelineOptions{}.check());
}

TEST(PipelineOptions, JsonRoundTrip) {
  PipelineOptions o = small_options();
  o.pooling.grids = {{1, 1}, {3, 1}};
  o.classifier.weighted = true;
  o.coder.type = CoderType::llc;
  const PipelineOptions back = pipeline_options_from_json(to_json(o));
  EXPECT_EQ(to_json(back), to_json(o));
  auto broken = to_json(o);
  broken["coder"].erase("neighbours");
  try {
    pipeline_options_from_json(broken);
    FAIL() << "expected an error";
  } catch (const icub::Error& e) {
    EXPECT_EQ(e.field().value_or(""), "coder.neighbours");
  }
}

TEST_F(PipelineTest, LearnsTheSyntheticPatterns) {
  EXPECT_GE(accuracy(*trained_, *test_), 0.9);
  const Prediction p = trained_->predict(test_->images[0]);
  EXPECT_EQ(p.scores.size(), 3);
  EXPECT_EQ(p.name, trained_->class_names()[p.label]);
  EXPECT_GT(p.times.features_ms, 0.0);
  EXPECT_EQ(trained_->representation_dimension(), 32 * 21);
  EXPECT_EQ(trained_->represent(test_->images[0]).size(), 32 * 21);
}

TEST_F(PipelineTest, DictionaryIsLearnDictionaryOfTheTrainingImages) {
  const PipelineOptions options = small_options();  // two threads; learn_dictionary: one
  const Dictionary learned =
      learn_dictionary(train_->images, DenseSift(options.sift), options.dictionary);
  EXPECT_EQ(learned.atoms, trained_->dictionary().atoms);
}

TEST_F(PipelineTest, ResultsDoNotDependOnTheThreadCount) {
  PipelineOptions one = small_options();
  one.threads = 1;
  Pipeline single(one);
  single.fit(train_->images, train_->labels, {"horizontal", "vertical", "checker"});
  EXPECT_EQ(single.dictionary().atoms, trained_->dictionary().atoms);
  EXPECT_EQ(single.predict(test_->images[3]).scores, trained_->predict(test_->images[3]).scores);
}

TEST_F(PipelineTest, SaveLoadGivesTheSamePredictions) {
  const std::string path = temp_path("pipeline.icubrec");
  trained_->save(path);
  const Pipeline loaded = Pipeline::load(path);
  EXPECT_EQ(loaded.class_names(), trained_->class_names());
  for (const auto& image : test_->images)
    EXPECT_EQ(loaded.predict(image).scores, trained_->predict(image).scores);
  std::remove(path.c_str());
}

TEST_F(PipelineTest, CorruptOrWrongVersionModelFilesAreRefusedNamingTheFile) {
  const std::string path = temp_path("pipeline-bad.icubrec");
  trained_->save(path);
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  const auto expect_refused = [&](const std::string& content, const std::string& words) {
    std::ofstream(path, std::ios::binary | std::ios::trunc) << content;
    try {
      Pipeline::load(path);
      FAIL() << "expected an error: " << words;
    } catch (const icub::Error& e) {
      EXPECT_EQ(e.file().value_or(""), path);
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  std::string corrupt = bytes;
  corrupt[corrupt.size() - 100] ^= 0x01;
  expect_refused(corrupt, "corrupt");
  expect_refused(bytes.substr(0, bytes.size() / 2), "corrupt");
  // The version is the u32 after the magic (8 bytes) and the kind ("pipeline", u32 length + 8).
  std::string future = bytes;
  future[8 + 4 + 8] = static_cast<char>(kPipelineFormatVersion + 1);
  expect_refused(future, "version");
  std::remove(path.c_str());
}

// A model whose checksums are right but whose contents cannot serve the pipeline: atoms that are
// not SIFT-sized (they would be read past the descriptors' end), non-finite numbers.
TEST_F(PipelineTest, ModelsWithWrongSizedAtomsOrNonFiniteNumbersAreRefused) {
  const std::string path = temp_path("pipeline-hostile.icubrec");
  trained_->save(path);
  const ArchiveReader good = ArchiveReader::read(path, "pipeline", kPipelineFormatVersion);
  const auto rewritten = [&](const std::string& blob, const Eigen::MatrixXf& replacement) {
    ArchiveWriter writer("pipeline", kPipelineFormatVersion);
    writer.header() = good.header();
    for (const std::string& name : good.names())
      writer.add(name, name == blob ? replacement : good.matrix(name));
    writer.write(path);
  };
  const auto expect_refused = [&](const std::string& words) {
    try {
      Pipeline::load(path);
      ADD_FAILURE() << "expected an error: " << words;
    } catch (const icub::Error& e) {
      EXPECT_EQ(e.file().value_or(""), path);
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  const Eigen::MatrixXf& atoms = good.matrix("dictionary");
  rewritten("dictionary", Eigen::MatrixXf::Ones(256, atoms.cols()));
  expect_refused("the dictionary's atoms have 256 entries; SIFT descriptors have 128");
  Eigen::MatrixXf poisoned = atoms;
  poisoned(3, 2) = std::numeric_limits<float>::quiet_NaN();
  rewritten("dictionary", poisoned);
  expect_refused("non-finite");
  Eigen::MatrixXf weights = good.matrix("classifier.weights");
  weights(0, 0) = std::numeric_limits<float>::infinity();
  rewritten("classifier.weights", weights);
  expect_refused("the classifier holds non-finite weights");
  std::remove(path.c_str());
}

TEST_F(PipelineTest, LearningOnTheFlyKeepsTheOldRepresentations) {
  const std::string path = temp_path("pipeline-fly.icubrec");
  trained_->save(path);
  Pipeline pipeline = Pipeline::load(path);
  std::remove(path.c_str());
  const Eigen::MatrixXf before = pipeline.classifier().examples();

  const Set diagonal = make_set({3}, 8, 900);
  const int label = pipeline.add_class("diagonal", diagonal.images);
  EXPECT_EQ(label, 3);
  ASSERT_EQ(pipeline.classifier().examples().cols(), before.cols() + 8);
  EXPECT_EQ(pipeline.classifier().examples().leftCols(before.cols()), before);
  const Set diagonal_test = make_set({3}, 6, 950);
  EXPECT_GE(accuracy(pipeline, Set{diagonal_test.images, std::vector<int>(6, 3)}), 0.8);

  pipeline.add_examples({pattern_image(0, 77)}, {0});
  EXPECT_EQ(pipeline.classifier().examples().cols(), before.cols() + 9);

  pipeline.forget_class("vertical");
  EXPECT_EQ(pipeline.class_names(),
            (std::vector<std::string>{"horizontal", "checker", "diagonal"}));
  EXPECT_EQ(pipeline.classifier().n_classes(), 3);
  EXPECT_EQ(pipeline.classifier().examples().cols(), before.cols() + 9 - 8);
  EXPECT_THROW(pipeline.forget_class("vertical"), icub::Error);
  EXPECT_THROW(pipeline.add_class("diagonal", diagonal.images), icub::Error);
}

TEST(Pipeline, RlsClassifierAndFlipAugmentationWork) {
  PipelineOptions options = small_options();
  options.classifier.type = ClassifierType::rls;
  options.augment_flip = true;
  const Set train = make_set({0, 1}, 6, 3), test = make_set({0, 1}, 6, 600);
  Pipeline pipeline(options);
  pipeline.fit(train.images, train.labels, {"horizontal", "vertical"});
  EXPECT_EQ(pipeline.classifier().examples().cols(), 24);  // 12 images + 12 flipped copies
  EXPECT_GE(accuracy(pipeline, test), 0.9);
}

TEST(Pipeline, MlcwCrossFittingKeepsGroupsAndFlippedCopiesInOneFold) {
  PipelineOptions options = small_options();
  options.pooling.type = PoolingType::mlcw;
  options.pooling.mlcw_level = 2;
  options.augment_flip = true;
  const Set train = make_set({0, 1}, 9, 3);
  // Three "sequences" of three images per class.
  std::vector<int> groups;
  for (std::size_t i = 0; i < train.images.size(); ++i) groups.push_back(static_cast<int>(i / 3));
  Pipeline pipeline(options);
  pipeline.fit(train.images, train.labels, {"horizontal", "vertical"}, {}, groups);
  const auto& mlcw = dynamic_cast<const MlcwPooler&>(pipeline.pooler());
  const std::vector<int>& fold = mlcw.training_folds();
  const std::size_t n = train.images.size();
  ASSERT_EQ(fold.size(), 2 * n);
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_EQ(fold[i], fold[n + i]) << "image " << i << " and its flip";
    EXPECT_EQ(fold[i], fold[3 * (i / 3)]) << "image " << i << " and its group";
  }
  EXPECT_THROW(pipeline.fit(train.images, train.labels, {"horizontal", "vertical"}, {}, {0, 1}),
               icub::Error);
}

TEST(Pipeline, PredictBeforeFitIsAnError) {
  const Pipeline pipeline(small_options());
  EXPECT_THROW(pipeline.predict(pattern_image(0, 1)), icub::Error);
}

}  // namespace
