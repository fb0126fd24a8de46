// The demonstrator as a person: the right arm reaches the palm by inverse kinematics over the
// demonstration volume (segment lengths kept, elbow below the shoulder–wrist line), the legs
// and the stool follow the posture (seated or standing), the fingers close on the held object's
// surface, looks vary with the seed, and a rendered left-eye frame shows the person behind the
// object. ICUB_TWIN_PERSON_PICTURE=FILE.png writes that frame (docs/images/human-mode-person.png).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <set>

#include "sim/control/trajectory.hpp"
#include "sim/model/arm_ik.hpp"
#include "sim/model/demonstrator_fragment.hpp"
#include "sim/objects/object_catalogue.hpp"
#include "sim/runtime/camera_renderer.hpp"
#include "sim/runtime/world.hpp"

namespace icub::sim {
namespace {

// A human-mode stage: the default scene without clutter, the demonstrator holding `object`,
// the eyes on the middle of the demonstration volume, the person seated (or standing) behind it.
struct Stage {
  Demonstrator demo;
  std::unique_ptr<World> world;
  Eigen::AlignedBox3d volume;
};

Stage make_stage(const std::string& object, std::uint64_t look_seed = 1, bool seated = true) {
  SceneSpec spec = load_scene_spec(default_scene_path());
  spec.robot.camera_width = 640;
  spec.robot.camera_height = 480;
  BuiltScene built = build_scene(spec, {});
  DemonstratorOptions options;
  options.look_seed = look_seed;
  options.seated = seated;
  Stage stage;
  stage.demo = add_demonstrator(built, ObjectCatalogue::builtin().get(object), options);
  stage.world = std::make_unique<World>(std::move(built));
  World& world = *stage.world;
  const Pose root = world.body_pose(world.scene().robot_root_body);
  const Eigen::AlignedBox3d local = HumanTrajectoryOptions{}.volume;
  for (int c = 0; c < 8; ++c)
    stage.volume.extend(root.position +
                        root.rotation *
                            local.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c)));
  world.set_eyes_fixating(stage.volume.center());
  world.forward();
  const mjData& d = world.data();
  const int l = world.robot()->eye_camera(Side::left), r = world.robot()->eye_camera(Side::right);
  stage.demo.viewer =
      0.5 * (Eigen::Vector3d(d.cam_xpos + 3 * l) + Eigen::Vector3d(d.cam_xpos + 3 * r));
  stage.demo.stand_at = demonstrator_stand_point(spec, stage.demo.viewer, stage.volume.center());
  return stage;
}

Eigen::Vector3d mocap_position(const World& world, const std::string& body) {
  const int mocap = world.model().body_mocapid[world.body_id(body)];
  return Eigen::Vector3d(world.data().mocap_pos + 3 * mocap);
}
Eigen::Quaterniond mocap_rotation(const World& world, const std::string& body) {
  const int m = world.model().body_mocapid[world.body_id(body)];
  const mjtNum* q = world.data().mocap_quat + 4 * m;
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
}

// True when the elbow is below the straight line from the shoulder to the wrist.
bool elbow_below_line(const Eigen::Vector3d& s, const Eigen::Vector3d& e,
                      const Eigen::Vector3d& w) {
  const Eigen::Vector3d axis = (w - s).normalized();
  const Eigen::Vector3d on_line = s + (e - s).dot(axis) * axis;
  return e.z() < on_line.z() - 1e-3;
}

