#include "sim/objects/catalogue_sheet.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "common/error.hpp"
#include "sim/objects/object_fragment.hpp"
#include "sim/runtime/gl_context.hpp"
#include "sim/runtime/mujoco_model.hpp"

namespace icub::sim {
namespace {

constexpr double kSpacing = 2.0;  // metres between objects, so each view shows one object
constexpr int kColumnsInWorld = 8;
// Objects per MuJoCo model: with a hundred or more textured objects in one model, the views
// rendered through OSMesa showed the first objects untextured (white), so long lists are
// rendered in several models of this many objects.
constexpr std::size_t kObjectsPerModel = 64;

Eigen::Vector3d world_position(std::size_t i) {
  return {kSpacing * static_cast<double>(i % kColumnsInWorld),
          kSpacing * static_cast<double>(i / kColumnsInWorld), 0};
}

ModelPtr sheet_model(const std::vector<const ObjectSpec*>& objects,
                     const CatalogueSheetOptions& options, VirtualFiles& files) {
  MjcfFragment scene;
  scene.worldbody =
      "  <light pos='0 0 5' dir='0 0 -1' directional='true' diffuse='0.7 0.7 0.7'/>\n"
      "  <geom name='floor' type='plane' size='100 100 0.1' rgba='0.3 0.32 0.36 1'/>\n";
  for (std::size_t i = 0; i < objects.size(); ++i) {
    scene.append(object_fragment(*objects[i], {.body_name = "sheet_" + std::to_string(i),
                                               .position = world_position(i),
                                               .free_joint = false,
                                               .variation_seed = options.variation_seed}));
  }
  std::ostringstream header;
  header << "<compiler exactmeshinertia='true'/>\n"
         << "<statistic extent='1' center='0 0 0'/>\n"  // znear = 1 cm whatever the layout
         << "<visual><global offwidth='" << options.tile << "' offheight='" << options.tile
         << "'/><headlight ambient='0.35 0.35 0.35' diffuse='0.4 0.4 0.4'/></visual>";
  files.add("sheet.xml", compose_document(scene, "catalogue_sheet", header.str()));
  for (const auto& [name, bytes] : scene.files) files.add(name, bytes);
  return compile_model(files, "sheet.xml");
}

cv::Mat read_view(const mjrRect& viewport, mjrContext& context) {
  cv::Mat image(viewport.height, viewport.width, CV_8UC3);
  mjr_readPixels(image.data, nullptr, viewport, &context);
  cv::flip(image, image, 0);  // MuJoCo's rows come bottom-up
  return image;
}

}  // namespace

void CatalogueSheetOptions::check() const {
  auto require = [](bool ok, const char* field, const char* message) {
    if (!ok) throw Error(message).field(std::string("CatalogueSheetOptions.") + field);
  };
  require(tile >= 16 && tile <= 1024, "tile", "must lie in [16, 1024]");
  require(columns >= 1 && columns <= 64, "columns", "must lie in [1, 64]");
  require(elevation_degrees > -90 && elevation_degrees < 0, "elevation_degrees",
          "must lie in (-90, 0)");
  require(distance_per_size > 0, "distance_per_size", "must be positive");
  require(min_distance > 0.05 && min_distance <= max_distance && max_distance < kSpacing / 2,
          "min_distance", "needs 0.05 < min_distance <= max_distance < 1");
}

namespace {

// Renders objects[0..] (sheet positions first_index + j) from one model into the sheet.
void render_batch(const std::vector<const ObjectSpec*>& objects, std::size_t first_index,
                  const CatalogueSheetOptions& options, int columns, int cell_h,
                  CatalogueSheet& sheet) {
  VirtualFiles files;
  ModelPtr model = sheet_model(objects, options, files);
  DataPtr data = make_data(*model);
  mj_forward(model.get(), data.get());

  mjvScene scene;
  mjv_defaultScene(&scene);
  mjv_makeScene(model.get(), &scene, 8000);
  mjrContext context;
  mjr_defaultContext(&context);
  mjr_makeContext(model.get(), &context, mjFONTSCALE_100);
  mjr_setBuffer(mjFB_OFFSCREEN, &context);
  mjvOption visual;
  mjv_defaultOption(&visual);
  mjvCamera camera;
  mjv_defaultCamera(&camera);
  camera.type = mjCAMERA_FREE;
  const mjrRect viewport{0, 0, options.tile, options.tile};

  for (std::size_t j = 0; j < objects.size(); ++j) {
    const std::size_t i = first_index + j;
    const ObjectSpec& o = *objects[j];
    const Eigen::Vector3d at = world_position(j);
    camera.lookat[0] = at.x();
    camera.lookat[1] = at.y();
    camera.lookat[2] = o.size.z() / 2;
    camera.distance = std::clamp(options.distance_per_size * o.size.maxCoeff(),
                                 options.min_distance, options.max_distance);
    camera.azimuth = options.azimuth_degrees;
    camera.elevation = options.elevation_degrees;
    scene.flags[mjRND_SHADOW] = 0;

    ObjectView view{o.name, {}, {}, 0, 0};
    scene.flags[mjRND_SEGMENT] = 0;
    scene.flags[mjRND_IDCOLOR] = 0;
    mjv_updateScene(model.get(), data.get(), &visual, nullptr, &camera, mjCAT_ALL, &scene);
    mjr_render(viewport, &scene, &context);
    cv::cvtColor(read_view(viewport, context), view.rgb, cv::COLOR_RGB2BGR);

    scene.flags[mjRND_SEGMENT] = 1;
    scene.flags[mjRND_IDCOLOR] = 1;
    mjv_updateScene(model.get(), data.get(), &visual, nullptr, &camera, mjCAT_ALL, &scene);
    mjr_render(viewport, &scene, &context);
    const cv::Mat ids = read_view(viewport, context);
    const int body = mj_name2id(model.get(), mjOBJ_BODY, ("sheet_" + std::to_string(j)).c_str());
    view.mask = cv::Mat::zeros(options.tile, options.tile, CV_8U);
    for (int y = 0; y < options.tile; ++y) {
      for (int x = 0; x < options.tile; ++x) {
        const cv::Vec3b p = ids.at<cv::Vec3b>(y, x);
        const int segid = p[0] + 256 * p[1] + 65536 * p[2] - 1;  // MuJoCo packs segid + 1 in RGB
        if (segid < 0 || segid >= scene.ngeom) continue;
        const mjvGeom& g = scene.geoms[segid];
        if (g.objtype == mjOBJ_GEOM && model->geom_bodyid[g.objid] == body)
          view.mask.at<uchar>(y, x) = 255;
      }
    }
    view.coverage = cv::countNonZero(view.mask) / static_cast<double>(view.mask.total());
    const cv::Scalar object_mean = cv::mean(view.rgb, view.mask);
    const cv::Scalar floor_mean = cv::mean(view.rgb, 255 - view.mask);
    for (int k = 0; k < 3; ++k) view.contrast += std::abs(object_mean[k] - floor_mean[k]);

    const int column = static_cast<int>(i) % columns;
    const int row = static_cast<int>(i) / columns;
    view.rgb.copyTo(
        sheet.image(cv::Rect(column * options.tile, row * cell_h, options.tile, options.tile)));
    if (options.labels) {
      cv::putText(sheet.image, o.name,
                  cv::Point(column * options.tile + 3, row * cell_h + cell_h - 4),
                  cv::FONT_HERSHEY_PLAIN, 0.8, cv::Scalar(40, 40, 40), 1, cv::LINE_AA);
    }
    sheet.views.push_back(std::move(view));
  }
  mjr_freeContext(&context);
  mjv_freeScene(&scene);
}

}  // namespace

CatalogueSheet render_catalogue_sheet(const std::vector<const ObjectSpec*>& objects,
                                      const CatalogueSheetOptions& options) {
  options.check();
  if (objects.empty()) throw Error("no objects to render").field("objects");
  GlContext gl;
  const int columns = std::min(options.columns, static_cast<int>(objects.size()));
  const int rows = (static_cast<int>(objects.size()) + columns - 1) / columns;
  const int label_height = options.labels ? 14 : 0;
  const int cell_h = options.tile + label_height;
  CatalogueSheet sheet;
  sheet.image = cv::Mat(rows * cell_h, columns * options.tile, CV_8UC3, cv::Scalar(255, 255, 255));
  for (std::size_t start = 0; start < objects.size(); start += kObjectsPerModel) {
    const std::vector<const ObjectSpec*> batch(
        objects.begin() + static_cast<std::ptrdiff_t>(start),
        objects.begin() +
            static_cast<std::ptrdiff_t>(std::min(objects.size(), start + kObjectsPerModel)));
    render_batch(batch, start, options, columns, cell_h, sheet);
  }
  return sheet;
}

}  // namespace icub::sim
