#include "scenarios/tabletop_session.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "common/error.hpp"
#include "perception/image_crop.hpp"
#include "perception/tabletop_candidates.hpp"
#include "sim/control/gaze_controller.hpp"
#include "sim/model/scene_spec.hpp"
#include "sim/objects/object_catalogue.hpp"
#include "sim/runtime/camera_renderer.hpp"
#include "sim/runtime/world.hpp"
#include "tabletop/tabletop_actions.hpp"

namespace icub::scenarios {
namespace {

constexpr const char* kEye = "left_eye";
constexpr double kSameObject = 0.05;  // candidates of two views closer than this are one (m)

sim::SceneSpec load_spec(const TabletopSessionOptions& options) {
  sim::SceneSpec spec = sim::load_scene_spec(options.scene_path.empty() ? sim::default_scene_path()
                                                                        : options.scene_path);
  if (options.max_objects > 0 && static_cast<int>(spec.objects.size()) > options.max_objects)
    spec.objects.resize(options.max_objects);
  if (spec.objects.size() < 1) throw Error("the table-top session needs objects").field("objects");
  spec.robot.camera_width = options.width;
  spec.robot.camera_height = options.height;
  spec.variation.seed = static_cast<unsigned>(options.seed);
  spec.variation.object_position =
      std::max(spec.variation.object_position, options.position_jitter);
  spec.variation.object_yaw = std::max(spec.variation.object_yaw, options.yaw_jitter);
  return spec;
}

sim::BuiltScene build(const TabletopSessionOptions& options) {
  sim::BuiltScene scene = sim::build_scene(load_spec(options), {});
  if (options.grasp_weld) scene.fragment.append(weld_fragments(scene));
  return scene;
}

TabletopActorOptions actor_options(const TabletopSessionOptions& options) {
  TabletopActorOptions actor;
  actor.grasp_weld = options.grasp_weld;
  return actor;
}

// The box of a world box's corners projected into an image, clipped to the image.
perception::ImageBox project_bounds(const sim::CameraImage& image,
                                    const Eigen::AlignedBox3d& bounds) {
  double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector2d p =
        image.project(bounds.corner(static_cast<Eigen::AlignedBox3d::CornerType>(corner)));
    x0 = std::min(x0, p.x()), y0 = std::min(y0, p.y());
    x1 = std::max(x1, p.x()), y1 = std::max(y1, p.y());
  }
  x0 = std::clamp(x0, 0.0, static_cast<double>(image.rgb.cols));
  x1 = std::clamp(x1, 0.0, static_cast<double>(image.rgb.cols));
  y0 = std::clamp(y0, 0.0, static_cast<double>(image.rgb.rows));
  y1 = std::clamp(y1, 0.0, static_cast<double>(image.rgb.rows));
  return {x0, y0, x1 - x0, y1 - y0};
}

// The object's centre from the visible points' box: the camera sees the front (and top) of an
// object, so the box's centre lies short of the true centre along the view, by about half the
// part of the object's width the box misses in depth (half a radius for an upright cylinder).
Eigen::Vector3d estimate_centre(const Eigen::AlignedBox3d& bounds, const Eigen::Vector3d& eye,
                                double table_height) {
  Eigen::Vector3d centre = bounds.center();
  centre.z() = 0.5 * (table_height + bounds.max().z());
  Eigen::Vector2d view(centre.x() - eye.x(), centre.y() - eye.y());
  view.normalize();
  const Eigen::Vector3d size = bounds.sizes();
  const double depth = std::abs(view.x()) * size.x() + std::abs(view.y()) * size.y();
  const double lateral = std::abs(view.y()) * size.x() + std::abs(view.x()) * size.y();
  const double shift = 0.5 * std::max(0.0, lateral - depth);
  centre.x() += shift * view.x();
  centre.y() += shift * view.y();
  return centre;
}

}  // namespace

void TabletopSessionOptions::check() const {
  if (width < 64 || height < 48) throw usage_error("must be at least 64×48", "width");
  if (crop_side < 8 || crop_side > std::min(width, height))
    throw usage_error("must be in [8, min(width, height)]", "crop_side");
  if (max_objects < 0) throw usage_error("must be >= 0", "max_objects");
  if (position_jitter < 0 || position_jitter > 0.05)
    throw usage_error("must be in [0, 0.05] m", "position_jitter");
  if (yaw_jitter < 0 || yaw_jitter > 3.2)
    throw usage_error("must be in [0, 3.2] rad", "yaw_jitter");
}

