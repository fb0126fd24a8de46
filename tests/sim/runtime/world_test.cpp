// World: stepping, reset, joints by name, object poses, contacts, state copies, determinism,
// eye fixation, MuJoCo errors as icub::Error.
#include "sim/runtime/world.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/error.hpp"
#include "sim/model/robot_fragment.hpp"
#include "sim/objects/object_catalogue.hpp"

namespace icub::sim {
namespace {

SceneSpec objects_on_table(bool with_robot) {
  SceneSpec spec;
  spec.robot.enabled = with_robot;
  SceneObjectSpec mug;
  mug.name = "mug";
  mug.catalogue_name = "mug_1";
  mug.position = {0.4, 0.1, 0.0};
  mug.on_table = true;
  SceneObjectSpec ball;
  ball.name = "ball";
  ball.catalogue_name = "ball_1";
  ball.position = {0.45, -0.15, spec.table.height + 0.2};  // dropped from 20 cm
  spec.objects = {mug, ball};
  return spec;
}

TEST(World, ObjectsFallAndRestOnTheTable) {
  World world(objects_on_table(false));
  EXPECT_EQ(world.object_names(), (std::vector<std::string>{"mug", "ball"}));
  const double start = world.object_pose("ball").position.z();
  EXPECT_NEAR(start, 0.6 + 0.2, 1e-9);
  EXPECT_FALSE(world.in_contact("ball", "table"));
  world.step_for(1.0);
  EXPECT_NEAR(world.time(), 1.0, world.timestep());
  // Object frames sit at the bottom of the object: at rest on the top, z = table height.
  EXPECT_NEAR(world.object_pose("ball").position.z(), 0.6, 0.004);
  EXPECT_NEAR(world.object_pose("mug").position.z(), 0.6, 0.004);
  EXPECT_NEAR(world.object_pose("mug").position.x(), 0.4, 0.005);  // standing still
  EXPECT_TRUE(world.in_contact("ball", "table"));
  EXPECT_TRUE(world.in_contact("table", "mug"));
  EXPECT_FALSE(world.in_contact("ball", "mug"));
  for (const Contact& contact : world.contacts()) {
    EXPECT_TRUE(contact.entity_a == "table" || contact.entity_b == "table" ||
                contact.entity_a == "room" || contact.entity_b == "room")
        << contact.entity_a << " touches " << contact.entity_b;
  }
}

TEST(World, SetObjectPoseMovesAFreeObjectAndResetRestoresIt) {
  World world(objects_on_table(false));
  Pose pose;
  pose.position = {0.5, 0.0, 0.7};
  pose.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()));
  world.set_object_pose("mug", pose);
  world.forward();
  const Pose moved = world.object_pose("mug");
  EXPECT_NEAR((moved.position - pose.position).norm(), 0.0, 1e-9);
  EXPECT_NEAR(moved.rotation.angularDistance(pose.rotation), 0.0, 1e-9);
  world.step_for(0.1);
  world.reset();
  EXPECT_EQ(world.time(), 0.0);
  EXPECT_NEAR(world.object_pose("mug").position.x(), 0.4, 1e-9);
  EXPECT_THROW(world.object_pose("teapot"), Error);
}

TEST(World, SegmentationIdsOfBodies) {
  World world(objects_on_table(true));
  const auto& catalogue = ObjectCatalogue::builtin();
  const SceneIds ids = scene_ids();
  EXPECT_EQ(world.segmentation_id_of_body(0), ids.room);  // floor and walls
  EXPECT_EQ(world.segmentation_id_of_body(world.body_id("table")), ids.table);
  EXPECT_EQ(world.segmentation_id_of_body(world.body_id(world.object("mug").body_name)),
            catalogue.get("mug_1").id);
  EXPECT_EQ(world.segmentation_id_of_body(world.body_id(world.scene().robot_root_body)), ids.robot);
  // Every body below the robot's root is robot.
  const mjModel& m = world.model();
  int robot_bodies = 0;
  for (int b = 1; b < m.nbody; ++b) {
    if (world.entity_of_body(b) == "robot") {
      EXPECT_EQ(world.segmentation_id_of_body(b), ids.robot);
      ++robot_bodies;
    }
  }
  EXPECT_GT(robot_bodies, 20);
}

