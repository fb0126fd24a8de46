// One real use of each dependency, so that a broken or missing install fails CI loudly.
#include <gtest/gtest.h>
#include <linear.h>
#include <mujoco/mujoco.h>
#include <urdf_parser/urdf_parser.h>
#include <yaml-cpp/yaml.h>

extern "C" {
#include <vl/dsift.h>
}

#include <Eigen/Dense>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "common/error.hpp"
#include "sim/runtime/gl_context.hpp"
#include "sim/runtime/mujoco_model.hpp"

namespace {

constexpr const char* kFallingBox = R"(
<mujoco>
  <visual><global offwidth="64" offheight="48"/></visual>
  <worldbody>
    <light pos="0 0 3"/>
    <geom type="plane" size="1 1 0.1" rgba="0.2 0.3 0.8 1"/>
    <body pos="0 0 0.5"><freejoint/><geom type="box" size="0.1 0.1 0.1" rgba="0.9 0.1 0.1 1"/></body>
    <camera name="eye" pos="0 -1 0.6" xyaxes="1 0 0 0 0.4 1"/>
  </worldbody>
</mujoco>)";

TEST(Dependencies, MujocoCompilesAndStepsAModel) {
  auto model = icub::sim::compile_model_text(kFallingBox);
  auto data = icub::sim::make_data(*model);
  const double z0 = data->qpos[2];
  for (int i = 0; i < 500; ++i) mj_step(model.get(), data.get());
  EXPECT_NEAR(z0, 0.5, 1e-9);
  EXPECT_NEAR(data->qpos[2], 0.1, 0.01) << "the box should have fallen onto the plane";
}

TEST(Dependencies, MujocoRejectsABadModelWithAnError) {
  EXPECT_THROW(icub::sim::compile_model_text("<mujoco><worldbody><geom type='nosuch'/>"),
               icub::Error);
}

TEST(Dependencies, OsMesaRendersAFrameWithMujoco) {
  auto model = icub::sim::compile_model_text(kFallingBox);
  auto data = icub::sim::make_data(*model);
  mj_forward(model.get(), data.get());
  icub::sim::GlContext gl;
  mjvScene scene;
  mjvCamera camera;
  mjvOption option;
  mjrContext context;
  mjv_defaultScene(&scene);
  mjv_defaultCamera(&camera);
  mjv_defaultOption(&option);
  mjr_defaultContext(&context);
  mjv_makeScene(model.get(), &scene, 100);
  mjr_makeContext(model.get(), &context, mjFONTSCALE_100);
  mjr_setBuffer(mjFB_OFFSCREEN, &context);
  camera.type = mjCAMERA_FIXED;
  camera.fixedcamid = 0;
  const mjrRect viewport{0, 0, 64, 48};
  mjv_updateScene(model.get(), data.get(), &option, nullptr, &camera, mjCAT_ALL, &scene);
  mjr_render(viewport, &scene, &context);
  std::vector<unsigned char> rgb(64 * 48 * 3);
  mjr_readPixels(rgb.data(), nullptr, viewport, &context);
  mjr_freeContext(&context);
  mjv_freeScene(&scene);
  int reddish = 0;
  int bluish = 0;
  for (size_t i = 0; i < rgb.size(); i += 3) {
    reddish += rgb[i] > 120 && rgb[i + 1] < 80 && rgb[i + 2] < 80;
    bluish += rgb[i + 2] > rgb[i] + 30;
  }
  EXPECT_GT(reddish, 20) << "the red box should be in view";
  EXPECT_GT(bluish, 200) << "the blue floor should be in view";
}