std::string_view action_name(Action action) {
  switch (action) {
    case Action::point:
      return "point";
    case Action::touch:
      return "touch";
    case Action::push:
      return "push";
    case Action::grasp:
      return "grasp";
  }
  return "?";
}

Action parse_action(std::string_view name) {
  for (Action a : {Action::point, Action::touch, Action::push, Action::grasp})
    if (action_name(a) == name) return a;
  throw usage_error("unknown action '" + std::string(name) + "' (point, touch, push, grasp)",
                    "action");
}

struct TabletopSession::Impl {
  explicit Impl(const TabletopSessionOptions& o)
      : options(o),
        world(build(o)),
        renderer(world),
        gaze(world.model(), *world.robot()),
        actor(world, actor_options(o)) {
    finder.seed = o.seed;
    world.step_for(0.5);  // let the objects settle on the table
    for (int body = 0; body < world.model().nbody; ++body) {
      const int id = world.segmentation_id_of_body(body);
      if (id >= sim::segmentation_id::first_object) object_of_id[id] = world.entity_of_body(body);
    }
  }

  // Fixates `point` with the gaze controller and waits until the head has settled.
  void fixate(const Eigen::Vector3d& point) {
    gaze.look_at(world.data(), point, world.time());
    const double t0 = world.time();
    while (!gaze.motion_done(world.time()) && world.time() < t0 + 3.0) {
      gaze.update(world.model(), world.data(), world.time());
      world.step();
    }
    const double settle = world.time() + 0.15;
    while (world.time() < settle) {
      gaze.update(world.model(), world.data(), world.time());
      world.step();
    }
    world.forward();
  }

  // The scene object that covers most of the blob in the segmentation (scoring only).
  std::string true_object(const sim::CameraImage& image, const cv::Mat& labels, int label) const {
    std::map<int, int> count;
    int total = 0;
    for (int r = 0; r < labels.rows; ++r)
      for (int c = 0; c < labels.cols; ++c)
        if (labels.at<int>(r, c) == label) ++count[image.segmentation.at<int>(r, c)], ++total;
    int best = -1, best_count = 0;
    for (const auto& [id, n] : count)
      if (id >= sim::segmentation_id::first_object && n > best_count) best = id, best_count = n;
    if (best < 0 || best_count * 3 < total) return "";
    const auto it = object_of_id.find(best);
    return it == object_of_id.end() ? "" : it->second;
  }

  void forget_candidates() {  // the table changed: the last overview's candidates are stale
    candidates.clear();
    candidate_labels.clear();
  }

  ActionTarget target_of(const Candidate& c) const {
    return {c.position, c.bounds.sizes(), table.offset};
  }

  TabletopSessionOptions options;
  sim::World world;
  sim::CameraRenderer renderer;
  sim::GazeController gaze;
  TabletopActor actor;
  perception::CandidateFinderOptions finder;
  perception::TablePlane table;
  sim::CameraImage overview;
  cv::Mat overview_labels;
  std::vector<Candidate> candidates;
  std::vector<int> candidate_labels;  // per candidate: its label in overview_labels (0: none)
  std::map<int, std::string> object_of_id;
};

TabletopSession::TabletopSession(const TabletopSessionOptions& options) {
  options.check();
  impl_ = std::make_unique<Impl>(options);
}

TabletopSession::~TabletopSession() = default;

