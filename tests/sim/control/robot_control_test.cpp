// The robot's controllers in a small scene (robot + floor + table + a 5 cm box), stepped with
// the physics: gaze settles with the target within 2 px of both image centres; the arm reaches
// a grid of workspace points within 1 cm (unreachable ones are reported, not tested); a box
// grasped physically stays in the hand (< 1 cm relative to the palm) through an arm motion; the
// weld fallback holds too.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <iostream>

#include "perception/camera_model.hpp"
#include "sim/control/arm_controller.hpp"
#include "sim/control/gaze_controller.hpp"
#include "sim/control/hand_controller.hpp"
#include "sim/model/robot_description.hpp"
#include "sim/model/robot_fragment.hpp"
#include "sim/runtime/mujoco_camera.hpp"
#include "sim/runtime/mujoco_model.hpp"
#include "sim/runtime/robot.hpp"

namespace icub::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Table top 0.55 m (x 0.35..0.75) for gaze and reach; the grasp scene brings it to x 0.1 and
// 0.58 m. The object: a 5 x 5 x 8 cm box of 100 g.
ModelPtr build_scene(const MjcfFragment& extra = {},
                     const std::string& table = "pos='0.55 0 0.275' size='0.2 0.45 0.275'") {
  const auto description = load_robot_description(default_robot_urdf_path());
  MjcfFragment scene = robot_fragment(description, RobotModelOptions{});
  scene.worldbody +=
      "<geom name='floor' type='plane' size='3 3 0.1'/>\n"
      "<geom name='table' type='box' " +
      table +
      "/>\n"
      "<body name='box' pos='0.5 0.3 0.7'><freejoint name='box_free'/>"
      "<geom name='box_geom' type='box' size='0.025 0.025 0.04' mass='0.1' "
      "friction='1.2 0.01 0.0002' condim='4'/></body>\n";
  scene.append(extra);
  return compile_model_text(compose_document(
      scene, "robot_control",
      robot_compiler_settings() + "<option timestep='0.002' " + kRobotGraspOptions + "/>"));
}

void step(const mjModel& model, mjData& data, const Robot& robot) {
  robot.compensate_gravity(model, data);
  mj_step(&model, &data);
}

TEST(GazeController, SettlesWithTheTargetAtBothImageCentres) {
  const ModelPtr model = build_scene();
  const Robot robot(*model);
  const std::vector<Eigen::Vector3d> targets = {
      {0.5, 0.0, 0.7}, {0.4, 0.15, 0.65}, {0.6, -0.2, 0.75}, {0.35, -0.1, 0.85}, {0.7, 0.25, 0.9}};
  for (const auto& target : targets) {
    DataPtr data = make_data(*model);
    mj_forward(model.get(), data.get());
    robot.hold_current_positions(*data);
    GazeController gaze(*model, robot);
    gaze.look_at(*data, target, data->time);
    while (data->time < 1.5) {
      gaze.update(*model, *data, data->time);
      step(*model, *data, robot);
    }
    EXPECT_TRUE(gaze.motion_done(data->time));
    mj_forward(model.get(), data.get());
    for (Side side : {Side::left, Side::right}) {
      const int cam = robot.eye_camera(side);
      const perception::CameraIntrinsics k = camera_intrinsics(*model, cam, 320, 240);
      const auto pixel = perception::project(k, camera_pose(*data, cam), target);
      ASSERT_TRUE(pixel);
      const double error = (*pixel - Eigen::Vector2d(k.cx, k.cy)).norm();
      EXPECT_LT(error, 2.0) << "target " << target.transpose() << " eye " << static_cast<int>(side);
    }
    // The neck did part of the work (the eyes are not at their limits), within the limits.
    for (const auto& joint : robot.group("head")) {
      EXPECT_GE(robot.position(*data, joint), robot.lower_limit(joint) - 1e-3);
      EXPECT_LE(robot.position(*data, joint), robot.upper_limit(joint) + 1e-3);
    }
    const auto eyes = robot.eyes(*data);
    EXPECT_GT(eyes.vergence, 0.0);  // converging on a near point
  }
}

