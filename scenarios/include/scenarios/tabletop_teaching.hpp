// Table-top teaching — the shortest honest path through the whole twin, run by `icub-twin demo`
// until the scenario runner (issue 7) lands.
//
// The iCub sits at the default table (models/scenes/tabletop.yaml). For every object, as if a
// teacher named it, the robot looks at it from several viewpoints: the head and eyes fixate a
// point jittered around the object (World::set_eyes_fixating), the teacher turns the object about
// its vertical axis, and the left or right eye's frame is cropped around the image centre — where
// the fixated object is — at the real app's human-mode side (80 px at 320×240, FACTS §2). The
// training views and the test views come from disjoint random streams (the test views use other
// jitters, turns and eyes). The recognition pipeline (dense SIFT → BCE → max pooling → linear
// SVM, with a small dictionary learned on the training crops) is trained on the training crops and
// asked to name every test crop.
//
// What is NOT here yet (issue 7): candidates found in the images, voting over frames, actions.
// The crops come from fixating the object's known position, i.e. from the kinematics.
//
//   TabletopTeachingOptions options;            // 12 training and 8 test views per object
//   TabletopTeachingResult r = run_tabletop_teaching(options, progress);
//   r.accuracy, r.per_object_accuracy, r.test_crops (for a contact sheet)
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace icub::scenarios {

struct TabletopTeachingOptions {
  std::string scene_path;        // empty: the default table-top scene
  int train_views = 12;          // viewpoints per object for training
  int test_views = 8;            // viewpoints per object for testing
  double gaze_jitter_m = 0.025;  // fixation point jitter around the object centre, per axis (m)
  double max_turn_rad = 0.6;     // the teacher turns the object by up to this about +z (rad)
  int dictionary_size = 256;     // K of the k-means dictionary learned on the training crops
  std::uint64_t seed = 7;        // every random choice (jitters, turns, eyes, k-means)
  void check() const;            // throws icub::Error naming the bad field
};

struct ViewCrop {
  cv::Mat image;          // BGR crop
  std::string truth;      // object shown
  std::string predicted;  // what the pipeline said
};

struct TabletopTeachingResult {
  std::vector<std::string> objects;  // scene names, the class labels
  double accuracy = 0;               // over all test crops, in [0, 1]
  std::map<std::string, double> per_object_accuracy;
  std::vector<ViewCrop> test_crops;
  int train_crops = 0;
  double simulated_seconds = 0;   // physics time stepped while the objects settled
  double render_ms_per_view = 0;  // mean wall time to render one eye frame
  double train_ms = 0;            // wall time of the pipeline fit (dictionary + SVMs)
  double predict_ms_per_crop = 0;
  std::string gl_renderer;
};

// Progress of long work: (what, done, total).
using TeachingProgress = std::function<void(const std::string&, int, int)>;

TabletopTeachingResult run_tabletop_teaching(const TabletopTeachingOptions& options,
                                             const TeachingProgress& progress = {});

}  // namespace icub::scenarios