std::vector<Candidate> TabletopSession::find_candidates() {
  Impl& s = *impl_;
  std::vector<Eigen::Vector3d> points = s.options.overview_points;
  if (points.empty()) {
    const sim::SceneSpec& spec = s.world.spec();
    points.push_back(spec.robot.look_at.value_or(
        Eigen::Vector3d(spec.table.position.x(), spec.table.position.y(), spec.table.height)));
  }
  sim::RenderRequest request;
  request.width = s.options.width;
  request.height = s.options.height;
  request.depth = true;
  request.segmentation = true;
  std::vector<std::pair<Candidate, int>> found;  // with its label in the overview (0: none)
  for (size_t view = 0; view < points.size(); ++view) {
    s.fixate(points[view]);
    sim::CameraImage image = s.renderer.render(kEye, request);
    const perception::TablePlane table =
        fit_table_plane(image.depth, image.K, image.world_from_camera, s.finder);
    const perception::CandidateBlobs blobs =
        find_candidate_blobs(image.depth, image.K, image.world_from_camera, table, s.finder);
    if (view == 0) {
      s.table = table;
      s.overview = image;
      s.overview_labels = blobs.labels;
    }
    const Eigen::Vector3d eye = image.world_from_camera.translation();
    for (size_t k = 0; k < blobs.blobs.size(); ++k) {
      const perception::CandidateBlob& blob = blobs.blobs[k];
      Candidate c;
      c.bounds = blob.bounds;
      c.position = estimate_centre(blob.bounds, eye, table.offset);
      const bool seen = view > 0 && std::any_of(found.begin(), found.end(), [&](const auto& f) {
                          const Eigen::Vector3d d = f.first.position - c.position;
                          return std::hypot(d.x(), d.y()) < kSameObject;
                        });
      if (seen) continue;
      c.box = view == 0 ? blob.box : project_bounds(s.overview, blob.bounds);
      c.pixels = blob.pixels;
      c.true_object = s.true_object(image, blobs.labels, static_cast<int>(k) + 1);
      found.emplace_back(c, view == 0 ? static_cast<int>(k) + 1 : 0);
    }
  }
  std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) {
    return a.first.box.centre().x < b.first.box.centre().x;
  });
  s.candidates.clear();
  s.candidate_labels.clear();
  for (auto& [c, label] : found) {
    c.id = static_cast<int>(s.candidates.size());
    s.candidates.push_back(c);
    s.candidate_labels.push_back(label);
  }
  return s.candidates;
}

View TabletopSession::look_at(const Candidate& candidate) {
  Impl& s = *impl_;
  s.fixate(candidate.position);
  sim::RenderRequest request;
  request.width = s.options.width;
  request.height = s.options.height;
  const sim::CameraImage image = s.renderer.render(kEye, request);
  View view;
  view.frame = image.rgb;
  view.box = project_bounds(image, candidate.bounds);
  view.crop = perception::crop_square(image.rgb, view.box, s.options.crop_side).image;
  view.time = image.time;
  return view;
}

ActionResult TabletopSession::act(Action action, const Candidate& candidate) {
  Impl& s = *impl_;
  std::vector<ActionTarget> others;
  for (const Candidate& c : s.candidates)
    if ((c.position - candidate.position).norm() > 1e-6) others.push_back(s.target_of(c));
  return s.actor.perform(action, s.target_of(candidate), others, candidate.true_object);
}

namespace {

constexpr double kTableMargin = 0.03;  // a placed object's centre stays this far inside the top (m)

void check_object(const sim::World& world, const std::string& object) {
  const auto names = world.object_names();
  if (std::find(names.begin(), names.end(), object) != names.end() && world.object(object).free)
    return;
  std::string known;
  for (const auto& name : names) known += (known.empty() ? "" : ", ") + name;
  throw usage_error("no movable scene object '" + object + "' (the scene has: " + known + ")",
                    "object");
}

}  // namespace

Eigen::AlignedBox2d TabletopSession::table_extent() const {
  const sim::TableSpec& table = impl_->world.spec().table;
  return {table.position - 0.5 * table.size, table.position + 0.5 * table.size};
}

void TabletopSession::place(const std::string& object, double x, double y) {
  Impl& s = *impl_;
  check_object(s.world, object);
  const Eigen::AlignedBox2d top = table_extent();
  const Eigen::Vector2d margin(kTableMargin, kTableMargin);
  const Eigen::AlignedBox2d inside(top.min() + margin, top.max() - margin);
  if (!s.world.spec().table.enabled || !inside.contains(Eigen::Vector2d(x, y))) {
    std::ostringstream text;
    text.precision(3);
    text << "(" << x << ", " << y << ") is off the table: x in [" << inside.min().x() << ", "
         << inside.max().x() << "], y in [" << inside.min().y() << ", " << inside.max().y()
         << "] m";
    throw usage_error(text.str(), "at");
  }
  const Eigen::Matrix3d R = s.world.object_pose(object).rotation.toRotationMatrix();
  sim::Pose pose;
  pose.position = {x, y, s.world.spec().table.height + 0.002};
  pose.rotation = Eigen::AngleAxisd(std::atan2(R(1, 0), R(0, 0)), Eigen::Vector3d::UnitZ());
  s.world.set_object_pose(object, pose);
  s.world.forward();
  s.world.step_for(0.5);  // let it settle
  s.forget_candidates();
}

