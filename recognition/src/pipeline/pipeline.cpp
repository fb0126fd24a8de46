#include "recognition/pipeline.hpp"

#include <algorithm>
#include <chrono>
#include <numeric>
#include <opencv2/core.hpp>

#include "common/error.hpp"
#include "common/json_errors.hpp"
#include "common/parallel_for.hpp"
#include "recognition/dense_sift.hpp"

namespace icub::recognition {
namespace {

using Clock = std::chrono::steady_clock;

double elapsed_ms(Clock::time_point since) {
  return std::chrono::duration<double, std::milli>(Clock::now() - since).count();
}

void report(const Progress& progress, const std::string& what, std::size_t done,
            std::size_t total) {
  if (progress) progress(what, done, total);
}

}  // namespace

StageTimes& StageTimes::operator+=(const StageTimes& other) {
  features_ms += other.features_ms;
  coding_ms += other.coding_ms;
  pooling_ms += other.pooling_ms;
  classify_ms += other.classify_ms;
  return *this;
}

StageTimes StageTimes::operator/(double n) const {
  return {features_ms / n, coding_ms / n, pooling_ms / n, classify_ms / n};
}

Pipeline::Pipeline(PipelineOptions options) : options_(std::move(options)) {
  options_.check();
  sift_ = std::make_unique<DenseSift>(options_.sift);
  pooler_ = make_pooler(options_.pooling);
}

std::vector<cv::Mat> Pipeline::with_flips(const std::vector<cv::Mat>& images) const {
  std::vector<cv::Mat> all = images;
  if (!options_.augment_flip) return all;
  for (const auto& image : images) {
    cv::Mat flipped;
    cv::flip(image, flipped, 1);
    all.push_back(flipped);
  }
  return all;
}

void Pipeline::fit(const std::vector<cv::Mat>& input_images, const std::vector<int>& input_labels,
                   std::vector<std::string> class_names, const Progress& progress,
                   const std::vector<int>& input_groups) {
  if (input_images.size() != input_labels.size())
    throw Error("one label per image is needed").field("labels");
  if (input_images.empty()) throw Error("no training images").field("images");
  const int n_classes = static_cast<int>(class_names.size());
  for (int label : input_labels)
    if (label < 0 || label >= n_classes)
      throw Error("label " + std::to_string(label) + " has no class name").field("labels");
  if (!input_groups.empty() && input_groups.size() != input_images.size())
    throw Error("one group per image is needed").field("groups");
  const std::vector<cv::Mat> images = with_flips(input_images);
  std::vector<int> labels = input_labels;
  // Units are cut before the flips are appended, so an image and its flip share one.
  std::vector<int> units = fold_units(input_labels, input_groups, options_.pooling.mlcw_folds);
  if (options_.augment_flip) {
    labels.insert(labels.end(), input_labels.begin(), input_labels.end());
    const std::vector<int> originals = units;
    units.insert(units.end(), originals.begin(), originals.end());
  }
  const std::size_t n = images.size();

  // 1. Dictionary on a sample of the training descriptors, spread evenly over the images.
  DescriptorSampling sampling{.threads = options_.threads};
  sampling.on_image_described = [&](std::size_t finished, std::size_t total) {
    if (finished % 50 == 0 || finished == total)
      report(progress, "describing train images for the dictionary", finished, total);
  };
  Eigen::MatrixXf descriptor_sample =
      sample_descriptors(images, *sift_, options_.dictionary, sampling);
  report(
      progress,
      "learning the dictionary from " + std::to_string(descriptor_sample.cols()) + " descriptors",
      0, 1);
  dictionary_ =
      std::make_shared<const Dictionary>(learn_dictionary(descriptor_sample, options_.dictionary));
  coder_ = make_coder(options_.coder, dictionary_);
  pooler_ = make_pooler(options_.pooling);
  class_names_ = std::move(class_names);

  // 2. A trainable pooler is fitted on the training encodings first.
  if (pooler_->needs_fit()) {
    std::vector<EncodedImage> encoded(n);
    std::atomic<std::size_t> done{0};
    parallel_for(n, options_.threads, [&](std::size_t i) {
      const Descriptors d = sift_->compute(images[i]);
      encoded[i] = {coder_->encode(d.values), d.keypoints, d.image_width, d.image_height};
      const std::size_t finished = ++done;
      if (finished % 50 == 0 || finished == n)
        report(progress, "encoding train images for the pooler", finished, n);
    });
    pooler_->fit({encoded, labels, n_classes, descriptor_sample, units});
  }
  descriptor_sample.resize(0, 0);

  // 3. Represent every training image, then train the classifier.
  const Eigen::MatrixXf X =
      represent_all(images, "encoding train images", progress, &training_times_);
  report(progress, "training the classifier", 0, 1);
  const auto start = Clock::now();
  classifier_ = make_classifier(options_.classifier);
  classifier_->fit(X, labels, n_classes);
  training_times_.classify_ms = elapsed_ms(start) / static_cast<double>(n);
}

Eigen::MatrixXf Pipeline::represent_all(const std::vector<cv::Mat>& images, const std::string& what,
                                        const Progress& progress, StageTimes* mean_times) const {
  const std::size_t n = images.size();
  Eigen::MatrixXf X(representation_dimension(), static_cast<Eigen::Index>(n));
  std::vector<StageTimes> times(n);
  std::atomic<std::size_t> done{0};
  parallel_for(n, options_.threads, [&](std::size_t i) {
    X.col(static_cast<Eigen::Index>(i)) = represent(images[i], &times[i]);
    const std::size_t finished = ++done;
    if (finished % 50 == 0 || finished == n) report(progress, what, finished, n);
  });
  if (mean_times != nullptr) {
    StageTimes sum;
    for (const auto& t : times) sum += t;
    *mean_times = sum / static_cast<double>(std::max<std::size_t>(n, 1));
  }
  return X;
}

EncodedImage Pipeline::encode(const cv::Mat& image) const {
  if (!coder_)
    throw Error("the pipeline has no dictionary yet: call fit or load").field("pipeline");
  const Descriptors descriptors = sift_->compute(image);
  return {coder_->encode(descriptors.values), descriptors.keypoints, descriptors.image_width,
          descriptors.image_height};
}

Representation Pipeline::represent(const cv::Mat& image, StageTimes* times) const {
  if (!coder_)
    throw Error("the pipeline has no dictionary yet: call fit or load").field("pipeline");
  auto start = Clock::now();
  const Descriptors descriptors = sift_->compute(image);
  const double features = elapsed_ms(start);
  start = Clock::now();
  const EncodedImage encoded{coder_->encode(descriptors.values), descriptors.keypoints,
                             descriptors.image_width, descriptors.image_height};
  const double coding = elapsed_ms(start);
  start = Clock::now();
  Representation z = pooler_->pool(encoded, descriptors);
  normalize(z, options_.normalization);
  if (times != nullptr) *times = {features, coding, elapsed_ms(start), 0};
  return z;
}

Prediction Pipeline::predict(const cv::Mat& image) const {
  require_trained();
  Prediction prediction;
  const Representation z = represent(image, &prediction.times);
  const auto start = Clock::now();
  prediction.scores = classifier_->scores(z);
  Eigen::Index best = 0;
  prediction.scores.maxCoeff(&best);
  prediction.times.classify_ms = elapsed_ms(start);
  prediction.label = static_cast<int>(best);
  prediction.name = class_names_[best];
  return prediction;
}

std::vector<Prediction> Pipeline::predict_all(const std::vector<cv::Mat>& images,
                                              const Progress& progress) const {
  require_trained();
  std::vector<Prediction> predictions(images.size());
  std::atomic<std::size_t> done{0};
  parallel_for(images.size(), options_.threads, [&](std::size_t i) {
    predictions[i] = predict(images[i]);
    const std::size_t finished = ++done;
    if (finished % 50 == 0 || finished == images.size())
      report(progress, "classifying test images", finished, images.size());
  });
  return predictions;
}

void Pipeline::add_examples(const std::vector<cv::Mat>& images, const std::vector<int>& labels) {
  require_trained();
  if (images.size() != labels.size()) throw Error("one label per image is needed").field("labels");
  for (int label : labels)
    if (label < 0 || label >= static_cast<int>(class_names_.size()))
      throw Error("label " + std::to_string(label) + " is not a known class").field("labels");
  std::vector<int> all_labels = labels;
  if (options_.augment_flip) all_labels.insert(all_labels.end(), labels.begin(), labels.end());
  const Eigen::MatrixXf X = represent_all(with_flips(images), "encoding new examples", {}, nullptr);
  classifier_->add_examples(X, all_labels, static_cast<int>(class_names_.size()));
}

int Pipeline::add_class(const std::string& name, const std::vector<cv::Mat>& images) {
  require_trained();
  if (std::find(class_names_.begin(), class_names_.end(), name) != class_names_.end())
    throw Error("class '" + name + "' exists already").field("class");
  if (images.empty()) throw Error("a new class needs at least one image").field("images");
  const int label = static_cast<int>(class_names_.size());
  const std::vector<cv::Mat> all = with_flips(images);
  const Eigen::MatrixXf X = represent_all(all, "encoding the new class", {}, nullptr);
  classifier_->add_examples(X, std::vector<int>(all.size(), label), label + 1);
  class_names_.push_back(name);
  return label;
}

void Pipeline::forget_class(const std::string& name) {
  require_trained();
  const auto found = std::find(class_names_.begin(), class_names_.end(), name);
  if (found == class_names_.end()) throw Error("no class '" + name + "'").field("class");
  if (class_names_.size() == 1) throw Error("cannot forget the only class").field("class");
  classifier_->forget_class(static_cast<int>(found - class_names_.begin()));
  class_names_.erase(found);
}

void Pipeline::require_trained() const {
  if (!classifier_) throw Error("the pipeline is not trained: call fit or load").field("pipeline");
}

const Dictionary& Pipeline::dictionary() const {
  if (!dictionary_) throw Error("the pipeline has no dictionary yet").field("pipeline");
  return *dictionary_;
}

const Classifier& Pipeline::classifier() const {
  require_trained();
  return *classifier_;
}

int Pipeline::representation_dimension() const {
  return pooler_->output_dimension(dictionary().size());
}

void Pipeline::save(const std::string& path) const {
  require_trained();
  ArchiveWriter archive("pipeline", kPipelineFormatVersion);
  archive.header()["options"] = to_json(options_);
  archive.header()["class_names"] = class_names_;
  archive.header()["representation_dimension"] = representation_dimension();
  archive.add("dictionary", dictionary_->atoms);
  pooler_->save(archive, "pooler");
  classifier_->save(archive, "classifier");
  archive.write(path);
}

Pipeline Pipeline::load(const std::string& path) {
  const ArchiveReader archive = ArchiveReader::read(path, "pipeline", kPipelineFormatVersion);
  PipelineOptions options;
  std::vector<std::string> names;
  try {
    options = pipeline_options_from_json(archive.header().at("options"));
    names = archive.header().at("class_names").get<std::vector<std::string>>();
  } catch (const nlohmann::json::exception& e) {
    throw Error("bad model header: " + describe_json_error(e)).file(path);
  } catch (Error& e) {
    throw e.file(path);
  }
  Pipeline pipeline(options);
  pipeline.class_names_ = std::move(names);
  pipeline.dictionary_ =
      std::make_shared<const Dictionary>(Dictionary{archive.matrix("dictionary")});
  if (pipeline.dictionary_->size() != options.dictionary.size)
    throw Error("dictionary size disagrees with the options").file(path);
  if (pipeline.dictionary_->dimension() != kSiftDescriptorSize)
    throw Error("the dictionary's atoms have " + std::to_string(pipeline.dictionary_->dimension()) +
                " entries; SIFT descriptors have " + std::to_string(kSiftDescriptorSize))
        .file(path)
        .field("dictionary");
  if (!pipeline.dictionary_->atoms.allFinite())
    throw Error("the dictionary holds non-finite numbers").file(path).field("dictionary");
  pipeline.coder_ = make_coder(options.coder, pipeline.dictionary_);
  pipeline.pooler_->load(archive, "pooler");
  pipeline.classifier_ = make_classifier(options.classifier);
  pipeline.classifier_->load(archive, "classifier");
  if (pipeline.classifier_->n_classes() != static_cast<int>(pipeline.class_names_.size()) ||
      pipeline.classifier_->model().dimension() != pipeline.representation_dimension())
    throw Error("classifier disagrees with the class names or the representation size").file(path);
  const LinearModel& model = pipeline.classifier_->model();
  if (!model.weights.allFinite() || !model.bias.allFinite())
    throw Error("the classifier holds non-finite weights").file(path).field("classifier");
  return pipeline;
}

}  // namespace icub::recognition
