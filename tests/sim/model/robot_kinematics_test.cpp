// Kinematics of the generated iCub against an independent implementation of the iKin DH tables
// (docs/robot.md#kinematics): the hands' DH frames and the eye cameras must agree within 1 mm (and
// 1 mrad) over random postures inside the limits. Also: the camera model (K, projection,
// back-projection), the version/vergence mapping, and position servos tracking their targets.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <ctime>
#include <iostream>
#include <map>
#include <random>

#include "perception/camera_model.hpp"
#include "sim/model/robot_description.hpp"
#include "sim/model/robot_fragment.hpp"
#include "sim/runtime/mujoco_camera.hpp"
#include "sim/runtime/mujoco_model.hpp"
#include "sim/runtime/robot.hpp"

namespace icub::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

// One standard-DH row: frame_k = frame_{k-1} Rz(q + offset) Tz(D) Tx(A) Rx(alpha).
struct DhRow {
  const char* joint;  // nullptr: a fixed row (q = 0)
  double a, d, alpha, offset;
};

Eigen::Isometry3d dh(const DhRow& row, double q) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.rotate(Eigen::AngleAxisd(q + row.offset, Eigen::Vector3d::UnitZ()));
  t.translate(Eigen::Vector3d(0, 0, row.d));
  t.translate(Eigen::Vector3d(row.a, 0, 0));
  t.rotate(Eigen::AngleAxisd(row.alpha, Eigen::Vector3d::UnitX()));
  return t;
}

// iKin tables (iCubArm v2, iCubEye v1; docs/robot.md#kinematics). The arm chain's torso_yaw row
// carries the shoulder offset (some copies of the table list it as the first arm row), the eye
// chain's the neck offset.
const std::vector<DhRow>& chain(const std::string& name) {
  static const std::map<std::string, std::vector<DhRow>> chains = {
      {"right_arm",
       {{"torso_pitch", 0.032, 0.0, kPi / 2, 0.0},
        {"torso_roll", 0.0, -0.0055, kPi / 2, -kPi / 2},
        {"torso_yaw", -0.0233647, -0.1433, kPi / 2, -105.0 * kDeg},
        {"r_shoulder_pitch", 0.0, -0.10774, kPi / 2, -kPi / 2},
        {"r_shoulder_roll", 0.0, 0.0, -kPi / 2, -kPi / 2},
        {"r_shoulder_yaw", -0.015, -0.15228, -kPi / 2, -105.0 * kDeg},
        {"r_elbow", 0.015, 0.0, kPi / 2, 0.0},
        {"r_wrist_prosup", 0.0, -0.1413, kPi / 2, -kPi / 2},
        {"r_wrist_pitch", 0.0, 0.0, kPi / 2, kPi / 2},
        {"r_wrist_yaw", 0.0625, 0.02598, 0.0, kPi}}},
      {"left_arm",
       {{"torso_pitch", 0.032, 0.0, kPi / 2, 0.0},
        {"torso_roll", 0.0, -0.0055, kPi / 2, -kPi / 2},
        {"torso_yaw", 0.0233647, -0.1433, -kPi / 2, 105.0 * kDeg},
        {"l_shoulder_pitch", 0.0, 0.10774, -kPi / 2, kPi / 2},
        {"l_shoulder_roll", 0.0, 0.0, kPi / 2, -kPi / 2},
        {"l_shoulder_yaw", 0.015, 0.15228, -kPi / 2, 75.0 * kDeg},
        {"l_elbow", -0.015, 0.0, kPi / 2, 0.0},
        {"l_wrist_prosup", 0.0, 0.1413, kPi / 2, -kPi / 2},
        {"l_wrist_pitch", 0.0, 0.0, kPi / 2, kPi / 2},
        {"l_wrist_yaw", 0.0625, -0.02598, 0.0, 0.0}}},
      {"right_eye",
       {{"torso_pitch", 0.032, 0.0, kPi / 2, 0.0},
        {"torso_roll", 0.0, -0.0055, kPi / 2, -kPi / 2},
        {"torso_yaw", 0.00231, -0.1933, -kPi / 2, -kPi / 2},
        {"neck_pitch", 0.033, 0.0, kPi / 2, kPi / 2},
        {"neck_roll", 0.0, 0.001, -kPi / 2, -kPi / 2},
        {"neck_yaw", -0.054, 0.0825, -kPi / 2, kPi / 2},
        {"eyes_tilt", 0.0, 0.034, -kPi / 2, 0.0},
        {"r_eye_pan", 0.0, 0.0, kPi / 2, -kPi / 2}}},
      {"left_eye",
       {{"torso_pitch", 0.032, 0.0, kPi / 2, 0.0},
        {"torso_roll", 0.0, -0.0055, kPi / 2, -kPi / 2},
        {"torso_yaw", 0.00231, -0.1933, -kPi / 2, -kPi / 2},
        {"neck_pitch", 0.033, 0.0, kPi / 2, kPi / 2},
        {"neck_roll", 0.0, 0.001, -kPi / 2, -kPi / 2},
        {"neck_yaw", -0.054, 0.0825, -kPi / 2, kPi / 2},
        {"eyes_tilt", 0.0, -0.034, -kPi / 2, 0.0},
        {"l_eye_pan", 0.0, 0.0, kPi / 2, -kPi / 2}}},
  };
  return chains.at(name);
}

