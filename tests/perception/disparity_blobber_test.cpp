// DisparityBlobber on ray-cast stereo pairs: two verging pinhole eyes 0.068 m apart look at a
// textured card in front of a textured wall; the card's true box in each eye is known exactly.
#include "perception/disparity_blobber.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>

#include "common/error.hpp"

namespace icub::perception {
namespace {

constexpr double kBaseline = 0.068;  // the iCub's eyes (docs/robot.md#eye-cameras)

struct Card {
  Eigen::Vector3d centre{0.0, 0.0, 0.4};  // world, metres (world = head frame, z forward)
  double half_width = 0.05, half_height = 0.07;
};

// A value-noise texture on world coordinates: cells of 6 mm with hashed grey levels.
std::uint8_t texture(double a, double b, std::uint64_t salt) {
  const auto i = static_cast<std::int64_t>(std::floor(a / 0.006));
  const auto j = static_cast<std::int64_t>(std::floor(b / 0.006));
  std::uint64_t z =
      std::uint64_t(i) * 0x9e3779b97f4a7c15ull ^ std::uint64_t(j) * 0xbf58476d1ce4e5b9ull ^ salt;
  z = (z ^ (z >> 31)) * 0x94d049bb133111ebull;
  return static_cast<std::uint8_t>(40 + (z >> 56) % 180);
}

Eigen::Matrix3d intrinsics(int width, int height) {
  const double f = 219.0 * width / 320.0;  // a real iCub eye's focal length, scaled
  Eigen::Matrix3d K;
  K << f, 0.0, width / 2.0, 0.0, f, height / 2.0, 0.0, 0.0, 1.0;
  return K;
}

// An eye at x = ±B/2 turned inwards by half the vergence (about the vertical axis).
Eigen::Isometry3d eye_pose(double side, double vergence) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(side * kBaseline / 2.0, 0.0, 0.0);
  pose.linear() =
      Eigen::AngleAxisd(-side * vergence / 2.0, Eigen::Vector3d::UnitY()).toRotationMatrix();
  return pose;
}

struct Render {
  cv::Mat image;
  std::optional<ImageBox> card_box;
};

// Ray-casts the card (plane z = card.z) and a wall at wall_z. Pixel (u, v) is sampled at its
// centre (u + 0.5, v + 0.5) in the image_box.hpp convention.
Render render(const Eigen::Isometry3d& world_from_eye, const Eigen::Matrix3d& K, int width,
              int height, const Card& card, double wall_z) {
  Render out;
  out.image.create(height, width, CV_8UC3);
  const Eigen::Matrix3d K_inv = K.inverse();
  int x0 = width, y0 = height, x1 = -1, y1 = -1;
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      const Eigen::Vector3d ray =
          world_from_eye.linear() * (K_inv * Eigen::Vector3d(u + 0.5, v + 0.5, 1.0));
      const Eigen::Vector3d o = world_from_eye.translation();
      std::uint8_t g = 0;
      const double t_card = (card.centre.z() - o.z()) / ray.z();
      const Eigen::Vector3d p = o + t_card * ray;
      if (t_card > 0 && std::abs(p.x() - card.centre.x()) <= card.half_width &&
          std::abs(p.y() - card.centre.y()) <= card.half_height) {
        g = texture(p.x(), p.y(), 7);
        x0 = std::min(x0, u), y0 = std::min(y0, v), x1 = std::max(x1, u), y1 = std::max(y1, v);
      } else {
        const Eigen::Vector3d w = o + ((wall_z - o.z()) / ray.z()) * ray;
        g = texture(w.x(), w.y(), 99);
      }
      out.image.at<cv::Vec3b>(v, u) = cv::Vec3b(g, g, g);
    }
  }
  if (x1 >= 0)
    out.card_box = ImageBox{double(x0), double(y0), double(x1 - x0 + 1), double(y1 - y0 + 1)};
  return out;
}

struct Scene {
  StereoPair pair;
  ImageBox left_truth, right_truth;
};

Scene scene(int width, int height, const Card& card, double vergence, double wall_z = 1.6) {
  Scene s;
  s.pair.K_left = s.pair.K_right = intrinsics(width, height);
  s.pair.world_from_left = eye_pose(-1.0, vergence);
  s.pair.world_from_right = eye_pose(1.0, vergence);
  const Render left = render(s.pair.world_from_left, s.pair.K_left, width, height, card, wall_z);
  const Render right = render(s.pair.world_from_right, s.pair.K_right, width, height, card, wall_z);
  s.pair.left = left.image;
  s.pair.right = right.image;
  if (left.card_box) s.left_truth = *left.card_box;
  if (right.card_box) s.right_truth = *right.card_box;
  return s;
}

// Vergence that fixates a point at `distance` straight ahead.
double vergence_for(double distance) {
  return 2.0 * std::atan(kBaseline / 2.0 / distance);
}

