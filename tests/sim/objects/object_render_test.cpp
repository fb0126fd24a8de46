// Renders every catalogue object once through OSMesa (render_catalogue_sheet: all objects in
// one model, one 96×96 view each from 0.3–0.6 m) and checks that each is visible: its pixels
// (from MuJoCo's segmentation render) cover a fair part of the view and their mean colour stands
// out from the floor; views of different objects differ. Writes the sheet as catalogue.png in
// the working directory (the build's tests/ folder under CTest).
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "common/error.hpp"
#include "sim/objects/catalogue_sheet.hpp"
#include "sim/objects/object_catalogue.hpp"

namespace icub::sim {
namespace {

TEST(CatalogueSheet, EveryObjectIsVisibleAndStandsOutFromTheFloor) {
  std::vector<const ObjectSpec*> all;
  for (const ObjectSpec& o : ObjectCatalogue::builtin().objects()) all.push_back(&o);
  const CatalogueSheet sheet = render_catalogue_sheet(all);
  ASSERT_EQ(sheet.views.size(), all.size());
  EXPECT_EQ(sheet.image.cols, 8 * 96);
  for (std::size_t i = 0; i < all.size(); ++i) {
    const ObjectView& view = sheet.views[i];
    SCOPED_TRACE(view.name);
    EXPECT_EQ(view.name, all[i]->name);
    EXPECT_GT(view.coverage, 0.015);  // thin hammers and bananas cover ≈ 3 %
    EXPECT_LT(view.coverage, 0.9);
    EXPECT_GT(view.contrast, 25.0);
    if (i > 0) {
      EXPECT_GT(cv::norm(view.rgb, sheet.views[i - 1].rgb, cv::NORM_L1) / view.rgb.total(), 2.0);
    }
  }
  EXPECT_TRUE(cv::imwrite("catalogue.png", sheet.image));
}

TEST(CatalogueSheet, BadOptionsAndNoObjectsAreErrors) {
  EXPECT_THROW(render_catalogue_sheet({}), Error);
  const ObjectSpec* ball = &ObjectCatalogue::builtin().get("ball_1");
  EXPECT_THROW(render_catalogue_sheet({ball}, {.tile = 4}), Error);
  EXPECT_THROW(render_catalogue_sheet({ball}, {.elevation_degrees = 10}), Error);
}

}  // namespace
}  // namespace icub::sim
