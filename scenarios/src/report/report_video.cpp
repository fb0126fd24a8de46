// The eye-stream video (scenarios/scenario_report.hpp): raw BGR frames piped to the ffmpeg
// binary, which encodes H.264 (libx264, yuv420p, playable in browsers) into an MP4.
//
// Why the ffmpeg binary and not cv::VideoWriter: Debian's OpenCV writes MP4 only as MPEG-4
// part 2 ("mp4v"), which browsers and most CI artefact viewers do not play, and reports nothing
// useful when it fails; ffmpeg is installed by tools/setup.sh and says why it failed.
// The frames go through a Unix socket pair rather than a pipe so that ffmpeg dying early is an
// EPIPE from send(MSG_NOSIGNAL), not a SIGPIPE that would kill the calling process.
#include <fcntl.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "scenarios/scenario_report.hpp"

extern char** environ;

namespace icub::scenarios {
namespace fs = std::filesystem;
namespace {

// The last non-empty line of what ffmpeg wrote on stderr.
std::string last_line(std::FILE* file) {
  std::rewind(file);
  std::string text, line, last;
  char buffer[512];
  while (std::fgets(buffer, sizeof(buffer), file)) {
    line += buffer;
    if (!line.empty() && line.back() == '\n') {
      line.pop_back();
      if (!line.empty()) last = line;
      line.clear();
    }
  }
  if (!line.empty()) last = line;
  return last;
}

cv::Mat to_bgr(const cv::Mat& frame, cv::Size size, std::size_t index, const fs::path& file) {
  if (frame.empty() || frame.depth() != CV_8U)
    throw Error("video frame " + std::to_string(index) + " is empty or not 8-bit")
        .file(file.string());
  cv::Mat bgr;
  if (frame.channels() == 3)
    bgr = frame;
  else if (frame.channels() == 1)
    cv::cvtColor(frame, bgr, cv::COLOR_GRAY2BGR);
  else if (frame.channels() == 4)
    cv::cvtColor(frame, bgr, cv::COLOR_BGRA2BGR);
  else
    throw Error("video frame " + std::to_string(index) + " has " +
                std::to_string(frame.channels()) + " channels")
        .file(file.string());
  if (bgr.size() != size) cv::resize(bgr, bgr, size, 0, 0, cv::INTER_AREA);
  return bgr.isContinuous() ? bgr : bgr.clone();
}

}  // namespace

VideoEncoder::VideoEncoder(fs::path file, double fps) : file_(std::move(file)), fps_(fps) {
  if (file_.empty()) throw usage_error("the video file name is empty", "video_file");
  if (!(fps_ > 0 && fps_ <= 1000)) throw usage_error("video fps must be in (0, 1000]", "video_fps");
}

VideoEncoder::~VideoEncoder() {
  if (!committed_) discard();
}

void VideoEncoder::discard() noexcept {
  if (socket_ >= 0) ::close(socket_);  // ffmpeg sees the end of its input and exits
  socket_ = -1;
  if (pid_ > 0) {
    int status = 0;
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
  }
  pid_ = -1;
  if (errors_) std::fclose(errors_);
  errors_ = nullptr;
  output_.reset();  // removes the temporary
}

void VideoEncoder::fail(const std::string& message) {
  discard();
  throw Error(message).file(file_.string());
}

void VideoEncoder::start(cv::Size size) {
  if (size.width < 2 || size.height < 2) fail("video frames must be at least 2×2 pixels");
  size_ = size;
  // ffmpeg opens the writer's temporary by name and overwrites it in place (same inode), so
  // commit() syncs and renames what ffmpeg wrote.
  try {
    output_ = std::make_unique<AtomicFileWriter>(file_);
  } catch (const Error& e) {
    fail("cannot create the video file: " + e.message());
  }
  errors_ = std::tmpfile();
  int sockets[2] = {-1, -1};
  if (!errors_ || ::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sockets) != 0)
    fail(std::string("cannot start ffmpeg: ") + std::strerror(errno));
  socket_ = sockets[1];

  char fps_text[32];
  std::snprintf(fps_text, sizeof(fps_text), "%g", fps_);
  const std::string size_text = std::to_string(size.width) + "x" + std::to_string(size.height);
  std::vector<std::string> arguments = {
      "ffmpeg", "-hide_banner", "-loglevel", "error", "-y", "-f", "rawvideo", "-pix_fmt", "bgr24",
      "-s", size_text, "-r", fps_text, "-i", "pipe:0", "-an",
      // yuv420p needs even dimensions.
      "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-c:v", "libx264", "-preset", "veryfast", "-crf",
      "23", "-pix_fmt", "yuv420p", "-movflags", "+faststart", "-f", "mp4",
      output_->temporary_path().string()};
  std::vector<char*> argv;
  for (std::string& a : arguments) argv.push_back(a.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, sockets[0], STDIN_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, fileno(errors_), STDERR_FILENO);
  pid_t pid = -1;
  const int spawned = ::posix_spawnp(&pid, "ffmpeg", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(sockets[0]);
  if (spawned != 0)
    fail(spawned == ENOENT
             ? "cannot write the video: ffmpeg is not on PATH (tools/setup.sh installs it)"
             : std::string("cannot start ffmpeg: ") + std::strerror(spawned));
  pid_ = pid;
}

void VideoEncoder::add(const cv::Mat& frame) {
  if (committed_) throw Error("the video is already committed").file(file_.string());
  if (frames_ == 0 && pid_ < 0) start(frame.size());
  cv::Mat bgr;
  try {
    bgr = to_bgr(frame, size_, static_cast<std::size_t>(frames_), file_);
  } catch (...) {
    discard();
    throw;
  }
  const auto* data = bgr.ptr<unsigned char>();
  std::size_t left = bgr.total() * bgr.elemSize();
  while (left > 0) {
    const ssize_t n = ::send(socket_, data, left, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {  // ffmpeg stopped reading: its stderr says why
      ::close(socket_);
      socket_ = -1;
      int status = 0;
      while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
      }
      pid_ = -1;
      const std::string reason = last_line(errors_);
      fail("ffmpeg stopped reading frames" + (reason.empty() ? std::string() : ": " + reason));
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  ++frames_;
}

void VideoEncoder::commit() {
  if (committed_) return;
  if (frames_ == 0) fail("no video frames to write (the run kept none)");
  ::close(socket_);
  socket_ = -1;
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    const std::string reason = last_line(errors_);
    fail("ffmpeg could not write the video" + (reason.empty() ? std::string() : ": " + reason));
  }
  try {
    output_->commit();
  } catch (const Error& e) {
    fail("cannot move the video into place: " + e.message());
  }
  output_.reset();
  std::fclose(errors_);
  errors_ = nullptr;
  committed_ = true;
}

void write_video(const std::vector<cv::Mat>& frames, double fps, const fs::path& file) {
  VideoEncoder video(file, fps);
  if (frames.empty())
    throw Error("no video frames to write (the run kept none)").file(file.string());
  for (const cv::Mat& frame : frames) video.add(frame);
  video.commit();
}

void write_video(const ScenarioResult& result, const fs::path& file) {
  write_video(result.video_frames, result.video_fps, file);
}

}  // namespace icub::scenarios
