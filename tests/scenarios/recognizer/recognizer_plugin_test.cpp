// Recognizer plugins: the example plugin built by the project loads, learns and answers through
// the Recognizer interface; a missing file, a library that is not a plugin and an ABI mismatch
// are errors naming the file.
#include "scenarios/recognizer_plugin.hpp"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "common/error.hpp"
#include "scenarios/scenario_spec.hpp"

namespace icub::scenarios {
namespace {

std::string error_of(const std::string& path) {
  try {
    load_recognizer_plugin(path, nlohmann::json::object());
  } catch (const Error& e) {
    EXPECT_EQ(e.file().value_or(""), path);
    return e.message();
  }
  return "loaded";
}

TEST(RecognizerPlugin, TheExamplePluginLearnsAndAnswers) {
  ScenarioSpec spec;
  spec.recognizer.plugin = ICUB_TWIN_EXAMPLE_PLUGIN;
  const auto recognizer = make_recognizer(spec);
  EXPECT_EQ(recognizer->describe().name, "tiny-image (plugin example)");
  const cv::Mat red(30, 30, CV_8UC3, cv::Scalar(0, 0, 220)),
      blue(30, 30, CV_8UC3, cv::Scalar(220, 0, 0));
  EXPECT_FALSE(recognizer->classify(red).has_value());
  recognizer->teach("tomato", {red, red});
  recognizer->teach("sky", {blue});
  const auto answer = recognizer->classify(cv::Mat(30, 30, CV_8UC3, cv::Scalar(10, 0, 200)));
  ASSERT_TRUE(answer.has_value());
  EXPECT_EQ(answer->label, "tomato");
  EXPECT_EQ(recognizer->labels(), (std::vector<std::string>{"tomato", "sky"}));
  recognizer->forget("tomato");
  EXPECT_EQ(recognizer->classes(), 1);
  EXPECT_EQ(recognizer->updates().size(), 3u);
}

TEST(RecognizerPlugin, AMissingFileOrALibraryThatIsNotAPluginIsNamed) {
  EXPECT_NE(error_of("/no/such/plugin.so").find("cannot load the recognizer plugin"),
            std::string::npos);
  // Any shared library without the plugin's functions, e.g. zlib's.
  EXPECT_EQ(error_of("libz.so.1"),
            "not a recognizer plugin (no ICUB_TWIN_RECOGNIZER_PLUGIN in it)");
}

}  // namespace
}  // namespace icub::scenarios
