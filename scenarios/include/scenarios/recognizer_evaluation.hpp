// An offline image dataset through any Recognizer (recognizer.hpp) — how `evaluate` and
// `compare` test an external recognizer on the same folders as the built-in pipeline.
//
// Every class of the training set is taught in the folder's class order, one teach per class
// with all its images; then every test image is classified. The predictions come in the folder's
// class order (scores reordered; a class the recognizer gives no score gets the lowest one), so
// recognition::evaluate() scores them exactly as it scores the pipeline's.
#pragma once

#include <string>
#include <vector>

#include "recognition/pipeline.hpp"
#include "scenarios/recognizer.hpp"

namespace icub::scenarios {

struct RecognizerRun {
  std::vector<recognition::Prediction> predictions;  // one per test image
  double teach_ms = 0;                               // all teach requests, wall time
};

// An image the recognizer leaves unanswered after every class was taught is an icub::Error
// naming its index: a recognizer that cannot answer is not evaluated.
RecognizerRun run_recognizer(Recognizer& recognizer, const std::vector<cv::Mat>& train_images,
                             const std::vector<int>& train_labels,
                             const std::vector<std::string>& class_names,
                             const std::vector<cv::Mat>& test_images,
                             const recognition::Progress& progress = {});

}  // namespace icub::scenarios