TEST(Dependencies, VlfeatDenseSiftOnAnEdgeImage) {
  const int width = 48, height = 48;
  std::vector<float> image(width * height, 0.0f);
  for (int y = 0; y < height; ++y)
    for (int x = width / 2; x < width; ++x) image[y * width + x] = 1.0f;
  VlDsiftFilter* filter = vl_dsift_new_basic(width, height, 4, 4);
  vl_dsift_set_flat_window(filter, true);
  vl_dsift_process(filter, image.data());
  const int count = vl_dsift_get_keypoint_num(filter);
  const int size = vl_dsift_get_descriptor_size(filter);
  float max_value = 0.0f;
  for (int i = 0; i < count * size; ++i)
    max_value = std::max(max_value, vl_dsift_get_descriptors(filter)[i]);
  vl_dsift_delete(filter);
  EXPECT_EQ(size, 128);
  EXPECT_GT(count, 10);
  EXPECT_GT(max_value, 0.1f) << "an edge must give non-zero gradient histograms";
}

TEST(Dependencies, LiblinearSeparatesAToySet) {
  std::vector<std::vector<feature_node>> rows;
  std::vector<double> labels;
  for (int i = 0; i < 40; ++i) {
    const double side = i % 2 == 0 ? 1.0 : -1.0;
    rows.push_back({{1, side * (1.0 + 0.01 * i)}, {2, 0.3 * ((i * 7) % 5 - 2)}, {-1, 0}});
    labels.push_back(side);
  }
  std::vector<feature_node*> pointers;
  for (auto& row : rows) pointers.push_back(row.data());
  problem prob{};
  prob.l = static_cast<int>(rows.size());
  prob.n = 2;
  prob.y = labels.data();
  prob.x = pointers.data();
  prob.bias = -1;
  parameter param{};
  param.solver_type = L2R_L2LOSS_SVC_DUAL;
  param.C = 1;
  param.eps = 0.1;
  set_print_string_function([](const char*) {});
  ASSERT_EQ(check_parameter(&prob, &param), nullptr);
  model* trained = train(&prob, &param);
  feature_node positive[] = {{1, 2.0}, {2, 0.0}, {-1, 0}};
  feature_node negative[] = {{1, -2.0}, {2, 0.0}, {-1, 0}};
  EXPECT_EQ(predict(trained, positive), 1.0);
  EXPECT_EQ(predict(trained, negative), -1.0);
  free_and_destroy_model(&trained);
}

TEST(Dependencies, OpenCvEncodesAndDecodesPng) {
  cv::Mat image(20, 30, CV_8UC3, cv::Scalar(10, 20, 30));
  cv::circle(image, {15, 10}, 5, cv::Scalar(200, 100, 50), -1);
  std::vector<unsigned char> png;
  ASSERT_TRUE(cv::imencode(".png", image, png));
  cv::Mat decoded = cv::imdecode(png, cv::IMREAD_COLOR);
  EXPECT_EQ(cv::norm(image, decoded, cv::NORM_INF), 0.0);
}

TEST(Dependencies, UrdfdomParsesAJointChain) {
  auto model = urdf::parseURDF(R"(<robot name="r">
      <link name="a"/><link name="b"/>
      <joint name="j" type="revolute"><parent link="a"/><child link="b"/>
        <axis xyz="0 0 1"/><limit lower="-1" upper="2" effort="1" velocity="1"/></joint>
    </robot>)");
  ASSERT_TRUE(model);
  auto joint = model->getJoint("j");
  ASSERT_TRUE(joint);
  EXPECT_DOUBLE_EQ(joint->limits->upper, 2.0);
}

TEST(Dependencies, YamlJsonAndEigen) {
  YAML::Node node = YAML::Load("objects: [{name: car, size: [0.1, 0.05]}]");
  EXPECT_EQ(node["objects"][0]["name"].as<std::string>(), "car");
  nlohmann::json json = nlohmann::json::parse(R"({"k": [1, 2, 3]})");
  EXPECT_EQ(json["k"][2].get<int>(), 3);
  Eigen::Matrix2d a;
  a << 2, 1, 1, 3;
  Eigen::Vector2d x = a.ldlt().solve(Eigen::Vector2d(3, 4));
  EXPECT_NEAR((a * x - Eigen::Vector2d(3, 4)).norm(), 0.0, 1e-12);
}

}  // namespace
