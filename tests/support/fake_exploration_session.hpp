// A deterministic stand-in for the twin's exploration sessions, for generator tests that must not
// start MuJoCo or a GL context.
#pragma once

#include <atomic>
#include <memory>
#include <opencv2/core.hpp>

#include "common/error.hpp"
#include "datasets/dataset_generator.hpp"
#include "perception/image_crop.hpp"
#include "sim/objects/object_catalogue.hpp"

namespace icub::datasets::testing_support {

// A deterministic stand-in for the twin's sessions: noise images from the seed, a true box
// moving across the image; the detected box equals it on even frames and is shifted by 3/4 of
// its width on odd ones (IoU 1 and 1/7, so exactly half the human frames reach 0.5); in robot
// mode every 4th box misses the object's centre (3/4 contain it).
class FakeSession : public sim::ExplorationSession {
 public:
  FakeSession(const PlannedSequence& s, int throw_at) : s_(s), throw_at_(throw_at) {}
  bool done() const override { return index_ >= s_.frames; }
  int frames_total() const override { return s_.frames; }
  sim::Frame next_frame() override {
    if (index_ == throw_at_) throw Error("simulated kill at frame " + std::to_string(index_));
    sim::Frame f;
    f.index = index_;
    f.t = index_ / s_.outputs.frame_rate;
    f.mode = s_.key.mode;
    f.object = s_.object;
    const cv::Size size(s_.outputs.width, s_.outputs.height);
    cv::RNG rng(s_.seed + std::uint64_t(index_));
    f.rgb.create(size, CV_8UC3);
    rng.fill(f.rgb, cv::RNG::UNIFORM, 0, 256);
    if (s_.outputs.right_eye) {
      f.right_rgb.create(size, CV_8UC3);
      rng.fill(f.right_rgb, cv::RNG::UNIFORM, 0, 256);
    }
    const perception::ImageBox truth{4.0 + index_, 6.0, 16.0, 16.0};
    f.box_true = truth;
    perception::ImageBox detected = truth;
    if (s_.key.mode == sim::ExplorationMode::human && index_ % 2 == 1) detected.x += 12.0;
    if (s_.key.mode == sim::ExplorationMode::robot && index_ % 4 == 3) detected.x += 20.0;
    f.box_detected = detected;
    f.object_centre_px = truth.centre();
    f.visible_fraction = 0.9;
    if (s_.outputs.depth) f.depth = cv::Mat(size, CV_32F, cv::Scalar(0.5));
    f.world_from_object.translation() = Eigen::Vector3d(0.4, 0.0, 0.9);
    f.segmentation = cv::Mat::zeros(size, CV_32S);
    f.segmentation(cv::Rect(int(truth.x), int(truth.y), 16, 16))
        .setTo(sim::ObjectCatalogue::builtin().get(s_.object).id);
    const perception::ImageCrop crop = perception::crop_square(f.rgb, detected, 24);
    f.crop = crop.image;
    f.crop_window = perception::ImageBox{double(crop.window.x), double(crop.window.y),
                                         double(crop.window.width), double(crop.window.height)};
    f.joints = {{"neck_pitch", 0.01 * index_}, {"eyes_tilt", -0.2}};
    f.world_from_camera.translation() = Eigen::Vector3d(0.1, 0.0, 0.5 + 0.001 * index_);
    ++index_;
    return f;
  }

 private:
  PlannedSequence s_;
  int throw_at_;
  int index_ = 0;
};

// Makes fake sessions; the `kill_sequence`-th session created (0-based) throws at frame 1.
struct FakeFactory {
  int kill_sequence = -1;
  std::shared_ptr<std::atomic<int>> created = std::make_shared<std::atomic<int>>(0);
  SessionFactory factory() const {
    return [*this](const PlannedSequence& s) {
      const int n = created->fetch_add(1);
      return std::make_unique<FakeSession>(s, n == kill_sequence ? 1 : -1);
    };
  }
};

}  // namespace icub::datasets::testing_support