TEST(World, JointTargetsDriveTheRobot) {
  World world(objects_on_table(true));
  ASSERT_TRUE(world.has_joint("neck_yaw"));
  const double start = world.joint_position("neck_yaw");
  world.set_joint_target("neck_yaw", start + 0.3);
  EXPECT_DOUBLE_EQ(world.joint_target("neck_yaw"), start + 0.3);
  world.step_for(1.5);
  EXPECT_NEAR(world.joint_position("neck_yaw"), start + 0.3, 0.02);
  world.set_joint_position("r_elbow", 0.8);
  EXPECT_DOUBLE_EQ(world.joint_position("r_elbow"), 0.8);
  EXPECT_DOUBLE_EQ(world.joint_target("r_elbow"), 0.8);
  EXPECT_THROW(world.joint_position("no_such_joint"), Error);
}

TEST(World, EyesFixateAReachablePoint) {
  World world(objects_on_table(true));
  const Eigen::Vector3d target(0.45, 0.05, 0.65);
  const double error = world.set_eyes_fixating(target);
  EXPECT_LT(error, 0.2 * M_PI / 180.0);
  // Check independently: the target lies on both optical axes (MuJoCo cameras look along -z).
  const mjModel& m = world.model();
  const mjData& d = world.data();
  for (const char* eye : {kLeftEyeCamera, kRightEyeCamera}) {
    const int camera = mj_name2id(&m, mjOBJ_CAMERA, eye);
    const Eigen::Vector3d position(d.cam_xpos + 3 * camera);
    const Eigen::Vector3d axis(-d.cam_xmat[9 * camera + 2], -d.cam_xmat[9 * camera + 5],
                               -d.cam_xmat[9 * camera + 8]);
    EXPECT_GT(axis.dot((target - position).normalized()), std::cos(0.3 * M_PI / 180.0)) << eye;
  }
}

TEST(World, SameSpecSameTrajectoryAndStateCopiesRewind) {
  World a(objects_on_table(true));
  World b(objects_on_table(true));
  a.step_for(0.3);
  const WorldState saved = a.save_state();
  a.step_for(0.3);
  b.step_for(0.6);
  const mjModel& m = a.model();
  for (int i = 0; i < m.nq; ++i) ASSERT_EQ(a.data().qpos[i], b.data().qpos[i]) << "qpos " << i;
  const double ball_at_end = a.object_pose("ball").position.z();
  a.restore_state(saved);
  EXPECT_NEAR(a.time(), 0.3, 1e-9);
  a.step_for(0.3);
  EXPECT_EQ(a.object_pose("ball").position.z(), ball_at_end);
  EXPECT_THROW(b.restore_state(saved), Error);  // another world's state
}

TEST(World, PhysicsRunsFasterThanRealTimeWithoutCheckingTheClock) {
  // Only that stepping works for many steps with the full robot; speed is for `bench render`.
  World world(objects_on_table(true));
  world.step(500);
  EXPECT_NEAR(world.time(), 500 * world.timestep(), 1e-9);
  for (int i = 0; i < world.model().nq; ++i) EXPECT_TRUE(std::isfinite(world.data().qpos[i]));
}

TEST(World, ModelMuJoCoRejectsIsAnErrorNotADeadProcess) {
  SceneSpec spec;
  spec.robot.enabled = false;
  BuiltScene built = build_scene(spec, {});
  built.fragment.worldbody += "<body name=\"broken\"><geom type=\"box\" size=\"-1 0 0\"/></body>\n";
  try {
    World world(std::move(built));
    FAIL() << "MuJoCo should reject a box of negative size";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("MuJoCo"), std::string::npos) << e.what();
  }
  BuiltScene duplicate = build_scene(spec, {});
  duplicate.fragment.worldbody += "<body name=\"table\"/>\n";  // a second body named "table"
  EXPECT_THROW(World{std::move(duplicate)}, Error);
}

}  // namespace
}  // namespace icub::sim
