// ExternalRecognizer — a Recognizer that is another process, spoken to over the line protocol of
// docs/recognizer-protocol.md: one JSON object per line on its stdin and stdout, requests with
// ids (hello, teach, forget, classify, bye), crops as PNG files in a private temporary folder.
// Every reply is awaited at most timeout_ms; a late, malformed, mismatched or missing reply is an
// icub::Error that names the request, what came back and after how long, and the process (its
// whole group) is killed and reaped then, or at the end.
#pragma once

#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scenarios/recognizer.hpp"
#include "scenarios/scenario_spec.hpp"

namespace icub {
class ChildProcess;
}  // namespace icub

namespace icub::scenarios {

class ExternalRecognizer : public Recognizer {
 public:
  // Starts the process and says hello; `settings` go with the hello (the scenario's pipeline
  // keys, which a recognizer may use or ignore).
  ExternalRecognizer(const ExternalRecognizerSpec& spec, const nlohmann::json& settings);
  ~ExternalRecognizer() override;  // bye, then kill and reap, then the crop folder is removed

  LearnerUpdate teach(const std::string& label, const std::vector<cv::Mat>& crops) override;
  LearnerUpdate forget(const std::string& label) override;
  bool prepare() override { return true; }
  std::optional<LearnerAnswer> classify(const cv::Mat& crop) override;
  std::optional<recognition::Codes> codes(const cv::Mat& crop) const override;
  std::vector<std::string> labels() const override { return labels_; }
  RecognizerDescription describe() const override { return description_; }
  const std::vector<LearnerUpdate>& updates() const override { return updates_; }

 private:
  // Sends `message` with the next id and returns the reply once it has been checked (the same
  // id, "ok": true); the round trip in ms goes to `wall_ms`.
  nlohmann::json request(nlohmann::json message, double* wall_ms = nullptr);
  [[noreturn]] void fail(const std::string& what);
  // The PNG files of one request's crops, removed when the request is over, however it ends.
  class CropFiles {
   public:
    CropFiles(ExternalRecognizer& owner, const std::vector<cv::Mat>& crops);
    ~CropFiles();
    CropFiles(const CropFiles&) = delete;
    CropFiles& operator=(const CropFiles&) = delete;
    const std::vector<std::string>& paths() const { return paths_; }

   private:
    std::vector<std::string> paths_;
  };

  ExternalRecognizerSpec spec_;
  std::filesystem::path folder_;  // private (0700): crops and the child's stderr
  std::unique_ptr<ChildProcess> child_;
  bool broken_ = false;  // a reply went wrong: no bye, the child is killed
  long long next_id_ = 1;
  long long next_crop_ = 0;
  std::vector<std::string> labels_;
  std::vector<LearnerUpdate> updates_;
  RecognizerDescription description_;
  // The codes of the last classified crop, when the reply carried them (for codes()).
  mutable std::optional<recognition::Codes> last_codes_;
  cv::Mat last_crop_;
};

}  // namespace icub::scenarios
