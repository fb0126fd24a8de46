// Tests of the catalogue's "icwt" set (the iCubWorld Transformations objects): exactly its 20
// categories in part order, 10 instances each named "<category><N>", no '_' in a category, ids
// 300 + 10 k + (N - 1) unique and clear of the other sets, every object builds into closed parts
// that fill its bounding box, the YAML section equals what its generator script writes, and every
// object compiles in MuJoCo and shows in the segmentation render.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "sim/objects/catalogue_sheet.hpp"
#include "sim/objects/object_catalogue.hpp"
#include "sim/objects/object_shapes.hpp"
#include "sim/objects/procedural_mesh.hpp"
#include "support/run_command.hpp"

namespace icub::sim {
namespace {

// The four parts of the dataset, five categories each; the order gives the ids.
const std::vector<std::string> kCategories{
    "book",       "cellphone", "mouse",      "pencilcase", "ringbinder",     // part 1
    "hairbrush",  "hairclip",  "perfume",    "sunglasses", "wallet",         // part 2
    "flower",     "glass",     "mug",        "remote",     "soapdispenser",  // part 3
    "bodylotion", "ovenglove", "sodabottle", "sprayer",    "squeezer"        // part 4
};

const ObjectCatalogue& catalogue() {
  return ObjectCatalogue::builtin();
}

TEST(IcwtCatalogue, HasTheTwentyCategoriesInPartOrderWithTenInstancesEach) {
  EXPECT_EQ(catalogue().categories("icwt"), kCategories);
  EXPECT_EQ(catalogue().in_set("icwt").size(), 200u);
  for (std::size_t k = 0; k < kCategories.size(); ++k) {
    const std::string& category = kCategories[k];
    SCOPED_TRACE(category);
    EXPECT_EQ(category.find('_'), std::string::npos);
    const std::vector<const ObjectSpec*> members = catalogue().in_category(category, "icwt");
    ASSERT_EQ(members.size(), 10u);
    std::set<std::string> shapes;
    for (int n = 1; n <= 10; ++n) {
      const ObjectSpec& o = *members[n - 1];
      EXPECT_EQ(o.instance, n);
      EXPECT_EQ(o.name, category + std::to_string(n));
      EXPECT_EQ(o.set, "icwt");
      EXPECT_EQ(o.id, 300 + 10 * static_cast<int>(k) + (n - 1)) << o.name;
      EXPECT_EQ(&catalogue().get(category + std::to_string(n)), &o);
      shapes.insert(o.shape);
    }
    EXPECT_EQ(shapes.size(), 1u) << "the instances of a category share a shape";
  }
}

TEST(IcwtCatalogue, IdsAreUniqueWithinThreeHundredToFourNinetyNineAndOnlyIcwtUsesThem) {
  std::set<int> ids;
  for (const ObjectSpec* o : catalogue().in_set("icwt")) {
    EXPECT_GE(o->id, 300) << o->name;
    EXPECT_LE(o->id, 499) << o->name;
    EXPECT_TRUE(ids.insert(o->id).second) << o->name;
  }
  EXPECT_EQ(ids.size(), 200u);
  for (const ObjectSpec& o : catalogue().objects()) {
    if (o.set != "icwt") {
      EXPECT_FALSE(o.id >= 300 && o.id <= 499) << o.name;
      EXPECT_EQ(std::find(kCategories.begin(), kCategories.end(), o.name), kCategories.end());
    }
  }
  EXPECT_EQ(catalogue().get("book1").id, 300);
  EXPECT_EQ(catalogue().get("squeezer10").id, 499);
  // The categorization set keeps its own mug and book categories ("mug_1", not "mug1").
  EXPECT_EQ(catalogue().get("mug1").set, "icwt");
  EXPECT_EQ(catalogue().get("mug_1").set, "categorization");
  EXPECT_EQ(catalogue().in_category("mug", "categorization").size(), 4u);
}

TEST(IcwtCatalogue, EveryObjectBuildsIntoClosedPartsThatFillItsBoundingBox) {
  for (const ObjectSpec* spec : catalogue().in_set("icwt")) {
    SCOPED_TRACE(spec->name);
    const std::vector<ObjectPart> parts = build_parts(*spec, 24);
    ASSERT_FALSE(parts.empty());
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = -lo;
    double total = 0;
    for (const ObjectPart& p : parts) {
      EXPECT_FALSE(p.mesh.triangles.empty()) << p.name;
      EXPECT_EQ(open_edge_count(p.mesh), 0) << p.name;
      EXPECT_GT(volume(p.mesh), 0) << p.name;
      total += volume(p.mesh);
      lo = lo.cwiseMin(bounds_min(p.mesh));
      hi = hi.cwiseMax(bounds_max(p.mesh));
    }
    EXPECT_LT((hi - lo - spec->size).cwiseAbs().maxCoeff(), 1e-6);
    EXPECT_NEAR(lo.z(), 0.0, 1e-9);
    EXPECT_GT(total / spec->size.prod(), 0.08);
    // Sizes and masses of real products: a few centimetres to a third of a metre, under 1.2 kg.
    EXPECT_GE(spec->size.minCoeff(), 0.01);
    EXPECT_LE(spec->size.maxCoeff(), 0.33);
    EXPECT_LE(spec->mass, 1.2);
  }
}

TEST(IcwtCatalogue, TheYamlSectionIsWhatTheGeneratorScriptWrites) {
  const std::string source = ICUB_TWIN_SOURCE_DIR;
  const icub::testing::CommandResult r = icub::testing::run_command(
      "/usr/bin/python3 " + source + "/tools/catalogue/make_icwt_objects.py --check --catalogue " +
      source + "/models/objects/catalogue.yaml");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;

  // A hand edit inside the section is caught by --check, and a re-run writes the section back.
  const std::string path =
      (std::filesystem::temp_directory_path() / "icub-twin-icwt-catalogue-test.yaml").string();
  std::string text = icub::testing::read_text_file(source + "/models/objects/catalogue.yaml");
  const std::size_t at = text.find("name: mug3,");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 11, "name: cup3,");
  std::ofstream(path) << text;
  const std::string script = "/usr/bin/python3 " + source + "/tools/catalogue/make_icwt_objects.py";
  EXPECT_EQ(icub::testing::run_command(script + " --check --catalogue " + path).exit_code, 1);
  EXPECT_EQ(icub::testing::run_command(script + " --catalogue " + path).exit_code, 0);
  EXPECT_EQ(icub::testing::run_command(script + " --check --catalogue " + path).exit_code, 0);
  EXPECT_EQ(icub::testing::read_text_file(path),
            icub::testing::read_text_file(source + "/models/objects/catalogue.yaml"));
  std::filesystem::remove(path);
}

// All 200 compile in MuJoCo (the sheet puts at most 64 in one model) and each shows in the
// segmentation render, see-through glasses and bottles included; within a category the views
// differ (shape, colour, label and finish).
TEST(IcwtCatalogue, EveryObjectCompilesAndShowsInTheSegmentationRender) {
  const std::vector<const ObjectSpec*> objects = catalogue().in_set("icwt");
  const CatalogueSheet sheet = render_catalogue_sheet(objects, {.tile = 64, .labels = false});
  ASSERT_EQ(sheet.views.size(), objects.size());
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const ObjectView& view = sheet.views[i];
    SCOPED_TRACE(view.name);
    EXPECT_GT(view.coverage, 0.01);
    EXPECT_GT(cv::countNonZero(view.mask), 40);
    if (i > 0 && objects[i]->category == objects[i - 1]->category) {
      EXPECT_GT(cv::norm(view.rgb, sheet.views[i - 1].rgb, cv::NORM_L1) / view.rgb.total(), 1.0);
    }
  }
}

}  // namespace
}  // namespace icub::sim
