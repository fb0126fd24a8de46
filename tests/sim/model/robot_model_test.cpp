// The robot description loader and the generated MuJoCo model: the twin's URDF loads, carries
// the joint groups, compiles in MuJoCo with both eye cameras and an actuator per driven joint;
// a malformed URDF or a missing joint is an error naming the file and the joint.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>

#include "common/error.hpp"
#include "sim/model/robot_description.hpp"
#include "sim/model/robot_fragment.hpp"
#include "sim/runtime/mujoco_model.hpp"

namespace icub::sim {
namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

ModelPtr compile_robot(const RobotModelOptions& options = {}) {
  const auto description = load_robot_description(default_robot_urdf_path());
  const MjcfFragment fragment = robot_fragment(description, options);
  return compile_model_text(compose_document(
      fragment, "robot", robot_compiler_settings() + "<option timestep=\"0.002\"/>"));
}

TEST(RobotDescription, TwinUrdfHasAllJointGroupsWithLimits) {
  const auto description = load_robot_description(default_robot_urdf_path());
  EXPECT_EQ(description.root_link, "root_link");
  for (const auto& [group, joints] : required_joint_groups()) {
    for (const auto& name : joints) {
      const JointSpec& joint = description.joint(name);
      EXPECT_TRUE(joint.moves()) << name;
      EXPECT_LT(joint.lower, joint.upper) << name;
    }
  }
  // The iCub's limits (docs/robot.md#kinematics), e.g. the elbow 5.5..106 deg and the neck pitch
  // -30..22 deg.
  EXPECT_NEAR(description.joint("r_elbow").lower, 5.5 * M_PI / 180, 1e-9);
  EXPECT_NEAR(description.joint("r_elbow").upper, 106.0 * M_PI / 180, 1e-8);
  EXPECT_NEAR(description.joint("neck_pitch").lower, -30.0 * M_PI / 180, 1e-9);
  double mass = 0.0;
  for (const auto& link : description.links)
    if (link.inertial && link.name != "stand") mass += link.inertial->mass;
  EXPECT_GT(mass, 22.0);
  EXPECT_LT(mass, 25.0);
}

TEST(RobotDescription, MissingRequiredJointIsNamed) {
  std::string text = read_text(default_robot_urdf_path());
  // Rename the joint r_elbow: the loader must name it.
  text =
      std::regex_replace(text, std::regex("<joint name=\"r_elbow\""), "<joint name=\"r_elbow_x\"");
  try {
    parse_robot_description(text, "broken.urdf");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.file().value_or(""), "broken.urdf");
    EXPECT_EQ(e.field().value_or(""), "joint r_elbow");
  }
}

// An icub-models URDF names its hand joints `r_hand_index_1_joint`: they are renamed to the
// twin's names (and the renaming recorded), so the hands work; other joints are untouched.
TEST(RobotDescription, OfficialHandJointNamesAreMapped) {
  std::string text = read_text(default_robot_urdf_path());
  text = std::regex_replace(text, std::regex("<joint name=\"([lr]_hand_[a-z]+_[0-9])\""),
                            "<joint name=\"$1_joint\"");
  ASSERT_NE(text.find("r_hand_thumb_0_joint"), std::string::npos);
  const RobotDescription description = parse_robot_description(text, "icub-models.urdf");
  EXPECT_TRUE(description.has_joint("r_hand_thumb_0"));
  EXPECT_TRUE(description.has_joint("l_hand_little_2"));
  EXPECT_FALSE(description.has_joint("r_hand_thumb_0_joint"));
  EXPECT_EQ(description.renamed_joints.size(), 22u);  // 11 per hand
  const auto renamed =
      std::find(description.renamed_joints.begin(), description.renamed_joints.end(),
                std::pair<std::string, std::string>{"r_hand_index_1_joint", "r_hand_index_1"});
  EXPECT_NE(renamed, description.renamed_joints.end());
  EXPECT_TRUE(description.has_joint("r_elbow"));
  // The twin's own file needs no renaming.
  EXPECT_TRUE(load_robot_description(default_robot_urdf_path()).renamed_joints.empty());
}

TEST(RobotDescription, JointWithoutValidLimitsIsNamed) {
  std::string text = read_text(default_robot_urdf_path());
  text =
      std::regex_replace(text, std::regex("(<joint name=\"neck_yaw\" type=\")revolute"), "$1fixed");
  try {
    parse_robot_description(text, "fixed_neck.urdf");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.field().value_or(""), "joint neck_yaw");
  }
}

