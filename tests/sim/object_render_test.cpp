// Renders every catalogue object once through OSMesa (one model with all objects on a floor,
// one 96×96 view each) and checks that it is visible: its pixels (from MuJoCo's segmentation
// render) cover a fair part of the view and their mean colour stands out from the floor. Writes
// the views as a contact sheet, catalogue.png, in the working directory (the build's tests/).
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "sim/gl_context.hpp"
#include "sim/mujoco_model.hpp"
#include "sim/object_catalogue.hpp"
#include "sim/object_fragment.hpp"

namespace icub::sim {
namespace {

constexpr int kTile = 96;
constexpr double kSpacing = 1.6;  // metres between objects, so each view shows one object

struct View {
  cv::Mat rgb;   // CV_8UC3, BGR, top row first
  cv::Mat mask;  // CV_8U, 255 where the pixel shows the object
};

class CatalogueRender : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const auto& objects = ObjectCatalogue::builtin().objects();
    MjcfFragment scene;
    scene.worldbody =
        "  <light pos='0 0 5' dir='0 0 -1' directional='true' diffuse='0.7 0.7 0.7'/>\n"
        "  <geom name='floor' type='plane' size='40 40 0.1' rgba='0.3 0.32 0.36 1'/>\n";
    for (std::size_t i = 0; i < objects.size(); ++i) {
      const ObjectSpec& o = objects[i];
      scene.append(object_fragment(o, {.body_name = "obj_" + o.name,
                                       .position = position(static_cast<int>(i)),
                                       .free_joint = false}));
    }
    files_ = new VirtualFiles;
    files_->add(
        "sheet.xml",
        compose_document(scene, "sheet",
                         "<statistic extent='1' center='0 0 0'/>"
                         "<visual><global offwidth='96' offheight='96'/>"
                         "<headlight ambient='0.35 0.35 0.35' diffuse='0.4 0.4 0.4'/></visual>"));
    for (const auto& [name, bytes] : scene.files) files_->add(name, bytes);
    model_ = compile_model(*files_, "sheet.xml").release();
  }
  static void TearDownTestSuite() {
    mj_deleteModel(model_);
    delete files_;
  }
  static Eigen::Vector3d position(int i) { return {kSpacing * (i % 8), kSpacing * (i / 8), 0}; }

  static VirtualFiles* files_;
  static mjModel* model_;
};
VirtualFiles* CatalogueRender::files_ = nullptr;
mjModel* CatalogueRender::model_ = nullptr;

TEST_F(CatalogueRender, EveryObjectIsVisibleAndStandsOutFromTheFloor) {
  GlContext gl;
  DataPtr data = make_data(*model_);
  mj_forward(model_, data.get());
  mjvScene scn;
  mjv_defaultScene(&scn);
  mjv_makeScene(model_, &scn, 4000);
  mjrContext con;
  mjr_defaultContext(&con);
  mjr_makeContext(model_, &con, mjFONTSCALE_100);
  mjr_setBuffer(mjFB_OFFSCREEN, &con);
  mjvOption opt;
  mjv_defaultOption(&opt);
  mjvCamera cam;
  mjv_defaultCamera(&cam);
  const mjrRect viewport{0, 0, kTile, kTile};
  std::vector<unsigned char> pixels(3 * kTile * kTile);

  const auto& objects = ObjectCatalogue::builtin().objects();
  const int columns = 8;
  const int rows = (static_cast<int>(objects.size()) + columns - 1) / columns;
  cv::Mat sheet(rows * kTile, columns * kTile, CV_8UC3, cv::Scalar(255, 255, 255));
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const ObjectSpec& o = objects[i];
    SCOPED_TRACE(o.name);
    const Eigen::Vector3d at = position(static_cast<int>(i));
    cam.lookat[0] = at.x();
    cam.lookat[1] = at.y();
    cam.lookat[2] = o.size.z() / 2;
    cam.distance = std::clamp(2.4 * o.size.maxCoeff(), 0.3, 0.6);  // the 0.3–0.6 m of the eyes
    cam.azimuth = 200;  // from the front (+x) and a little to the side
    cam.elevation = -35;
    View view;
    for (int pass = 0; pass < 2; ++pass) {
      scn.flags[mjRND_SEGMENT] = pass == 1;
      scn.flags[mjRND_IDCOLOR] = pass == 1;
      scn.flags[mjRND_SHADOW] = 0;
      mjv_updateScene(model_, data.get(), &opt, nullptr, &cam, mjCAT_ALL, &scn);
      mjr_render(viewport, &scn, &con);
      mjr_readPixels(pixels.data(), nullptr, viewport, &con);
      cv::Mat image(kTile, kTile, CV_8UC3, pixels.data());
      cv::flip(image, image, 0);  // MuJoCo's rows come bottom-up
      if (pass == 0) {
        cv::cvtColor(image, view.rgb, cv::COLOR_RGB2BGR);
        continue;
      }
      const int body = mj_name2id(model_, mjOBJ_BODY, ("obj_" + o.name).c_str());
      view.mask = cv::Mat::zeros(kTile, kTile, CV_8U);
      for (int y = 0; y < kTile; ++y) {
        for (int x = 0; x < kTile; ++x) {
          const cv::Vec3b p = image.at<cv::Vec3b>(y, x);
          const int segid = p[0] + 256 * p[1] + 65536 * p[2] - 1;
          if (segid < 0 || segid >= scn.ngeom) continue;
          const mjvGeom& g = scn.geoms[segid];
          if (g.objtype == mjOBJ_GEOM && model_->geom_bodyid[g.objid] == body)
            view.mask.at<uchar>(y, x) = 255;
        }
      }
    }
    const double coverage = cv::countNonZero(view.mask) / static_cast<double>(kTile * kTile);
    EXPECT_GT(coverage, 0.015);
    EXPECT_LT(coverage, 0.9);
    const cv::Scalar object_mean = cv::mean(view.rgb, view.mask);
    const cv::Scalar floor_mean = cv::mean(view.rgb, 255 - view.mask);
    const double contrast = std::abs(object_mean[0] - floor_mean[0]) +
                            std::abs(object_mean[1] - floor_mean[1]) +
                            std::abs(object_mean[2] - floor_mean[2]);
    EXPECT_GT(contrast, 25.0) << "object mean " << object_mean << ", floor mean " << floor_mean;
    view.rgb.copyTo(sheet(cv::Rect((i % columns) * kTile, (i / columns) * kTile, kTile, kTile)));
  }
  mjr_freeContext(&con);
  mjv_freeScene(&scn);
  EXPECT_TRUE(cv::imwrite("catalogue.png", sheet));
}

}  // namespace
}  // namespace icub::sim