TEST(ArmController, ReachesTheWorkspaceGridWithin1cm) {
  const ModelPtr model = build_scene();
  const Robot robot(*model);
  int reachable = 0, tested = 0;
  for (Side side : {Side::right, Side::left}) {
    const double sign = side == Side::right ? -1.0 : 1.0;
    for (double x : {0.15, 0.22, 0.29})
      for (double y : {0.05, 0.15, 0.25})
        for (double z : {0.64, 0.72, 0.8}) {
          if (side == Side::left && x != 0.22) continue;  // a slice for the mirrored arm
          const Eigen::Vector3d target(x, sign * y, z);
          DataPtr data = make_data(*model);
          mj_forward(model.get(), data.get());
          robot.hold_current_positions(*data);
          ArmController arm(*model, robot, side);
          const ReachResult result = arm.reach(*data, target, std::nullopt, data->time);
          ++tested;
          if (result.status == ReachStatus::unreachable) {
            std::cout << "unreachable: " << target.transpose() << " residual "
                      << result.position_residual << " m\n";
            EXPECT_GT(result.position_residual, 0.002);
            continue;
          }
          ++reachable;
          while (data->time < 2.0) {
            arm.update(*model, *data, data->time);
            step(*model, *data, robot);
          }
          mj_forward(model.get(), data.get());
          const Eigen::Vector3d hand = robot.palm_pose(*data, side).position;
          EXPECT_LT((hand - target).norm(), 0.01) << "target " << target.transpose();
        }
  }
  std::cout << reachable << " of " << tested << " grid points reachable\n";
  EXPECT_GE(reachable, tested / 2);
}

TEST(ArmController, ReportsAnUnreachableTarget) {
  const ModelPtr model = build_scene();
  const Robot robot(*model);
  DataPtr data = make_data(*model);
  mj_forward(model.get(), data.get());
  ArmController arm(*model, robot, Side::right);
  const ReachResult result = arm.solve(*data, {0.9, -0.1, 0.75}, std::nullopt);
  EXPECT_EQ(result.status, ReachStatus::unreachable);
  EXPECT_GT(result.position_residual, 0.4);  // the arm spans ~0.36 m from the shoulder
}

struct GraspScene {
  ModelPtr model;
  DataPtr data;
  int box_body = -1;
  Eigen::Matrix3d orientation;  // of the right hand: fingers forward, palm facing +y
  ReachResult posture;
};

constexpr double kTableTop = 0.58;

