// The eye-stream video: an MP4 with the right frame count (checked with ffprobe), and clear
// errors without a partial file (scenarios/scenario_report.hpp).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include "common/error.hpp"
#include "scenarios/report/report_test_support.hpp"
#include "scenarios/scenario_report.hpp"
#include "support/run_command.hpp"

namespace icub::scenarios {
namespace {

using icub::testing::files_under;
using icub::testing::make_result;
using icub::testing::run_command;
using icub::testing::TemporaryDirectory;
using ::testing::HasSubstr;

TEST(ReportVideo, Mp4HasEveryFrameAtTheGivenSizeAndRate) {
  ScenarioResult r = make_result();
  r.video_frames[3] = cv::Mat(60, 80, CV_8UC3, cv::Scalar(1, 2, 3));  // resized to 160×120
  cv::Mat grey(120, 160, CV_8UC1, cv::Scalar(128));
  r.video_frames.push_back(grey);  // grey frames are converted
  TemporaryDirectory temporary;
  const auto file = temporary.path() / "eye.mp4";
  write_video(r, file);
  const auto probe = run_command(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=nb_read_frames,width,height,codec_name,r_frame_rate -of default=noprint_wrappers=1 "
      "'" +
      file.string() + "'");
  ASSERT_EQ(probe.exit_code, 0) << probe.err;
  EXPECT_THAT(probe.out, HasSubstr("nb_read_frames=13"));
  EXPECT_THAT(probe.out, HasSubstr("width=160"));
  EXPECT_THAT(probe.out, HasSubstr("height=120"));
  EXPECT_THAT(probe.out, HasSubstr("codec_name=h264"));
  EXPECT_THAT(probe.out, HasSubstr("r_frame_rate=10/1"));
  EXPECT_EQ(files_under(temporary.path()), std::vector<std::string>{"eye.mp4"});
}

TEST(ReportVideo, OddSizesArePadded) {
  TemporaryDirectory temporary;
  const auto file = temporary.path() / "odd.mp4";
  write_video(std::vector<cv::Mat>(3, cv::Mat(31, 45, CV_8UC3, cv::Scalar(0, 0, 255))), 5, file);
  const auto probe = run_command(
      "ffprobe -v error -show_entries stream=width,height -of csv=p=0 '" + file.string() + "'");
  EXPECT_THAT(probe.out, HasSubstr("46,32"));
}

TEST(ReportVideo, ErrorsNameTheFileAndLeaveNothing) {
  TemporaryDirectory temporary;
  const auto file = temporary.path() / "eye.mp4";
  try {
    write_video(std::vector<cv::Mat>{}, 10, file);
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("eye.mp4"));
    EXPECT_THAT(e.what(), HasSubstr("no video frames"));
  }
  try {
    write_video(make_result().video_frames, 10, temporary.path() / "missing-dir" / "eye.mp4");
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("missing-dir/eye.mp4"));
  }
  std::vector<cv::Mat> frames = make_result().video_frames;
  frames[5] = cv::Mat(120, 160, CV_16UC3);
  EXPECT_THROW(write_video(frames, 10, file), Error);
  EXPECT_THROW(write_video(make_result().video_frames, 0, file), Error);
  EXPECT_TRUE(files_under(temporary.path()).empty());
}

TEST(ReportVideo, StreamingEncoderCommitsOrLeavesNothing) {
  TemporaryDirectory temporary;
  const auto file = temporary.path() / "stream.mp4";
  {
    VideoEncoder video(file, 20);
    for (const cv::Mat& frame : make_result().video_frames) video.add(frame);
    EXPECT_EQ(video.frames(), 12);
    EXPECT_FALSE(std::filesystem::exists(file));  // only the temporary so far
  }                                               // not committed: stopped and removed
  EXPECT_TRUE(files_under(temporary.path()).empty());
  VideoEncoder video(file, 20);
  for (const cv::Mat& frame : make_result().video_frames) video.add(frame);
  video.commit();
  const auto probe = run_command(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames "
      "-of csv=p=0 '" +
      file.string() + "'");
  EXPECT_THAT(probe.out, HasSubstr("12"));
  EXPECT_THROW(video.add(make_result().video_frames[0]), Error);
}

TEST(ReportVideo, MissingFfmpegIsAClearError) {
  const std::string path = std::getenv("PATH") ? std::getenv("PATH") : "";
  setenv("PATH", "/nonexistent-directory", 1);
  TemporaryDirectory temporary;
  try {
    write_video(make_result().video_frames, 10, temporary.path() / "eye.mp4");
    setenv("PATH", path.c_str(), 1);
    FAIL();
  } catch (const Error& e) {
    setenv("PATH", path.c_str(), 1);
    EXPECT_THAT(e.what(), HasSubstr("ffmpeg is not on PATH"));
    EXPECT_THAT(e.what(), HasSubstr("eye.mp4"));
  }
  EXPECT_TRUE(files_under(temporary.path()).empty());
}

}  // namespace
}  // namespace icub::scenarios
