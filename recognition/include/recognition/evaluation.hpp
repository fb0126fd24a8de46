// Evaluation of a classifier's predictions: accuracy, per-class accuracy, confusion matrix,
// per-class average precision (PASCAL VOC style, paper §4.1) and per-stage times per image.
//
// Average precision of class c ranks all test images by their score for c (ties: the earlier
// image first) and integrates precision over recall with VOC 2010+'s "all points" rule: the
// precision envelope (monotone non-increasing from the right) summed at every recall step.
// The confusion matrix counts true class (row) against predicted class (column); its picture is
// a grid of cells shaded by the row-normalised fraction, with the counts and the class names.
//
//   Evaluation e = evaluate(truth, predictions, class_names);
//   e.accuracy;  e.per_class_accuracy;  to_json(e);  write_confusion_png(e, "confusion.png");
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "recognition/pipeline.hpp"

namespace icub::recognition {

struct Evaluation {
  std::vector<std::string> class_names;
  double accuracy = 0;                     // fraction of correct predictions, in [0, 1]
  std::vector<double> per_class_accuracy;  // recall of each class (0 if it has no test image)
  std::vector<double> average_precision;   // VOC AP of each class's scores
  double mean_average_precision = 0;
  std::vector<std::vector<int>> confusion;  // [true][predicted] counts
  StageTimes mean_times;                    // per image
  int n_test = 0;
};

// `truth[i]` is the class of image i; `predictions[i]` its Prediction (scores for every class).
Evaluation evaluate(const std::vector<int>& truth, const std::vector<Prediction>& predictions,
                    const std::vector<std::string>& class_names);

// VOC-style AP of `scores` for the positives marked in `relevant` (one flag per item).
double average_precision(const std::vector<float>& scores, const std::vector<bool>& relevant);

// {"accuracy", "per_class": {name: acc}, "average_precision": {name: ap}, "mean_average_precision",
//  "confusion": {"classes": [...], "matrix": [[...]]}, "timing_ms": {features, coding, pooling,
//  classify}, "n_test"}.
nlohmann::json to_json(const Evaluation& evaluation);

// Writes the confusion matrix as a PNG; throws icub::Error naming the path on failure.
void write_confusion_png(const Evaluation& evaluation, const std::string& path);

}  // namespace icub::recognition