TEST(RobotDescription, MalformedOrMissingFileIsAnError) {
  try {
    parse_robot_description("<robot name='x'><link name='a'/><joint", "bad.urdf");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.file().value_or(""), "bad.urdf");
    EXPECT_NE(std::string(e.what()).find("malformed URDF"), std::string::npos);
  }
  EXPECT_THROW(load_robot_description("/nonexistent/robot.urdf"), Error);
}

// A mesh name longer than the file system allows is a mesh not found beside the URDF, not an
// exception from the file system escaping the loader.
TEST(RobotDescription, OverlongMeshNameIsNotFoundRatherThanACrash) {
  std::string text = read_text(default_robot_urdf_path());
  const std::string name = "meshes/" + std::string(5000, 'a') + ".stl";
  const auto link = text.find("<link name=\"root_link\">");
  ASSERT_NE(link, std::string::npos);
  text.insert(link + std::string("<link name=\"root_link\">").size(),
              "<visual><geometry><mesh filename=\"" + name + "\"/></geometry></visual>");
  const RobotDescription description = parse_robot_description(text, "/tmp/long/robot.urdf");
  const auto root = std::find_if(description.links.begin(), description.links.end(),
                                 [](const LinkSpec& l) { return l.name == "root_link"; });
  ASSERT_NE(root, description.links.end());
  ASSERT_FALSE(root->visuals.empty());
  EXPECT_EQ(root->visuals.front().mesh_file, "/tmp/long/" + name);
}

TEST(RobotModel, CompilesWithCamerasActuatorsAndCoupling) {
  const ModelPtr model = compile_robot();
  ASSERT_TRUE(model);
  EXPECT_GE(mj_name2id(model.get(), mjOBJ_CAMERA, kLeftEyeCamera), 0);
  EXPECT_GE(mj_name2id(model.get(), mjOBJ_CAMERA, kRightEyeCamera), 0);
  const auto description = load_robot_description(default_robot_urdf_path());
  int driven = 0;
  for (const auto& [group, joints] : required_joint_groups()) {
    for (const auto& name : joints) {
      EXPECT_GE(mj_name2id(model.get(), mjOBJ_JOINT, name.c_str()), 0) << name;
      if (name.find("_little_") == std::string::npos) {
        EXPECT_GE(mj_name2id(model.get(), mjOBJ_ACTUATOR, name.c_str()), 0) << name;
        ++driven;
      }
    }
  }
  EXPECT_EQ(model->nu, driven);
  EXPECT_EQ(model->neq, 4);  // ring-little couplings of both hands
  // fovy = 2 atan(H / (2 fy)) = 2 atan(240 / 438) ≈ 57.3 deg.
  const int eye = mj_name2id(model.get(), mjOBJ_CAMERA, kLeftEyeCamera);
  EXPECT_NEAR(model->cam_fovy[eye], 2.0 * std::atan(240.0 / 438.0) * 180.0 / M_PI, 1e-6);
  EXPECT_GE(mj_name2id(model.get(), mjOBJ_SITE, "r_hand_dh_frame"), 0);
  EXPECT_GE(mj_name2id(model.get(), mjOBJ_SITE, "l_hand_thumb_tip"), 0);
}

TEST(RobotModel, OptionsAreChecked) {
  RobotModelOptions options;
  options.focal_length_px = 0.0;
  try {
    options.check();
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.field().value_or(""), "RobotModelOptions.focal_length_px");
  }
  options = {};
  options.arm.kp = -1;
  EXPECT_THROW(options.check(), Error);
  options = {};
  options.left_eye_frame = "no_such_link";
  const auto description = load_robot_description(default_robot_urdf_path());
  EXPECT_THROW(robot_fragment(description, options), Error);
}

TEST(RobotModel, EnvironmentVariableOverridesModelsDirectory) {
  ::setenv("ICUB_TWIN_MODELS_DIR", "/tmp/elsewhere", 1);
  EXPECT_EQ(default_robot_urdf_path(), "/tmp/elsewhere/icub/icub.urdf");
  ::unsetenv("ICUB_TWIN_MODELS_DIR");
  EXPECT_TRUE(std::filesystem::exists(default_robot_urdf_path()));
}

}  // namespace
}  // namespace icub::sim
