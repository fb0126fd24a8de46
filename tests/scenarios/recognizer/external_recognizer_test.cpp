// The external-process recognizer against small fake recognizers (Python scripts written by the
// tests): a well-behaved one round-trips teach, classify and forget; a program that does not
// start, exits early, prints non-JSON, answers another id or an untaught label, refuses, or never
// answers is each one clear error naming the request, and no process of it is left behind.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <opencv2/core.hpp>
#include <string>
#include <thread>

#include "common/error.hpp"
#include "scenarios/recognizer.hpp"
#include "scenarios/scenario_spec.hpp"

namespace icub::scenarios {
namespace {
namespace fs = std::filesystem;

// The protocol loop of every fake; `{answer}` is the body that fills `reply` for one request.
const std::string kFakeHead = R"(#!/usr/bin/python3
import json, subprocess, sys, time
labels = []
for line in sys.stdin:
    request = json.loads(line)
    op = request["op"]
    reply = {"id": request["id"], "ok": True}
    if op == "hello":
        reply.update(protocol=1, name="fake", version="0")
    elif op == "teach" and request["label"] not in labels:
        labels.append(request["label"])
    elif op == "forget":
        labels = [] if request["label"] == "all" else [l for l in labels if l != request["label"]]
)";
const std::string kFakeTail = R"(
    sys.stdout.write(json.dumps(reply) + "\n")
    sys.stdout.flush()
    if op == "bye":
        break
)";

class ExternalRecognizerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("icub-recognizer-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A fake recognizer whose classify branch is `classify` (Python, indented 4 spaces).
  ScenarioSpec fake(const std::string& classify, int timeout_ms = 5000) const {
    const fs::path script = dir_ / "fake.py";
    std::ofstream(script) << kFakeHead << classify << kFakeTail;
    fs::permissions(script, fs::perms::owner_all);
    ScenarioSpec spec;
    spec.recognizer.command = {script.string()};
    spec.recognizer.timeout_ms = timeout_ms;
    return spec;
  }
  static std::vector<cv::Mat> crops(int n) {
    std::vector<cv::Mat> images;
    for (int i = 0; i < n; ++i) images.emplace_back(24, 24, CV_8UC3, cv::Scalar(10 * i, 50, 90));
    return images;
  }
  fs::path dir_;
};

