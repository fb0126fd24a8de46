#include "scenarios/first_light.hpp"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "recognition/image.hpp"
#include "sim/gl_context.hpp"
#include "sim/mujoco_model.hpp"

namespace icub::scenarios {

FirstLightResult run_first_light(int width, int height) {
  const std::string mjcf = R"(
<mujoco>
  <visual><global offwidth=")" +
                           std::to_string(width) + R"(" offheight=")" + std::to_string(height) +
                           R"("/></visual>
  <worldbody>
    <light pos="0 -0.5 2" dir="0 0.3 -1"/>
    <geom type="plane" size="2 2 0.1" rgba="0.5 0.5 0.55 1"/>
    <geom name="table" type="box" pos="0.4 0 0.35" size="0.3 0.5 0.02" rgba="0.6 0.45 0.3 1"/>
    <body pos="0.35 0 0.6"><freejoint/><geom type="box" size="0.04 0.03 0.05" rgba="0.9 0.2 0.1 1"/></body>
    <camera name="eye" pos="0 0 0.75" xyaxes="0 -1 0 0.5 0 1"/>
  </worldbody>
</mujoco>)";
  auto model = sim::compile_model_text(mjcf);
  auto data = sim::make_data(*model);
  while (data->time < 1.0) mj_step(model.get(), data.get());

  sim::GlContext gl;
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
  const mjrRect viewport{0, 0, width, height};
  mjv_updateScene(model.get(), data.get(), &option, nullptr, &camera, mjCAT_ALL, &scene);
  mjr_render(viewport, &scene, &context);
  cv::Mat rgb_bottom_up(height, width, CV_8UC3);
  mjr_readPixels(rgb_bottom_up.data, nullptr, viewport, &context);
  mjr_freeContext(&context);
  mjv_freeScene(&scene);

  FirstLightResult result;
  cv::Mat rgb;
  cv::flip(rgb_bottom_up, rgb, 0);  // OpenGL rows come bottom-up
  cv::cvtColor(rgb, result.rgb, cv::COLOR_RGB2BGR);
  result.simulated_seconds = data->time;
  result.object_height_m = data->qpos[2];
  result.mean_intensity = cv::mean(recognition::to_grey_float(result.rgb))[0];
  result.gl_renderer = gl.renderer();
  return result;
}

}  // namespace icub::scenarios