TEST(ArmIk, ReachesEveryReachableTargetWithTheElbowDownAndTheSegmentsKept) {
  // The demonstrator's swivel: down, a little out (−y) and back (forward is −x).
  const Eigen::Vector3d shoulder(0.0, -0.2, 1.4), hint(0.4, -0.2, -1.0);
  int reached = 0, targets = 0;
  for (double x = -0.6; x <= -0.15; x += 0.05)  // in front of the shoulder
    for (double y = -0.5; y <= 0.3; y += 0.1)
      for (double z = 0.8; z <= 1.5; z += 0.1) {
        const Eigen::Vector3d target(x, y, z);
        const ArmIk arm = solve_arm_ik(shoulder, target, 0.29, 0.26, hint);
        ++targets;
        EXPECT_NEAR((arm.elbow - shoulder).norm(), 0.29, 1e-9);
        EXPECT_NEAR((arm.wrist - arm.elbow).norm(), 0.26, 1e-9);
        const double d = (target - shoulder).norm();
        if (d < 0.549 && d > 0.031) {
          ++reached;
          EXPECT_TRUE(arm.reached);
          EXPECT_LT((arm.wrist - target).norm(), 1e-9);
          EXPECT_TRUE(elbow_below_line(shoulder, arm.elbow, target)) << target.transpose();
        } else {
          EXPECT_FALSE(arm.reached);
        }
      }
  EXPECT_GT(reached, targets / 4);
}

TEST(Demonstrator, ArmReachesThePalmOverTheDemonstrationVolume) {
  Stage stage = make_stage("mug_1");
  World& world = *stage.world;
  const PersonBuild build = person_build(stage.demo.look);
  int poses = 0;
  for (double fx : {0.0, 0.5, 1.0})
    for (double fy : {0.0, 0.5, 1.0})
      for (double fz : {0.0, 0.5, 1.0})
        for (double turn : {0.0, 1.2}) {
          const Eigen::Vector3d at =
              stage.volume.min() + Eigen::Vector3d(fx, fy, fz).cwiseProduct(stage.volume.sizes());
          const Pose object{at,
                            Eigen::Quaterniond(Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitZ()))};
          set_demonstrator_pose(world, stage.demo, object);
          const DemonstratorHand hand = demonstrator_hand(stage.demo);
          ++poses;
          EXPECT_TRUE(hand.reached) << at.transpose();
          // The mocap bodies: the upper arm from the shoulder to the elbow, the forearm from the
          // elbow to the palm's wrist end, along their −z by their segment lengths.
          const PersonBodies& b = stage.demo.bodies;
          const Eigen::Vector3d shoulder = mocap_position(world, b.upper_arm[0]);
          const Eigen::Vector3d elbow = shoulder + mocap_rotation(world, b.upper_arm[0]) *
                                                       Eigen::Vector3d(0, 0, -build.upper_arm);
          EXPECT_LT((mocap_position(world, b.forearm[0]) - elbow).norm(), 1e-6);
          const Eigen::Vector3d wrist =
              elbow + mocap_rotation(world, b.forearm[0]) * Eigen::Vector3d(0, 0, -build.forearm);
          EXPECT_LT((wrist - hand.wrist).norm(), 1e-6) << at.transpose();
          EXPECT_TRUE(elbow_below_line(shoulder, elbow, wrist)) << at.transpose();
          // The shoulder stays on the torso, which sits where it was told.
          const Eigen::Vector3d hips = mocap_position(world, b.torso);
          EXPECT_NEAR(hips.x(), stage.demo.stand_at->x(), 1e-9);
          EXPECT_NEAR(hips.z(), seated_hip_height(build), 1e-9);
          // The palm touches the back of the object, whose centre is at the pose.
          EXPECT_LT((mocap_position(world, stage.demo.object_mocap_body) - at).norm(), 1e-12);
        }
  EXPECT_EQ(poses, 54);
}