// The chain's end frame in the world: root pose (from MuJoCo: the base is not part of the DH
// tables) * iKin H0 * rows.
Eigen::Isometry3d dh_end_frame(const std::string& name, const Eigen::Isometry3d& root,
                               const std::map<std::string, double>& q) {
  Eigen::Matrix4d h0;
  h0 << 0, -1, 0, 0, 0, 0, -1, 0, 1, 0, 0, 0, 0, 0, 0, 1;
  Eigen::Isometry3d t = root * Eigen::Isometry3d(h0);
  for (const DhRow& row : chain(name)) t = t * dh(row, q.at(row.joint));
  return t;
}

Eigen::Isometry3d from_mujoco(const mjtNum* pos, const mjtNum* mat) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  Eigen::Matrix3d r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = mat[3 * i + j];
  t.linear() = r;
  t.translation() = Eigen::Vector3d(pos[0], pos[1], pos[2]);
  return t;
}

double rotation_angle(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a * b.transpose()).angle();
}

class RobotKinematics : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const auto description = load_robot_description(default_robot_urdf_path());
    MjcfFragment scene = robot_fragment(description, RobotModelOptions{});
    scene.worldbody += "<geom name='floor' type='plane' size='3 3 0.1'/>\n";
    model_ = compile_model_text(
                 compose_document(scene, "robot_kinematics",
                                  robot_compiler_settings() + "<option timestep='0.002'/>"))
                 .release();
  }
  static void TearDownTestSuite() { mj_deleteModel(model_); }
  static mjModel* model_;
};
mjModel* RobotKinematics::model_ = nullptr;

TEST_F(RobotKinematics, HandsAndEyeCamerasMatchTheDhTables) {
  const Robot robot(*model_);
  DataPtr data = make_data(*model_);
  std::mt19937 random(20260514);
  const int root = mj_name2id(model_, mjOBJ_BODY, "root_link");
  double worst_position = 0.0, worst_angle = 0.0;
  for (int trial = 0; trial < 25; ++trial) {
    std::map<std::string, double> q;
    for (const char* group : {"torso", "head", "eyes", "left_arm", "right_arm"}) {
      for (const auto& joint : robot.group(group)) {
        std::uniform_real_distribution<double> in_limits(robot.lower_limit(joint),
                                                         robot.upper_limit(joint));
        q[joint] = trial == 0 ? robot.clamp_to_limits(joint, 0.0) : in_limits(random);
        data->qpos[robot.qpos_address(joint)] = q[joint];
      }
    }
    mj_kinematics(model_, data.get());
    mj_camlight(model_, data.get());
    const Eigen::Isometry3d root_pose = from_mujoco(data->xpos + 3 * root, data->xmat + 9 * root);
    for (Side side : {Side::left, Side::right}) {
      const auto expected =
          dh_end_frame(side == Side::left ? "left_arm" : "right_arm", root_pose, q);
      const int site = robot.hand_site(side);
      const auto actual = from_mujoco(data->site_xpos + 3 * site, data->site_xmat + 9 * site);
      const double position_error = (expected.translation() - actual.translation()).norm();
      const double angle_error = rotation_angle(expected.linear(), actual.linear());
      EXPECT_LT(position_error, 1e-3) << "hand, trial " << trial;
      EXPECT_LT(angle_error, 1e-3) << "hand, trial " << trial;
      worst_position = std::max(worst_position, position_error);
      worst_angle = std::max(worst_angle, angle_error);

      const auto eye = dh_end_frame(side == Side::left ? "left_eye" : "right_eye", root_pose, q);
      const int cam = robot.eye_camera(side);
      const auto camera = from_mujoco(data->cam_xpos + 3 * cam, data->cam_xmat + 9 * cam);
      // The DH eye frame looks along +z with y down; the MuJoCo camera along -z with y up.
      Eigen::Matrix3d flip = Eigen::Vector3d(1, -1, -1).asDiagonal();
      const double eye_position_error = (eye.translation() - camera.translation()).norm();
      const double eye_angle_error = rotation_angle(eye.linear() * flip, camera.linear());
      EXPECT_LT(eye_position_error, 1e-3) << "eye, trial " << trial;
      EXPECT_LT(eye_angle_error, 1e-3) << "eye, trial " << trial;
      worst_position = std::max(worst_position, eye_position_error);
      worst_angle = std::max(worst_angle, eye_angle_error);
    }
    if (trial == 0) {
      // Zero posture: eyes 0.068 m apart (the iCub's stereo baseline), the right eye on the robot's
      // right (world -y), both looking forward (+x); the robot faces +x.
      const int l = robot.eye_camera(Side::left), r = robot.eye_camera(Side::right);
      const Eigen::Vector3d lp(data->cam_xpos + 3 * l), rp(data->cam_xpos + 3 * r);
      EXPECT_NEAR((lp - rp).norm(), 0.068, 1e-9);
      EXPECT_GT(lp.y(), rp.y());
      EXPECT_NEAR(-data->cam_xmat[9 * l + 8], 0.0, 1e-6);  // optical axis horizontal
      EXPECT_GT(-data->cam_xmat[9 * l + 2], 0.99);         // -z along world +x
    }
  }
  std::cout << "worst FK disagreement: " << worst_position * 1e3 << " mm, " << worst_angle * 1e3
            << " mrad\n";
}

