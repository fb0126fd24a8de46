#include "scenarios/recognizer_plugin.hpp"

#include <dlfcn.h>

#include "common/error.hpp"

namespace icub::scenarios {
namespace {

// The plugin's recognizer, and the library that holds its code: the object goes first.
class PluginRecognizer : public Recognizer {
 public:
  PluginRecognizer(void* library, Recognizer* inner) : library_(library), inner_(inner) {}
  ~PluginRecognizer() override {
    inner_.reset();
    ::dlclose(library_);
  }
  LearnerUpdate teach(const std::string& label, const std::vector<cv::Mat>& crops) override {
    return inner_->teach(label, crops);
  }
  LearnerUpdate forget(const std::string& label) override { return inner_->forget(label); }
  bool prepare() override { return inner_->prepare(); }
  std::optional<LearnerAnswer> classify(const cv::Mat& crop) override {
    return inner_->classify(crop);
  }
  std::optional<recognition::Codes> codes(const cv::Mat& crop) const override {
    return inner_->codes(crop);
  }
  std::vector<std::string> labels() const override { return inner_->labels(); }
  RecognizerDescription describe() const override { return inner_->describe(); }
  const std::vector<LearnerUpdate>& updates() const override { return inner_->updates(); }

 private:
  void* library_;
  std::unique_ptr<Recognizer> inner_;
};

}  // namespace

std::unique_ptr<Recognizer> load_recognizer_plugin(const std::string& path,
                                                   const nlohmann::json& settings) {
  void* library = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (library == nullptr) {
    const char* reason = ::dlerror();
    throw Error(std::string("cannot load the recognizer plugin: ") + (reason ? reason : "?"))
        .file(path)
        .field("recognizer.plugin");
  }
  const auto fail = [&](const std::string& message) {
    ::dlclose(library);
    throw Error(message).file(path).field("recognizer.plugin");
  };
  using AbiFunction = int (*)();
  using CreateFunction = Recognizer* (*)(const char*);
  auto* abi = reinterpret_cast<AbiFunction>(::dlsym(library, "icub_twin_recognizer_plugin_abi"));
  auto* create = reinterpret_cast<CreateFunction>(::dlsym(library, "icub_twin_create_recognizer"));
  if (abi == nullptr || create == nullptr)
    fail("not a recognizer plugin (no ICUB_TWIN_RECOGNIZER_PLUGIN in it)");
  if (abi() != kRecognizerPluginAbi)
    fail("the plugin was built for recognizer ABI " + std::to_string(abi()) + ", the twin has " +
         std::to_string(kRecognizerPluginAbi));
  Recognizer* inner = nullptr;
  try {
    inner = create(settings.dump().c_str());
  } catch (const std::exception& e) {
    fail(std::string("the plugin's factory failed: ") + e.what());
  }
  if (inner == nullptr) fail("the plugin's factory returned no recognizer");
  return std::make_unique<PluginRecognizer>(library, inner);
}

}  // namespace icub::scenarios