TEST(DisparityBlobber, FindsTheNearCardAndItsDepthInBothEyes) {
  const Card card;
  const Scene s = scene(320, 240, card, vergence_for(0.4));
  DisparityBlobber blobber;
  const std::optional<DisparityBlob> blob = blobber.detect(s.pair);
  ASSERT_TRUE(blob.has_value());
  EXPECT_GT(iou(blob->box, s.left_truth), 0.8);
  EXPECT_GT(iou(blob->right_box, s.right_truth), 0.75);
  EXPECT_NEAR(blob->depth_m, 0.4, 0.02);
  EXPECT_TRUE(blob->box.contains(blob->centroid));
  // Most of the card's pixels: matching leaves holes where a window is not unique.
  EXPECT_GT(double(blob->pixels), 0.6 * s.left_truth.area());
  EXPECT_LT(double(blob->pixels), 1.2 * s.left_truth.area());
}

TEST(DisparityBlobber, AtTwiceTheWorkingSizeReportsDoubledWholeValues) {
  Card card;
  card.centre = {0.03, -0.02, 0.45};
  const Scene s = scene(640, 480, card, vergence_for(0.6));
  DisparityBlobber blobber;
  const std::optional<DisparityBlob> blob = blobber.detect(s.pair);
  ASSERT_TRUE(blob.has_value());
  EXPECT_GT(iou(blob->box, s.left_truth), 0.75);
  for (const double v : {blob->box.x, blob->box.y, blob->box.width, blob->box.height,
                         blob->centroid.x, blob->centroid.y})
    EXPECT_EQ(std::fmod(v, 2.0), 0.0) << v;
  EXPECT_EQ(blob->pixels % 4, 0);
  // The right eye sees the card further left (positive disparity in the rectified pair).
  EXPECT_LT(blob->right_centroid.x, blob->centroid.x + 1.0);
}

// The depth map in the left eye's own pixels (the motion detector's depth gate): the card's
// depth inside its box, the wall's (1.6 m) well outside it, at the input size.
TEST(DisparityBlobber, TheLeftEyeDepthMapShowsTheCardAndTheWall) {
  Card card;
  card.centre = {0.03, -0.02, 0.45};
  const Scene s = scene(640, 480, card, vergence_for(0.6));
  DisparityBlobber blobber;
  ASSERT_TRUE(blobber.detect(s.pair).has_value());
  const cv::Mat& depth = blobber.last_left_depth();
  ASSERT_EQ(depth.size(), s.pair.left.size());
  ASSERT_EQ(depth.type(), CV_32F);
  auto median_in = [&](const cv::Rect& r) {
    std::vector<float> values;
    for (int y = r.y; y < r.y + r.height; ++y)
      for (int x = r.x; x < r.x + r.width; ++x)
        if (depth.at<float>(y, x) > 0.0f) values.push_back(depth.at<float>(y, x));
    if (values.empty()) return 0.0f;
    std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
    return values[values.size() / 2];
  };
  const ImageBox& t = s.left_truth;
  const cv::Rect inner(int(t.x + 0.25 * t.width), int(t.y + 0.25 * t.height), int(0.5 * t.width),
                       int(0.5 * t.height));
  EXPECT_NEAR(median_in(inner), 0.45, 0.02);
  const cv::Rect corner(10, 10, 60, 60);  // wall, far from the card
  EXPECT_NEAR(median_in(corner), 1.6, 0.08);
}

TEST(DisparityBlobber, NeedsNoMotionBetweenFrames) {
  // The same pair twice: depth needs no change between frames, unlike a motion detector.
  const Scene s = scene(320, 240, Card{}, vergence_for(0.4));
  DisparityBlobber blobber;
  const auto first = blobber.detect(s.pair);
  const auto second = blobber.detect(s.pair);
  ASSERT_TRUE(first && second);
  EXPECT_EQ(first->box, second->box);
}

TEST(DisparityBlobber, NothingNearerThanTheMaximumDepthIsNoBlob) {
  Card card;
  card.centre.z() = 3.0;  // beyond max_depth_m (2.5 m), in front of a wall at 3.5 m
  const Scene s = scene(320, 240, card, 0.0, 3.5);
  DisparityBlobber blobber;
  EXPECT_FALSE(blobber.detect(s.pair).has_value());
}

TEST(DisparityBlobber, RefusesMismatchedAndUnscalableImages) {
  const Scene s = scene(320, 240, Card{}, vergence_for(0.4));
  DisparityBlobber blobber;
  StereoPair bad = s.pair;
  bad.right = cv::Mat(120, 160, CV_8UC3, cv::Scalar::all(0));
  EXPECT_THROW(blobber.detect(bad), Error);
  bad = s.pair;
  bad.left = bad.right = cv::Mat(250, 330, CV_8UC3, cv::Scalar::all(0));
  try {
    blobber.detect(bad);
    FAIL() << "330×250 is not a multiple of 320×240";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("330×250"), std::string::npos) << e.what();
  }
  bad = s.pair;
  std::swap(bad.world_from_left, bad.world_from_right);
  EXPECT_THROW(blobber.detect(bad), Error);
  DisparityBlobberOptions options;
  options.num_disparities = 40;
  EXPECT_THROW(DisparityBlobber{options}, Error);
}

}  // namespace
}  // namespace icub::perception
