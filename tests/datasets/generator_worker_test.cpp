// The generator's worker processes (generator_worker.hpp): the protocol's worker side against a
// fake session, a worker that dies or fails as the parent sees it, and real worker processes
// (this build's icub-twin) writing the same bytes as one in-process worker.
#include "datasets/generator_worker.hpp"

#include <gtest/gtest.h>
#include <sys/socket.h>
#include <unistd.h>

#include <future>
#include <string>
#include <thread>

#include "common/error.hpp"
#include "common/line_socket.hpp"
#include "datasets/dataset_writer.hpp"
#include "support/dataset_files.hpp"
#include "support/fake_exploration_session.hpp"

namespace icub::datasets {
namespace {
namespace fs = std::filesystem;
using testing_support::FakeFactory;

class GeneratorWorkerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("icub-generator-worker-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  GeneratorOptions small(const std::string& name) const {
    GeneratorOptions o;
    o.out = dir_ / name;
    o.seed = 7;
    o.frames = 4;
    o.width = 64;
    o.height = 48;
    return o;
  }
  fs::path dir_;
};

// The parent's end of a socket pair whose other end a worker serves on a thread.
class ServedWorker {
 public:
  explicit ServedWorker(const SessionFactory& factory) {
    int fds[2];
    if (::socketpair(AF_UNIX, SOCK_STREAM, 0, fds) != 0) throw Error("socketpair failed");
    parent_ = fds[0];
    worker_fd_ = fds[1];
    lines_ = LineSocket(parent_);
    code_ = std::async(std::launch::async, [this, factory] {
      const int code = serve_generator_worker(worker_fd_, factory);
      ::close(worker_fd_);
      return code;
    });
  }
  ~ServedWorker() {
    ::shutdown(parent_, SHUT_WR);
    if (code_.valid()) code_.wait();
    ::close(parent_);
  }
  void send(const std::string& line) { ASSERT_TRUE(lines_.send_line(line)); }
  std::string read_line() {  // "" once the worker has closed its end
    std::string line;
    return lines_.read_line(line, -1, 1 << 20) == LineSocket::ReadStatus::line ? line : "";
  }
  void close_our_side() { ::shutdown(parent_, SHUT_WR); }
  int exit_code() { return code_.get(); }

 private:
  int parent_ = -1, worker_fd_ = -1;
  LineSocket lines_{-1};
  std::future<int> code_;
};

TEST_F(GeneratorWorkerTest, OptionsRoundTripWithoutTheParentsShareOfTheWork) {
  GeneratorOptions o = small("a");
  o.preset = DatasetPreset::transformations;
  o.categories = "mug,book";
  o.instances = 2;
  o.masks = true;
  o.scene = "some/scene.yaml";
  o.images.png_compression = 6;
  o.jobs = 2;
  o.shard = ShardSpec(1, 3);
  o.resume = true;
  const GeneratorOptions back = worker_options_from_json(worker_options_json(o));
  EXPECT_EQ(back.preset, DatasetPreset::transformations);
  EXPECT_EQ(back.out, o.out);
  EXPECT_EQ(back.seed, 7u);
  EXPECT_EQ(back.width, 64);
  EXPECT_EQ(back.categories, "mug,book");
  EXPECT_EQ(back.instances, 2);
  EXPECT_TRUE(back.masks);
  EXPECT_EQ(back.scene, "some/scene.yaml");
  EXPECT_EQ(back.images.png_compression, 6);
  EXPECT_EQ(back.jobs, 1);
  EXPECT_EQ(back.shard.count, 1);
  EXPECT_FALSE(back.resume);
}

TEST_F(GeneratorWorkerTest, WorkerWritesTheSequencesItIsGivenAndReportsEachFrame) {
  const GeneratorOptions o = small("served");
  const DatasetPlan plan = plan_dataset(o);
  ServedWorker worker(FakeFactory{}.factory());
  worker.send(worker_options_json(o).dump());
  worker.send(std::to_string(plan.sequences[3].position));
  for (int i = 0; i < o.frames; ++i) EXPECT_EQ(worker.read_line(), "frame");
  EXPECT_EQ(worker.read_line(), "done");
  EXPECT_EQ(sequence_state(o.out, plan.sequences[3].key), SequenceState::complete);
  EXPECT_EQ(sequence_state(o.out, plan.sequences[0].key), SequenceState::absent);
  worker.close_our_side();
  EXPECT_EQ(worker.read_line().rfind("times {", 0), 0u);
  EXPECT_EQ(worker.exit_code(), 0);
}

TEST_F(GeneratorWorkerTest, WorkerRefusesAPositionPastThePlan) {
  const GeneratorOptions o = small("past");
  ServedWorker worker(FakeFactory{}.factory());
  worker.send(worker_options_json(o).dump());
  worker.send("999");
  const std::string line = worker.read_line();
  EXPECT_NE(line.find("error {"), std::string::npos) << line;
  EXPECT_NE(line.find("past the plan's 28 sequences"), std::string::npos) << line;
  EXPECT_EQ(worker.exit_code(), 1);
}

TEST_F(GeneratorWorkerTest, WorkerReportsAFailingSequenceByName) {
  const GeneratorOptions o = small("failing");
  const DatasetPlan plan = plan_dataset(o);
  ServedWorker worker(FakeFactory{.kill_sequence = 0}.factory());
  worker.send(worker_options_json(o).dump());
  worker.send("2");
  EXPECT_EQ(worker.read_line(), "frame");  // the fake session throws at frame 1
  const std::string line = worker.read_line();
  EXPECT_NE(line.find("error {"), std::string::npos) << line;
  EXPECT_NE(line.find("sequence " + plan.sequences[2].key.id()), std::string::npos) << line;
  EXPECT_EQ(worker.exit_code(), 1);
}

TEST_F(GeneratorWorkerTest, ParentNamesTheSequenceOfAWorkerThatDied) {
  GeneratorOptions o = small("died");
  o.jobs = 2;
  // Reads the options and its first position, then dies as a crash in a GL driver would.
  o.worker_command = {"/bin/sh", "-c", "read o <&3; read p <&3; kill -SEGV $$"};
  try {
    generate_dataset(o, FakeFactory{}.factory());
    FAIL() << "a dead worker went unnoticed";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("was killed by signal 11"), std::string::npos) << what;
    EXPECT_NE(what.find("while generating sequence "), std::string::npos) << what;
    EXPECT_NE(what.find("--resume"), std::string::npos) << what;
  }
  EXPECT_FALSE(fs::exists(o.out / "manifest.jsonl.tmp"));
}