// Seated: hips at knee height, thighs level towards the viewer, ankles on the floor, the stool
// under the hips with its seat just below the pelvis. Standing: straight legs, no stool.
TEST(Demonstrator, LegsAndStoolFollowThePosture) {
  for (bool seated : {true, false}) {
    SCOPED_TRACE(seated ? "seated" : "standing");
    Stage stage = make_stage("mug_1", 1, seated);
    World& world = *stage.world;
    const PersonBuild build = person_build(stage.demo.look);
    set_demonstrator_pose(world, stage.demo,
                          Pose{stage.volume.center(), Eigen::Quaterniond::Identity()});
    world.forward();
    const PersonBodies& b = stage.demo.bodies;
    const Eigen::Vector3d hips = mocap_position(world, b.torso);
    EXPECT_NEAR(hips.z(), seated ? seated_hip_height(build) : build.hip_height, 1e-9);
    Eigen::Vector3d forward = stage.demo.viewer - hips;
    forward.z() = 0.0;
    forward.normalize();
    for (int side = 0; side < 2; ++side) {
      const Eigen::Vector3d knee = mocap_position(world, b.shank[side]);
      const Eigen::Vector3d ankle = knee + mocap_rotation(world, b.shank[side]) *
                                               Eigen::Vector3d(0, 0, -(build.leg - build.thigh));
      EXPECT_NEAR(ankle.z(), 0.06 * build.scale, 1e-9);
      EXPECT_NEAR(knee.z(), seated ? hips.z() : hips.z() - build.thigh, 1e-9);
      EXPECT_GT((knee - hips).dot(forward), seated ? 0.9 * build.thigh : -1e-9);
    }
    EXPECT_EQ(mj_name2id(&world.model(), mjOBJ_BODY, "demonstrator_stool") >= 0, seated);
    if (!seated) continue;
    const int stool = world.body_id("demonstrator_stool");
    const Eigen::Vector3d at = mocap_position(world, "demonstrator_stool");
    EXPECT_NEAR(at.x(), stage.demo.stand_at->x(), 1e-9);
    EXPECT_NEAR(at.z(), 0.0, 1e-9);
    double seat_top = 0;
    for (int g = 0; g < world.model().ngeom; ++g)
      if (world.model().geom_bodyid[g] == stool && world.model().geom_type[g] == mjGEOM_CYLINDER)
        seat_top = std::max(seat_top,
                            world.data().geom_xpos[3 * g + 2] + world.model().geom_size[3 * g + 1]);
    EXPECT_LT(seat_top, seated_hip_height(build) - 0.06 * build.scale);
    EXPECT_GT(seat_top, seated_hip_height(build) - 0.1 * build.scale);
  }
}

// Distance from a point to the held object's surface: rays in many directions.
double surface_distance(const World& world, const Demonstrator& demo, const Eigen::Vector3d& p) {
  const int body = world.body_id(demo.object_body);
  const mjtByte groups[mjNGROUP] = {0, 0, 1, 0, 0, 0};
  double best = 1e9;
  for (int i = 0; i < 400; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / 400, phi = 2.399963 * i;
    const Eigen::Vector3d dir(std::sqrt(1 - z * z) * std::cos(phi),
                              std::sqrt(1 - z * z) * std::sin(phi), z);
    int geom = -1;
    const double t =
        mj_ray(&world.model(), &world.data(), p.data(), dir.data(), groups, 1, -1, &geom);
    if (t >= 0 && geom >= 0 && world.model().geom_bodyid[geom] == body) best = std::min(best, t);
  }
  return best;
}

TEST(Demonstrator, FingersCloseOnTheHeldObjectsSurface) {
  for (const char* object : {"mug_1", "box_2", "ball_1"}) {
    Stage stage = make_stage(object);
    World& world = *stage.world;
    for (double turn : {0.3, 2.0}) {
      const Pose pose{stage.volume.center(),
                      Eigen::Quaterniond(Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitZ()))};
      set_demonstrator_pose(world, stage.demo, pose);
      world.forward();
      const DemonstratorHand hand = demonstrator_hand(stage.demo);
      int touching = 0;
      for (int f = 0; f < 5; ++f) {
        // The fingertip's capsule surface: its axis end is a tip radius from the object.
        const double gap =
            surface_distance(world, stage.demo, hand.fingertips[f]) - hand.tip_radius[f];
        std::printf("%s turn %.1f finger %d: fingertip %.1f mm from the surface\n", object, turn, f,
                    1000 * gap);
        EXPECT_GT(gap, -0.004) << object << " finger " << f << " is inside the object";
        if (std::abs(gap) < 0.004) ++touching;
      }
      EXPECT_GE(touching, 4) << object << " turned " << turn;
    }
  }
}