std::string error_of(const std::function<void()>& work) {
  try {
    work();
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// Processes (not zombies) whose command line mentions `text`: a fake recognizer's script path.
int processes_mentioning(const std::string& text) {
  int count = 0;
  for (const auto& entry : fs::directory_iterator("/proc")) {
    const std::string name = entry.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream cmdline(entry.path() / "cmdline", std::ios::binary);
    std::string arguments((std::istreambuf_iterator<char>(cmdline)), {});
    std::ifstream stat(entry.path() / "stat");
    std::string pid, comm, state;
    stat >> pid >> comm >> state;
    if (state != "Z" && arguments.find(text) != std::string::npos) ++count;
  }
  return count;
}

TEST_F(ExternalRecognizerTest, AWellBehavedRecognizerRoundTrips) {
  const ScenarioSpec spec = fake(R"(    elif op == "classify":
        reply.update(label=labels[-1], scores={l: 0.5 for l in labels}, representation=[1, 2])
)");
  const auto recognizer = make_recognizer(spec);
  EXPECT_EQ(recognizer->describe().name, "fake");
  EXPECT_FALSE(recognizer->classify(crops(1)[0]).has_value());  // nothing taught: no question
  recognizer->teach("mug", crops(3));
  recognizer->teach("car", crops(2));
  EXPECT_EQ(recognizer->labels(), (std::vector<std::string>{"mug", "car"}));
  const auto answer = recognizer->classify(crops(1)[0]);
  ASSERT_TRUE(answer.has_value());
  EXPECT_EQ(answer->label, "car");
  EXPECT_EQ(answer->index, 1);
  EXPECT_EQ(answer->scores.size(), 2);
  ASSERT_TRUE(answer->z.has_value());
  EXPECT_EQ(answer->z->size(), 2);
  EXPECT_GT(answer->times.total_ms(), 0.0);  // measured on the twin's side
  EXPECT_FALSE(recognizer->codes(crops(1)[0]).has_value());
  recognizer->forget("mug");
  EXPECT_EQ(recognizer->labels(), (std::vector<std::string>{"car"}));
  EXPECT_TRUE(contains(error_of([&] { recognizer->forget("zebra"); }), "never taught"));
  ASSERT_EQ(recognizer->updates().size(), 3u);
  EXPECT_EQ(recognizer->updates()[0].examples, 3);
}

TEST_F(ExternalRecognizerTest, AProgramThatDoesNotStartOrExitsEarlyIsNamed) {
  ScenarioSpec missing;
  missing.recognizer.command = {"no-such-recognizer-program"};
  EXPECT_TRUE(contains(error_of([&] { make_recognizer(missing); }),
                       "cannot start 'no-such-recognizer-program': no such program"));
  ScenarioSpec early;
  early.recognizer.command = {"/bin/sh", "-c", "echo 'model file missing' >&2; exit 3"};
  const std::string error = error_of([&] { make_recognizer(early); });
  EXPECT_TRUE(contains(error, "exited with status 3 without answering hello (id 1)")) << error;
  EXPECT_TRUE(contains(error, "its last stderr line: model file missing")) << error;
  EXPECT_EQ(processes_mentioning("model file missing"), 0);
}

TEST_F(ExternalRecognizerTest, NonJsonAWrongIdAnUntaughtLabelAndARefusalAreErrors) {
  const struct {
    std::string classify, words;
  } cases[] = {
      {"    elif op == \"classify\":\n        print('thinking...', flush=True)\n",
       "the reply to classify (id 4) is not JSON"},
      {"    elif op == \"classify\":\n        reply[\"id\"] = 99\n",
       "the reply to classify (id 4) has id 99"},
      {"    elif op == \"classify\":\n        reply[\"label\"] = \"zebra\"\n",
       "names 'zebra', a label it was never taught"},
      {"    elif op == \"classify\":\n        reply.update(ok=False, error=\"out of memory\")\n",
       "classify (id 4) was refused"},
  };
  for (const auto& c : cases) {
    const auto recognizer = make_recognizer(fake(c.classify));
    recognizer->teach("mug", crops(1));
    recognizer->teach("car", crops(1));
    const std::string error = error_of([&] { recognizer->classify(crops(1)[0]); });
    EXPECT_TRUE(contains(error, c.words)) << error;
    EXPECT_TRUE(contains(error, "recognizer '")) << error;
    EXPECT_EQ(processes_mentioning((dir_ / "fake.py").string()), 0) << "left running: " << error;
  }
}

bool alive(pid_t pid) {  // a zombie left for init counts as gone
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string pid_text, name, state;
  return static_cast<bool>(stat >> pid_text >> name >> state) && state != "Z";
}

// A recognizer that never answers (and has started a helper process of its own): the error comes
// after the timeout, and neither the recognizer nor its helper is left running.
TEST_F(ExternalRecognizerTest, ARecognizerThatNeverAnswersTimesOutAndLeavesNoProcess) {
  const fs::path pid_file = dir_ / "helper.pid";
  const ScenarioSpec spec = fake(
      "    elif op == \"classify\":\n"
      "        helper = subprocess.Popen(['sleep', '600'])\n"
      "        open('" +
          pid_file.string() +
          "', 'w').write(str(helper.pid))\n"
          "        time.sleep(600)\n",
      300);
  const auto recognizer = make_recognizer(spec);
  recognizer->teach("mug", crops(1));
  recognizer->teach("car", crops(1));
  const std::string error = error_of([&] { recognizer->classify(crops(1)[0]); });
  EXPECT_TRUE(contains(error, "no reply to classify (id 4) within 300 ms")) << error;
  std::ifstream in(pid_file);
  pid_t helper = 0;
  ASSERT_TRUE(in >> helper);
  for (int i = 0; i < 100 && alive(helper); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_FALSE(alive(helper)) << "the recognizer's helper process " << helper << " was left";
  EXPECT_TRUE(contains(error_of([&] { recognizer->classify(crops(1)[0]); }), "failed earlier"));
}

}  // namespace
}  // namespace icub::scenarios