TEST_F(GeneratorWorkerTest, ParentPassesOnAWorkersErrorWithItsField) {
  GeneratorOptions o = small("error");
  o.jobs = 2;
  o.worker_command = {"/bin/sh", "-c",
                      "read o <&3; read p <&3; echo 'error {\"message\": \"sequence x: disk "
                      "full\", \"kind\": \"failure\", \"field\": \"out\"}' >&3"};
  try {
    generate_dataset(o, FakeFactory{}.factory());
    FAIL() << "a worker's error went unnoticed";
  } catch (const Error& e) {
    EXPECT_EQ(e.message(), "sequence x: disk full");
    EXPECT_EQ(e.field(), "out");
  }
}

TEST_F(GeneratorWorkerTest, ParentRefusesAWorkerThatCannotStart) {
  GeneratorOptions o = small("missing");
  o.jobs = 2;
  o.worker_command = {(dir_ / "no-such-worker").string()};
  try {
    generate_dataset(o, FakeFactory{}.factory());
    FAIL() << "a missing worker went unnoticed";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot start a generator worker: cannot start '" +
                                         o.worker_command.front() + "': no such program"),
              std::string::npos)
        << e.what();
  }
}

// The twin's own sessions in two icub-twin worker processes: the same files, byte for byte, as
// one worker in this process.
TEST_F(GeneratorWorkerTest, TwinWorkerProcessesWriteTheSameBytesAsOneInProcessWorker) {
  GeneratorOptions one = small("one");
  one.frames = 3;
  one.select = [](const PlannedSequence& s) { return s.position % 7 == 0; };  // 4 of 28
  GeneratorOptions two = one;
  two.out = dir_ / "two";
  two.jobs = 2;
  two.worker_command = {ICUB_TWIN_CLI, "--quiet", "generator-worker"};
  const GeneratorResult a = generate_dataset(one, exploration_session_factory());
  const GeneratorResult b = generate_dataset(two, exploration_session_factory());
  EXPECT_EQ(b.summary.sequences_generated, 4u);
  EXPECT_EQ(b.summary.frames_generated, 12u);
  EXPECT_GT(b.summary.cpu_s, 0.0);
  EXPECT_GT(b.summary.worker_peak_rss_mb, 0.0);
  std::map<std::string, std::string> files_one = icub::testing::dataset_files(one.out);
  std::map<std::string, std::string> files_two = icub::testing::dataset_files(two.out);
  files_one.erase("summary.json");
  files_two.erase("summary.json");
  EXPECT_EQ(files_one.size(), files_two.size());
  EXPECT_TRUE(files_one == files_two);
}

}  // namespace
}  // namespace icub::datasets
