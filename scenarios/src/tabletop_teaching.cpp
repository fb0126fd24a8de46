#include "scenarios/tabletop_teaching.hpp"

#include <chrono>
#include <random>

#include "common/error.hpp"
#include "recognition/pipeline.hpp"
#include "sim/camera_renderer.hpp"
#include "sim/image_crop.hpp"
#include "sim/scene_spec.hpp"
#include "sim/world.hpp"

namespace icub::scenarios {
namespace {

using Clock = std::chrono::steady_clock;

double elapsed_ms(Clock::time_point since) {
  return std::chrono::duration<double, std::milli>(Clock::now() - since).count();
}

// Where the robot looks for an object: a little above its frame origin (the centre of its bottom
// face), so that the object fills the middle of the crop.
Eigen::Vector3d object_centre(const sim::World& world, const std::string& object) {
  return world.object_pose(object).position + Eigen::Vector3d(0, 0, 0.04);
}

// Renders one view of `object`: turn it, fixate a jittered point near it, crop the eye's centre.
cv::Mat render_view(sim::World& world, sim::CameraRenderer& renderer, const std::string& object,
                    const sim::Pose& resting_pose, const TabletopTeachingOptions& options,
                    std::mt19937_64& random, double* render_ms) {
  std::uniform_real_distribution<double> jitter(-options.gaze_jitter_m, options.gaze_jitter_m);
  std::uniform_real_distribution<double> turn(-options.max_turn_rad, options.max_turn_rad);
  std::bernoulli_distribution left_eye(0.5);

  sim::Pose turned = resting_pose;
  turned.rotation =
      Eigen::AngleAxisd(turn(random), Eigen::Vector3d::UnitZ()) * resting_pose.rotation;
  world.set_object_pose(object, turned);
  world.forward();
  const Eigen::Vector3d target = object_centre(world, object) +
                                 Eigen::Vector3d(jitter(random), jitter(random), jitter(random));
  world.set_eyes_fixating(target);
  world.forward();

  const auto start = Clock::now();
  const sim::CameraImage frame =
      renderer.render(left_eye(random) ? "left_eye" : "right_eye", sim::RenderRequest{});
  *render_ms += elapsed_ms(start);
  const sim::ImageBox centre{frame.rgb.cols / 2.0, frame.rgb.rows / 2.0, 0.0, 0.0};
  return sim::crop_square(frame.rgb, centre,
                          sim::default_crop_side(sim::CropMode::human, frame.rgb.size()))
      .image;
}

}  // namespace

void TabletopTeachingOptions::check() const {
  if (train_views < 2) throw usage_error("must be at least 2", "train_views");
  if (test_views < 1) throw usage_error("must be at least 1", "test_views");
  if (gaze_jitter_m < 0 || gaze_jitter_m > 0.1) {
    throw usage_error("must be in [0, 0.1] m", "gaze_jitter_m");
  }
  if (max_turn_rad < 0 || max_turn_rad > 3.2) {
    throw usage_error("must be in [0, 3.2] rad", "max_turn_rad");
  }
  if (dictionary_size < 2) throw usage_error("must be at least 2", "dictionary_size");
}

TabletopTeachingResult run_tabletop_teaching(const TabletopTeachingOptions& options,
                                             const TeachingProgress& progress) {
  options.check();
  const std::string scene_path =
      options.scene_path.empty() ? sim::default_scene_path() : options.scene_path;
  sim::World world(sim::load_scene_spec(scene_path));
  world.step_for(0.5);  // let the objects settle on the table
  sim::CameraRenderer renderer(world);

  TabletopTeachingResult result;
  result.simulated_seconds = world.time();
  result.gl_renderer = renderer.gl_renderer();
  result.objects = world.object_names();
  if (result.objects.size() < 2) {
    throw Error("the table-top teaching needs at least two objects in the scene").file(scene_path);
  }
  std::vector<sim::Pose> resting;
  for (const auto& object : result.objects) resting.push_back(world.object_pose(object));

  // Disjoint random streams for the training and the test views.
  std::mt19937_64 train_random(options.seed);
  std::mt19937_64 test_random(options.seed ^ 0x9e3779b97f4a7c15ULL);
  std::vector<cv::Mat> train_images, test_images;
  std::vector<int> train_labels, test_labels;
  double render_ms = 0;
  const int views_per_object = options.train_views + options.test_views;
  const int total_views = views_per_object * static_cast<int>(result.objects.size());
  for (size_t label = 0; label < result.objects.size(); ++label) {
    const std::string& object = result.objects[label];
    for (int view = 0; view < views_per_object; ++view) {
      const bool training = view < options.train_views;
      cv::Mat crop = render_view(world, renderer, object, resting[label], options,
                                 training ? train_random : test_random, &render_ms);
      (training ? train_images : test_images).push_back(crop);
      (training ? train_labels : test_labels).push_back(static_cast<int>(label));
      if (progress) {
        progress("rendering views", static_cast<int>(label) * views_per_object + view + 1,
                 total_views);
      }
    }
    world.set_object_pose(object, resting[label]);  // put it back before the next object
  }
  world.forward();
  result.render_ms_per_view = render_ms / total_views;
  result.train_crops = static_cast<int>(train_images.size());

  recognition::PipelineOptions pipeline_options;
  pipeline_options.dictionary.size = options.dictionary_size;
  pipeline_options.dictionary.seed = options.seed;
  recognition::Pipeline pipeline(pipeline_options);
  auto start = Clock::now();
  pipeline.fit(train_images, train_labels, result.objects,
               [&](const std::string& what, std::size_t done, std::size_t total) {
                 if (progress) progress(what, static_cast<int>(done), static_cast<int>(total));
               });
  result.train_ms = elapsed_ms(start);

  start = Clock::now();
  const std::vector<recognition::Prediction> predictions = pipeline.predict_all(test_images);
  result.predict_ms_per_crop = elapsed_ms(start) / static_cast<double>(test_images.size());
  std::map<std::string, int> correct, shown;
  int all_correct = 0;
  for (size_t i = 0; i < predictions.size(); ++i) {
    const std::string& truth = result.objects[test_labels[i]];
    const bool right = predictions[i].label == test_labels[i];
    all_correct += right;
    correct[truth] += right;
    shown[truth] += 1;
    result.test_crops.push_back({test_images[i], truth, predictions[i].name});
  }
  result.accuracy = static_cast<double>(all_correct) / static_cast<double>(predictions.size());
  for (const auto& [object, count] : shown) {
    result.per_object_accuracy[object] = static_cast<double>(correct[object]) / count;
  }
  return result;
}

}  // namespace icub::scenarios