void TabletopSession::remove(const std::string& object) {
  Impl& s = *impl_;
  check_object(s.world, object);
  const auto names = s.world.object_names();
  const auto index = std::find(names.begin(), names.end(), object) - names.begin();
  // On the floor behind the robot, out of the eyes' view, one parking place per object.
  sim::Pose pose;
  pose.position = {-1.2, -1.5 + 0.35 * static_cast<double>(index % 9), 0.002};
  s.world.set_object_pose(object, pose);
  s.world.forward();
  s.world.step_for(0.2);
  s.forget_candidates();
}

void TabletopSession::wait(double seconds) {
  impl_->world.step_for(seconds);
}

void TabletopSession::set_step_observer(std::function<void()> observer) {
  impl_->world.set_step_observer(std::move(observer));
}

TabletopSession::LiveImages TabletopSession::live_images(
    const std::vector<std::string>& labels, const std::optional<sim::LookAtCamera>& free_camera) {
  Impl& s = *impl_;
  sim::RenderRequest request;
  request.width = s.options.width;
  request.height = s.options.height;
  LiveImages live;
  live.time = s.world.time();
  cv::Mat* eyes[] = {&live.left, &live.right};
  const char* names[] = {"left_eye", "right_eye"};
  for (int e = 0; e < 2; ++e) {
    const sim::CameraImage image = s.renderer.render(names[e], request);
    cv::Mat picture = image.rgb.clone();
    for (const Candidate& c : s.candidates) {
      const perception::ImageBox box = project_bounds(image, c.bounds);
      if (box.width < 1 || box.height < 1) continue;
      const std::string text =
          std::to_string(c.id) + (c.id < static_cast<int>(labels.size()) && !labels[c.id].empty()
                                      ? " " + labels[c.id]
                                      : "");
      const cv::Scalar colour(60, 220, 60);
      cv::rectangle(picture, cv::Rect2d(box.x, box.y, box.width, box.height), colour, 1);
      cv::putText(picture, text, {static_cast<int>(box.x) + 2, static_cast<int>(box.y) + 11},
                  cv::FONT_HERSHEY_SIMPLEX, 0.38, colour, 1, cv::LINE_AA);
    }
    *eyes[e] = picture;
  }
  if (free_camera) live.free = s.renderer.render(*free_camera, request).rgb;
  return live;
}

std::vector<std::string> TabletopSession::object_names() const {
  return impl_->world.object_names();
}

double TabletopSession::time() const {
  return impl_->world.time();
}

const cv::Mat& TabletopSession::overview_frame() const {
  return impl_->overview.rgb;
}

double TabletopSession::table_height() const {
  return impl_->table.offset;
}

cv::Mat TabletopSession::candidates_picture() const {
  const Impl& s = *impl_;
  if (s.overview.rgb.empty()) return {};
  cv::Mat picture = s.overview.rgb.clone();
  const cv::Scalar colours[] = {{60, 200, 60},  {40, 160, 240}, {230, 90, 60},
                                {200, 60, 200}, {40, 220, 220}, {240, 200, 40}};
  for (size_t k = 0; k < s.candidates.size(); ++k) {
    const Candidate& c = s.candidates[k];
    const cv::Scalar colour = colours[k % 6];
    cv::Mat tint(picture.size(), picture.type(), colour);
    if (s.candidate_labels[k] > 0) {
      const cv::Mat mask = s.overview_labels == s.candidate_labels[k];
      cv::addWeighted(picture, 0.6, tint, 0.4, 0, tint);
      tint.copyTo(picture, mask);
    }
    cv::rectangle(picture, cv::Rect2d(c.box.x, c.box.y, c.box.width, c.box.height), colour, 1);
    cv::putText(picture, std::to_string(c.id),
                {static_cast<int>(c.box.x) + 2, static_cast<int>(c.box.y) + 12},
                cv::FONT_HERSHEY_SIMPLEX, 0.4, colour, 1, cv::LINE_AA);
  }
  return picture;
}

}  // namespace icub::scenarios