TEST_F(RobotKinematics, CameraModelMatchesIntrinsicsAndProjects) {
  const Robot robot(*model_);
  DataPtr data = make_data(*model_);
  mj_forward(model_, data.get());
  const int cam = robot.eye_camera(Side::left);
  const perception::CameraIntrinsics k = camera_intrinsics(*model_, cam, 320, 240);
  EXPECT_NEAR(k.fx, 219.0, 1e-6);  // default RobotModelOptions.focal_length_px
  EXPECT_NEAR(k.fy, 219.0, 1e-6);
  EXPECT_DOUBLE_EQ(k.cx, 160.0);
  EXPECT_DOUBLE_EQ(k.cy, 120.0);
  const perception::CameraIntrinsics k2 = camera_intrinsics(*model_, cam, 640, 480);
  EXPECT_NEAR(k2.fx, 438.0, 1e-6);  // scales with the resolution
  const perception::CameraPose pose = camera_pose(*data, cam);
  // A point 0.5 m ahead, 0.1 m to the camera's right and 0.05 m up.
  const Eigen::Vector3d x = pose.rotation.col(0), y = pose.rotation.col(1),
                        z = pose.rotation.col(2);
  const Eigen::Vector3d point = pose.position - 0.5 * z + 0.1 * x + 0.05 * y;
  const auto pixel = perception::project(k, pose, point);
  ASSERT_TRUE(pixel);
  EXPECT_NEAR(pixel->x(), 160.0 + 219.0 * 0.1 / 0.5, 1e-6);
  EXPECT_NEAR(pixel->y(), 120.0 - 219.0 * 0.05 / 0.5, 1e-6);
  const Eigen::Vector3d ray = perception::back_project(k, pose, *pixel);
  EXPECT_NEAR(ray.dot((point - pose.position).normalized()), 1.0, 1e-12);
  EXPECT_FALSE(perception::project(k, pose, pose.position + 0.3 * z));  // behind the camera
  EXPECT_NEAR(k.matrix()(0, 2), 160.0, 1e-12);
}

TEST(EyeMapping, VersionVergenceRoundTrip) {
  const EyeVersionVergence angles{0.2, 0.3};
  const EyePans pans = eye_pans(angles);
  EXPECT_DOUBLE_EQ(pans.left, 0.2 + 0.15);   // left = version + vergence / 2
  EXPECT_DOUBLE_EQ(pans.right, 0.2 - 0.15);  // right = version - vergence / 2
  const EyeVersionVergence back = eye_version_vergence(pans);
  EXPECT_NEAR(back.version, 0.2, 1e-15);
  EXPECT_NEAR(back.vergence, 0.3, 1e-15);
}

TEST_F(RobotKinematics, ServosTrackTargetsAndPhysicsSpeed) {
  const Robot robot(*model_);
  DataPtr data = make_data(*model_);
  robot.hold_current_positions(*data);
  const std::map<std::string, std::vector<double>> targets = {
      {"right_arm", {-0.6, 0.5, 0.3, 1.2, 0.2, -0.3, 0.1}},
      {"left_arm", {-0.3, 0.8, -0.2, 0.8, -0.3, 0.0, -0.1}},
      {"torso", {0.1, 0.05, -0.2}},
      {"head", {-0.2, 0.1, 0.3}},
      {"eyes", {0.1, 0.2, -0.1}},
  };
  for (const auto& [group, values] : targets) robot.set_targets(*data, group, values);
  const std::clock_t start = std::clock();  // process CPU time: the machine may be shared
  const int steps = 1500;                   // 3 s
  for (int i = 0; i < steps; ++i) {
    robot.compensate_gravity(*model_, *data);
    mj_step(model_, data.get());
  }
  const double seconds = static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
  for (const auto& [group, values] : targets) {
    const auto q = robot.positions(*data, group);
    for (size_t k = 0; k < values.size(); ++k)
      EXPECT_NEAR(q[k], values[k], 0.005) << robot.group(group)[k];
  }
  std::cout << "physics, robot alone: " << steps / seconds << " steps/s of CPU time ("
            << steps * model_->opt.timestep / seconds << "x real time)\n";
}

}  // namespace
}  // namespace icub::sim