// The right hand beside the box standing on the table, palm facing it (hand z = world +y),
// fingers forward (hand x = world +x): a side grasp. The arm is put in the posture directly.
GraspScene grasp_scene(const MjcfFragment& extra) {
  GraspScene s;
  s.model = build_scene(extra, "pos='0.35 0 0.29' size='0.25 0.45 0.29'");
  const Robot robot(*s.model);
  s.data = make_data(*s.model);
  mj_forward(s.model.get(), s.data.get());
  s.orientation = Eigen::AngleAxisd(-kPi / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  ArmController arm(*s.model, robot, Side::right);
  const Eigen::Vector3d palm_target(0.26, -0.14, kTableTop + 0.04);
  s.posture = arm.solve(*s.data, palm_target, s.orientation);
  if (s.posture.status != ReachStatus::reached) return s;
  for (size_t k = 0; k < s.posture.joints.size(); ++k)
    robot.set_position(*s.data, s.posture.joints[k], s.posture.solution[k]);
  mj_forward(s.model.get(), s.data.get());
  const FramePose palm = robot.palm_pose(*s.data, Side::right);
  s.box_body = mj_name2id(s.model.get(), mjOBJ_BODY, "box");
  const int qpos = s.model->jnt_qposadr[s.model->body_jntadr[s.box_body]];
  // Box centre 3 cm from the palm centre towards the wrist, 2 mm off the palm surface.
  Eigen::Vector3d box = palm.position + palm.rotation * Eigen::Vector3d(-0.03, 0.0, 0.027);
  box.z() = kTableTop + 0.04;
  const double pose[7] = {box.x(), box.y(), box.z(), 1.0, 0.0, 0.0, 0.0};
  std::copy(pose, pose + 7, s.data->qpos + qpos);
  mj_forward(s.model.get(), s.data.get());
  return s;
}

Eigen::Vector3d box_in_palm(const mjData& data, const Robot& robot, int box_body) {
  const FramePose palm = robot.palm_pose(data, Side::right);
  const Eigen::Vector3d box(data.xpos[3 * box_body], data.xpos[3 * box_body + 1],
                            data.xpos[3 * box_body + 2]);
  return palm.rotation.transpose() * (box - palm.position);
}

TEST(HandController, GraspedBoxStaysInTheHandThroughAnArmMotion) {
  GraspScene s = grasp_scene({});
  ASSERT_GE(s.box_body, 0) << "grasp posture not reachable, residual "
                           << s.posture.position_residual;
  const Robot robot(*s.model);
  mjModel& m = *s.model;
  mjData& d = *s.data;
  HandController hand(m, robot, Side::right);
  hand.grasp(s.box_body, d.time);
  const double grasp_end = d.time + 1.2;
  while (d.time < grasp_end) {
    hand.update(m, d, d.time);
    step(m, d, robot);
  }
  mj_forward(&m, &d);
  std::cout << "fingers in contact after closing: " << hand.fingers_in_contact(d) << "\n";
  EXPECT_TRUE(hand.holding(d));
  const Eigen::Vector3d before = box_in_palm(d, robot, s.box_body);
  // Lift the box 12 cm and carry it 5 cm sideways.
  ArmController arm(m, robot, Side::right);
  const ReachResult r = arm.reach(d, {0.26, -0.09, kTableTop + 0.16}, s.orientation, d.time);
  std::cout << "arm motion: residual " << r.position_residual << " m\n";
  const double end = d.time + 2.0;
  while (d.time < end) {
    arm.update(m, d, d.time);
    hand.update(m, d, d.time);
    step(m, d, robot);
  }
  mj_forward(&m, &d);
  const Eigen::Vector3d after = box_in_palm(d, robot, s.box_body);
  const Eigen::Vector3d palm = robot.palm_pose(d, Side::right).position;
  std::cout << "box moved " << (after - before).norm() * 1000 << " mm relative to the palm; palm "
            << "moved to " << palm.transpose() << "\n";
  EXPECT_LT((after - before).norm(), 0.01);
  EXPECT_TRUE(hand.holding(d));
}

TEST(HandController, WeldFallbackHoldsAnObjectInAnOpenHand) {
  const MjcfFragment weld = HandController::grasp_weld_fragment(Side::right, "box", "grasp_weld");
  GraspScene s = grasp_scene(weld);
  ASSERT_GE(s.box_body, 0);
  const Robot robot(*s.model);
  mjModel& m = *s.model;
  mjData& d = *s.data;
  HandController hand(m, robot, Side::right);
  hand.attach_weld(m, d, "grasp_weld");
  const Eigen::Vector3d before = box_in_palm(d, robot, s.box_body);
  ArmController arm(m, robot, Side::right);
  // Lift it with the hand open: without the weld the box would stay on the table.
  arm.reach(d, {0.26, -0.09, kTableTop + 0.16}, s.orientation, d.time);
  while (d.time < 2.0) {
    arm.update(m, d, d.time);
    step(m, d, robot);
  }
  mj_forward(&m, &d);
  EXPECT_LT((box_in_palm(d, robot, s.box_body) - before).norm(), 0.01);
  HandController::release_weld(m, "grasp_weld");
  while (d.time < 3.0) step(m, d, robot);
  mj_forward(&m, &d);
  EXPECT_GT((box_in_palm(d, robot, s.box_body) - before).norm(), 0.05);  // it falls once released
}

}  // namespace
}  // namespace icub::sim
