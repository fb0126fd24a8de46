// The depth cue in human mode: the gaze and the box follow the closest blob of the two eyes'
// disparity map, as the iCubWorld Transformations acquisition did. On every transformation, and
// on ROT2D above all (an object turning in place does not move, so a motion detector loses it),
// the blob's box must overlap the true box (IoU ≥ 0.5) on ≥ 85% of the frames with a blob (the
// frames a released tree writes); the frames without one are counted and bounded too.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "sim/exploration/exploration_session.hpp"

namespace icub::sim {
namespace {

struct CueFigures {
  int frames = 0, with_blob = 0, overlapping = 0, motion_overlapping = 0, motion_with_box = 0;
  double fraction() const { return with_blob > 0 ? double(overlapping) / with_blob : 0.0; }
};

HumanSessionOptions transformation_session(const std::string& object, Transformation t,
                                           std::uint64_t seed, TrackingCue cue) {
  HumanSessionOptions options;
  options.common.object = object;
  options.common.seed = seed;
  options.common.duration_s = 8.0;
  options.common.outputs.width = 640;
  options.common.outputs.height = 480;
  options.common.outputs.frame_rate = 10.0;
  options.common.day.clutter_objects = 0;  // keeps the scene build short
  options.transformation = t;
  options.cue = cue;
  return options;
}

CueFigures run_depth(const std::string& object, Transformation t, std::uint64_t seed) {
  CueFigures figures;
  auto session = make_human_session(transformation_session(object, t, seed, TrackingCue::depth));
  while (!session->done()) {
    const Frame f = session->next_frame();
    ++figures.frames;
    EXPECT_TRUE(f.right_rgb.empty()) << "the right eye was not asked for";
    if (!f.box_detected) {
      EXPECT_FALSE(f.blob_centroid.has_value());
      continue;
    }
    ++figures.with_blob;
    if (f.iou >= 0.5) ++figures.overlapping;
    EXPECT_TRUE(f.blob_centroid && f.right_box_detected && f.right_blob_centroid);
    EXPECT_EQ(f.blob_pixels % 4, 0) << "640×480 is the 320×240 tracker's values doubled";
  }
  return figures;
}

class DepthTracking : public ::testing::TestWithParam<Transformation> {};

TEST_P(DepthTracking, TheClosestBlobIsTheObjectOnMostWrittenFrames) {
  CueFigures total;
  for (const auto& [object, seed] :
       std::vector<std::pair<std::string, std::uint64_t>>{{"mug_2", 3}, {"book_1", 5}}) {
    const CueFigures f = run_depth(object, GetParam(), seed);
    std::printf("%s %s: %d frames, %d with a blob, %d of them IoU >= 0.5 (%.1f%%)\n",
                std::string(transformation_name(GetParam())).c_str(), object.c_str(), f.frames,
                f.with_blob, f.overlapping, 100.0 * f.fraction());
    total.frames += f.frames;
    total.with_blob += f.with_blob;
    total.overlapping += f.overlapping;
  }
  EXPECT_GE(total.fraction(), 0.85);
  // Frames without a blob are not written; a few at the start (the gaze is still turning).
  EXPECT_GE(total.with_blob, 0.9 * total.frames);
}

INSTANTIATE_TEST_SUITE_P(EveryTransformation, DepthTracking,
                         ::testing::Values(Transformation::rot2d, Transformation::rot3d,
                                           Transformation::scale, Transformation::transl,
                                           Transformation::mix),
                         [](const auto& info) {
                           return std::string(transformation_name(info.param));
                         });

}  // namespace
}  // namespace icub::sim