TEST(PersonLook, LooksDifferAcrossSeedsAndRepeatForASeed) {
  std::set<std::string> shirts;
  std::set<long> heights;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const PersonLook a = person_look(seed), b = person_look(seed);
    EXPECT_EQ(encode_png(make_texture(a.shirt)), encode_png(make_texture(b.shirt)));
    EXPECT_EQ(a.height, b.height);
    EXPECT_EQ(a.skin.r, b.skin.r);
    EXPECT_EQ(a.hair_length, b.hair_length);
    shirts.insert(encode_png(make_texture(a.shirt)));
    heights.insert(std::lround(a.height * 100));
    EXPECT_GE(a.height, 1.5);
    EXPECT_LE(a.height, 1.95);
  }
  EXPECT_EQ(shirts.size(), 8u);
  EXPECT_GE(heights.size(), 5u);
  // Builds follow the height.
  PersonLook tall = person_look(1), small = person_look(1);
  tall.height = 1.9;
  small.height = 1.6;
  EXPECT_GT(person_build(tall).upper_arm, person_build(small).upper_arm);
}

// Shirts are plain or a knit of two close colours: a bold print on the body's primitive shapes
// moves with the torso and draws the motion detector to it (docs/exploration.md).
TEST(PersonLook, ShirtsArePlainOrAKnitOfCloseColours) {
  int plain = 0, knit = 0;
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    const TextureSpec& shirt = person_look(seed).shirt;
    if (shirt.pattern == Pattern::solid) {
      ++plain;
      continue;
    }
    ASSERT_EQ(shirt.pattern, Pattern::noise) << "seed " << seed;
    ++knit;
    const double apart = std::abs(shirt.base.r - shirt.secondary.r) +
                         std::abs(shirt.base.g - shirt.secondary.g) +
                         std::abs(shirt.base.b - shirt.secondary.b);
    EXPECT_LE(apart, 0.5) << "seed " << seed;
  }
  EXPECT_GE(plain, 20);
  EXPECT_GE(knit, 12);
}

TEST(Demonstrator, RenderedFrameShowsThePersonBehindTheObject) {
  Stage stage = make_stage("mug_1", 3);
  World& world = *stage.world;
  // The object in the middle of the volume, the eyes on it, as when the robot tracks it.
  const Eigen::Vector3d at = stage.volume.center();
  set_demonstrator_pose(
      world, stage.demo,
      Pose{at, Eigen::Quaterniond(Eigen::AngleAxisd(2.4, Eigen::Vector3d::UnitZ()))});
  world.forward();
  world.set_eyes_fixating(at);
  world.forward();
  CameraRenderer renderer(world);
  RenderRequest request;
  request.width = 640;
  request.height = 480;
  request.segmentation = true;
  const CameraImage image = renderer.render("left_eye", request);
  const int object = ObjectCatalogue::builtin().get("mug_1").id;
  const cv::Mat person = image.segmentation == segmentation_id::demonstrator;
  const cv::Mat held = image.segmentation == object;
  ASSERT_GT(cv::countNonZero(held), 500);
  const cv::Rect box = cv::boundingRect(held);
  // The torso fills the image round the object; the face is in view above it.
  EXPECT_GT(cv::countNonZero(person), 640 * 480 / 5);
  const cv::Rect around(std::max(0, box.x - box.width), box.y,
                        std::min(640 - std::max(0, box.x - box.width), 3 * box.width), box.height);
  EXPECT_GT(cv::countNonZero(person(around)), around.area() / 4);
  const Eigen::Vector2d face = image.project(mocap_position(world, stage.demo.bodies.head) +
                                             Eigen::Vector3d(0.0, 0.0, 0.12));
  ASSERT_TRUE(face.x() > 0 && face.x() < 640 && face.y() > 0 && face.y() < 480) << face.transpose();
  EXPECT_EQ(image.segmentation.at<int>(int(face.y()), int(face.x())),
            segmentation_id::demonstrator);
  if (const char* path = std::getenv("ICUB_TWIN_PERSON_PICTURE")) {
    EXPECT_TRUE(cv::imwrite(path, image.rgb));
  }
}

}  // namespace
}  // namespace icub::sim
