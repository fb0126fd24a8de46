#include "scenarios/recognizer_evaluation.hpp"

#include <algorithm>
#include <limits>

#include "common/error.hpp"

namespace icub::scenarios {

RecognizerRun run_recognizer(Recognizer& recognizer, const std::vector<cv::Mat>& train_images,
                             const std::vector<int>& train_labels,
                             const std::vector<std::string>& class_names,
                             const std::vector<cv::Mat>& test_images,
                             const recognition::Progress& progress) {
  if (train_images.size() != train_labels.size())
    throw Error("one label per training image is needed").field("train_labels");
  RecognizerRun run;
  for (std::size_t c = 0; c < class_names.size(); ++c) {
    std::vector<cv::Mat> crops;
    for (std::size_t i = 0; i < train_images.size(); ++i)
      if (train_labels[i] == static_cast<int>(c)) crops.push_back(train_images[i]);
    run.teach_ms += recognizer.teach(class_names[c], crops).wall_ms;
    if (progress) progress("teaching the recognizer", c + 1, class_names.size());
  }
  recognizer.prepare();
  const std::vector<std::string> known = recognizer.labels();
  for (std::size_t i = 0; i < test_images.size(); ++i) {
    const auto answer = recognizer.classify(test_images[i]);
    if (!answer)
      throw Error("the recognizer gave no answer for test image " + std::to_string(i) +
                  " although every class was taught")
          .field("recognizer");
    recognition::Prediction prediction;
    const auto found = std::find(class_names.begin(), class_names.end(), answer->label);
    if (found == class_names.end())
      throw Error("the recognizer answered '" + answer->label + "', not a class of the dataset")
          .field("recognizer");
    prediction.label = static_cast<int>(found - class_names.begin());
    prediction.name = answer->label;
    prediction.scores = Eigen::VectorXf::Constant(static_cast<Eigen::Index>(class_names.size()),
                                                  std::numeric_limits<float>::lowest());
    for (Eigen::Index k = 0;
         k < answer->scores.size() && k < static_cast<Eigen::Index>(known.size()); ++k) {
      const auto at = std::find(class_names.begin(), class_names.end(), known[k]);
      if (at != class_names.end()) prediction.scores[at - class_names.begin()] = answer->scores[k];
    }
    // Without scores, the answer is the one class that scores.
    if (answer->scores.size() == 0) prediction.scores[prediction.label] = 1;
    prediction.times = answer->times;
    run.predictions.push_back(std::move(prediction));
    if (progress) progress("classifying test images", i + 1, test_images.size());
  }
  return run;
}

}  // namespace icub::scenarios
