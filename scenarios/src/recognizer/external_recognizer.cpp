#include "recognizer/external_recognizer.hpp"

#include <stdlib.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <opencv2/imgcodecs.hpp>

#include "common/child_process.hpp"
#include "common/error.hpp"
#include "common/json_errors.hpp"

namespace icub::scenarios {
namespace fs = std::filesystem;
namespace {

constexpr int kProtocolVersion = 1;
constexpr std::size_t kMaxReplyBytes = 16u << 20;  // a reply is a line of JSON, not a dataset
constexpr int kByeTimeoutMs = 1000;

using Clock = std::chrono::steady_clock;

double elapsed_ms(Clock::time_point since) {
  return std::chrono::duration<double, std::milli>(Clock::now() - since).count();
}

std::string shortened(const std::string& text) {
  return text.size() > 120 ? text.substr(0, 120) + "…" : text;
}

// "teach 'mug' (id 2)": how errors name a request.
std::string describe_request(const nlohmann::json& message) {
  std::string text = message.value("op", "?");
  if (message.contains("label")) text += " '" + message["label"].get<std::string>() + "'";
  return text + " (id " + std::to_string(message.value("id", 0LL)) + ")";
}

recognition::Codes codes_from_json(const nlohmann::json& j) {
  const auto rows = j.at("rows").get<Eigen::Index>(), cols = j.at("cols").get<Eigen::Index>();
  if (rows < 0 || cols < 0 || rows > 1'000'000 || cols > 1'000'000)
    throw Error("codes: rows and cols must lie in [0, 1000000]");
  std::vector<Eigen::Triplet<float>> entries;
  for (const auto& e : j.at("entries")) {
    const auto r = e.at(0).get<Eigen::Index>(), c = e.at(1).get<Eigen::Index>();
    const auto v = e.at(2).get<float>();
    if (r < 0 || r >= rows || c < 0 || c >= cols || !std::isfinite(v))
      throw Error("codes: an entry lies outside the matrix or is not finite");
    entries.emplace_back(r, c, v);
  }
  recognition::Codes codes(rows, cols);
  codes.setFromTriplets(entries.begin(), entries.end());
  return codes;
}

}  // namespace

ExternalRecognizer::ExternalRecognizer(const ExternalRecognizerSpec& spec,
                                       const nlohmann::json& settings)
    : spec_(spec) {
  std::string folder = (fs::temp_directory_path() / "icub-twin-recognizer-XXXXXX").string();
  if (::mkdtemp(folder.data()) == nullptr)
    throw Error("cannot create a folder for the recognizer's crops").field("recognizer");
  folder_ = folder;
  try {
    child_ = std::make_unique<ChildProcess>(
        spec.command, ChildProcessOptions{.stderr_file = folder_ / "stderr.log", .socket_fd = -1});
    const nlohmann::json reply = request({{"op", "hello"},
                                          {"protocol", kProtocolVersion},
                                          {"twin", std::string("icub-twin ") + ICUB_TWIN_VERSION},
                                          {"crops", "png-files"},
                                          {"settings", settings}});
    if (reply.value("protocol", -1) != kProtocolVersion)
      fail("the recognizer speaks protocol " + reply.value("protocol", nlohmann::json()).dump() +
           ", the twin speaks " + std::to_string(kProtocolVersion));
    description_.name = reply.value("name", spec.command.front());
    description_.version = reply.value("version", "");
    description_.settings = reply.value("settings", nlohmann::json::object());
  } catch (...) {
    broken_ = true;
    child_.reset();
    fs::remove_all(folder_);
    throw;
  }
}

ExternalRecognizer::~ExternalRecognizer() {
  if (child_ && !broken_) {
    try {
      request({{"op", "bye"}});
    } catch (...) {
    }
  }
  if (child_) child_->finish(broken_ ? 0 : kByeTimeoutMs);
  child_.reset();
  std::error_code error;
  fs::remove_all(folder_, error);
}

void ExternalRecognizer::fail(const std::string& what) {
  broken_ = true;
  std::string message = "recognizer '" + spec_.command.front() + "': " + what;
  if (child_) {
    child_->finish(0);
    const std::string said = child_->last_stderr_line();
    if (!said.empty()) message += "; its last stderr line: " + said;
  }
  throw Error(message).field("recognizer");
}

nlohmann::json ExternalRecognizer::request(nlohmann::json message, double* wall_ms) {
  if (broken_) throw Error("the recognizer failed earlier").field("recognizer");
  const long long id = next_id_++;
  message["id"] = id;
  const std::string what = describe_request(message);
  const auto start = Clock::now();
  if (!child_->send_line(message.dump())) {
    // The same words as a process that read the request and then exited: which of the two
    // happens to a program that exits at once depends on the scheduler.
    child_->finish(100);
    fail("it " + child_->exit_description() + " without answering " + what +
         " (it stopped reading)");
  }
  std::string line;
  const auto status = child_->read_line(line, spec_.timeout_ms, kMaxReplyBytes);
  const double ms = elapsed_ms(start);
  const std::string after = " after " + std::to_string(static_cast<long long>(ms)) + " ms";
  switch (status) {
    case ChildProcess::ReadStatus::timeout:
      fail("no reply to " + what + " within " + std::to_string(spec_.timeout_ms) +
           " ms (recognizer.timeout_ms)");
    case ChildProcess::ReadStatus::closed:
      child_->finish(100);
      fail("it " + child_->exit_description() + " without answering " + what + after);
    case ChildProcess::ReadStatus::too_long:
      fail("the reply to " + what + " is longer than 16 MiB");
    case ChildProcess::ReadStatus::line:
      break;
  }
  nlohmann::json reply;
  try {
    reply = nlohmann::json::parse(line);
  } catch (const nlohmann::json::exception& e) {
    fail("the reply to " + what + " is not JSON (" + describe_json_error(e) + "): '" +
         shortened(line) + "'");
  }
  if (!reply.is_object())
    fail("the reply to " + what + " is not a JSON object: '" + shortened(line) + "'");
  if (!reply.contains("id") || reply["id"] != id)
    fail("the reply to " + what + " has id " + reply.value("id", nlohmann::json()).dump() + after +
         ": '" + shortened(line) + "'");
  if (reply.value("ok", false) != true)
    fail(what + " was refused" + after + ": " +
         (reply.contains("error") ? reply["error"].dump() : "'" + shortened(line) + "'"));
  if (wall_ms) *wall_ms = ms;
  return reply;
}

ExternalRecognizer::CropFiles::CropFiles(ExternalRecognizer& owner,
                                         const std::vector<cv::Mat>& crops) {
  for (const cv::Mat& crop : crops) {
    const fs::path path = owner.folder_ / ("crop-" + std::to_string(owner.next_crop_++) + ".png");
    if (!cv::imwrite(path.string(), crop))
      throw Error("cannot write a crop for the recognizer").file(path.string());
    paths_.push_back(path.string());
  }
}

ExternalRecognizer::CropFiles::~CropFiles() {
  std::error_code error;
  for (const std::string& path : paths_) fs::remove(path, error);
}

LearnerUpdate ExternalRecognizer::teach(const std::string& label,
                                        const std::vector<cv::Mat>& crops) {
  if (label.empty() || label == "all")
    throw usage_error("not a usable label: '" + label + "'", "label");
  LearnerUpdate update;
  update.label = label;
  update.examples = static_cast<int>(crops.size());
  update.what = crops.empty() ? "nothing to learn" : "teach";
  if (!crops.empty()) {
    const CropFiles files(*this, crops);
    request({{"op", "teach"}, {"label", label}, {"crops", files.paths()}}, &update.wall_ms);
    if (std::find(labels_.begin(), labels_.end(), label) == labels_.end()) labels_.push_back(label);
  }
  update.classes_after = classes();
  updates_.push_back(update);
  return update;
}

LearnerUpdate ExternalRecognizer::forget(const std::string& label) {
  if (label != "all" && std::find(labels_.begin(), labels_.end(), label) == labels_.end())
    throw usage_error("cannot forget '" + label + "': it was never taught", "forget");
  LearnerUpdate update;
  update.what = "forget";
  update.label = label;
  request({{"op", "forget"}, {"label", label}}, &update.wall_ms);
  if (label == "all")
    labels_.clear();
  else
    labels_.erase(std::find(labels_.begin(), labels_.end(), label));
  update.classes_after = classes();
  updates_.push_back(update);
  return update;
}

std::optional<LearnerAnswer> ExternalRecognizer::classify(const cv::Mat& crop) {
  last_codes_.reset();
  if (labels_.empty()) return std::nullopt;
  double wall_ms = 0;
  nlohmann::json reply;
  {
    const CropFiles file(*this, {crop});
    reply = request({{"op", "classify"}, {"crop", file.paths().front()}}, &wall_ms);
  }
  const std::string what = "the reply to classify (id " + std::to_string(next_id_ - 1) + ")";
  if (!reply.contains("label") || reply["label"].is_null()) return std::nullopt;
  if (!reply["label"].is_string()) fail(what + ": 'label' is not a string or null");
  LearnerAnswer answer;
  answer.label = reply["label"].get<std::string>();
  const auto found = std::find(labels_.begin(), labels_.end(), answer.label);
  if (found == labels_.end())
    fail(what + " names '" + answer.label + "', a label it was never taught");
  answer.index = static_cast<int>(found - labels_.begin());
  answer.times.classify_ms = wall_ms;  // the whole round trip counts as compute time
  try {
    if (reply.contains("scores")) {
      answer.scores = Eigen::VectorXf::Zero(static_cast<Eigen::Index>(labels_.size()));
      for (const auto& [name, value] : reply["scores"].items()) {
        const auto at = std::find(labels_.begin(), labels_.end(), name);
        if (at == labels_.end()) fail(what + " scores '" + name + "', a label it was never taught");
        answer.scores[at - labels_.begin()] = value.get<float>();
      }
    }
    if (reply.contains("representation")) {
      const auto values = reply["representation"].get<std::vector<float>>();
      answer.z = Eigen::Map<const Eigen::VectorXf>(values.data(),
                                                   static_cast<Eigen::Index>(values.size()));
    }
    if (reply.contains("codes")) {
      last_codes_ = codes_from_json(reply["codes"]);
      last_crop_ = crop;
    }
  } catch (const nlohmann::json::exception& e) {
    fail(what + ": " + describe_json_error(e));
  } catch (const Error& e) {
    fail(what + ": " + e.message());
  }
  return answer;
}

std::optional<recognition::Codes> ExternalRecognizer::codes(const cv::Mat& crop) const {
  if (last_codes_ && crop.data == last_crop_.data && crop.size() == last_crop_.size())
    return last_codes_;
  return std::nullopt;
}

}  // namespace icub::scenarios
