// Tests of the catalogue's material blocks: `material` and `detail_material` parse (finish preset
// plus overrides), bad values and keys are errors naming the field and line, and object_fragment
// writes them into the MJCF materials: glass with alpha < 1, metal and see-through parts only for
// objects that have them, the default finish unchanged for the other sets.
#include <gtest/gtest.h>

#include <regex>
#include <string>

#include "common/error.hpp"
#include "sim/objects/object_catalogue.hpp"
#include "sim/objects/object_fragment.hpp"
#include "sim/runtime/mujoco_model.hpp"

namespace icub::sim {
namespace {

std::string catalogue_with(const std::string& extra) {
  return "objects:\n"
         "  - {name: g, id: 900, set: icwt, category: glass, instance: 1, shape: glass,\n"
         "     size: [0.07, 0.07, 0.12], mass: 0.2, friction: 0.5,\n" +
         extra +
         "     texture: {pattern: gradient, base: \"#e0e8f0\", secondary: \"#ffffff\", seed: 5}}\n";
}

// The <material .../> line of the fragment's assets whose name ends in `suffix`.
std::string material_line(const MjcfFragment& f, const std::string& suffix) {
  const std::regex line("<material name=\"[^\"]*" + suffix + "\"[^\n]*");
  std::smatch m;
  return std::regex_search(f.assets, m, line) ? m.str() : "";
}

TEST(ProductMaterials, FinishPresetsAndOverridesParse) {
  const ObjectCatalogue c = ObjectCatalogue::parse(
      catalogue_with("     material: {finish: glass, alpha: 0.3},\n"
                     "     detail_material: {finish: metal, shininess: 0.5, reflectance: 0.2},\n"),
      "test.yaml");
  const ObjectSpec& g = c.get("g");
  EXPECT_DOUBLE_EQ(g.material.alpha, 0.3);
  EXPECT_DOUBLE_EQ(g.material.specular, material_preset("glass").specular);
  EXPECT_DOUBLE_EQ(g.detail_material.specular, 1.0);
  EXPECT_DOUBLE_EQ(g.detail_material.shininess, 0.5);
  EXPECT_DOUBLE_EQ(g.detail_material.reflectance, 0.2);
  // Without a block, the plastic default.
  const ObjectCatalogue plain_catalogue = ObjectCatalogue::parse(catalogue_with(""), "t.yaml");
  const ObjectSpec& plain = plain_catalogue.get("g");
  EXPECT_DOUBLE_EQ(plain.material.alpha, 1.0);
  EXPECT_DOUBLE_EQ(plain.material.specular, 0.3);
  EXPECT_LT(material_preset("glass").alpha, 1.0);
  EXPECT_GT(material_preset("glossy").shininess, material_preset("matte").shininess);
}

TEST(ProductMaterials, BadMaterialsAreErrorsNamingTheFieldAndLine) {
  const std::vector<std::pair<std::string, std::string>> cases{
      {"     material: {finish: velvet},\n", "objects[0].material.finish"},
      {"     material: {finish: glass, alpha: 0},\n", "objects[0].material.alpha"},
      {"     material: {specular: 1.5},\n", "objects[0].material.specular"},
      {"     detail_material: {shine: 0.5},\n", "objects[0].detail_material.shine"},
      {"     material: {alpha: clear},\n", "objects[0].material.alpha"},
      {"     material: glossy,\n", "objects[0].material"},
  };
  for (const auto& [extra, field] : cases) {
    SCOPED_TRACE(extra);
    try {
      ObjectCatalogue::parse(catalogue_with(extra), "test.yaml");
      FAIL() << "accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.field().value_or(""), field) << e.what();
      EXPECT_EQ(e.line().value_or(0), 4) << e.what();
      EXPECT_EQ(e.file().value_or(""), "test.yaml");
    }
  }
  SurfaceMaterial m;
  m.reflectance = -0.1;
  EXPECT_THROW(m.check(), Error);
  EXPECT_THROW(material_preset("chrome"), Error);
}

TEST(ProductMaterials, TheMjcfCarriesTheMaterialsAndGlassIsSeeThrough) {
  const ObjectCatalogue c = ObjectCatalogue::parse(
      catalogue_with("     material: {finish: glass, specular: 0.8, shininess: 0.9, alpha: 0.3},\n"
                     "     detail_material: {finish: matte, reflectance: 0.25},\n"),
      "test.yaml");
  const MjcfFragment f = object_fragment(c.get("g"), {.body_name = "g"});
  EXPECT_NE(
      material_line(f, "_textured").find("rgba=\"1 1 1 0.3\" specular=\"0.8\" shininess=\"0.9\""),
      std::string::npos)
      << f.assets;
  EXPECT_NE(
      material_line(f, "_detail").find("specular=\"0.05\" shininess=\"0.05\" reflectance=\"0.25\""),
      std::string::npos)
      << f.assets;
  // The glass's rim is a clear part: its material exists and is see-through; no metal part.
  EXPECT_NE(material_line(f, "_clear").find(" 0.35\""), std::string::npos) << f.assets;
  EXPECT_EQ(material_line(f, "_metal"), "");
  VirtualFiles files;
  files.add("scene.xml", compose_document(f, "glass", ""));
  for (const auto& [name, bytes] : f.files) files.add(name, bytes);
  ModelPtr model = compile_model(files, "scene.xml");
  const int textured = mj_name2id(model.get(), mjOBJ_MATERIAL, "g_textured");
  ASSERT_GE(textured, 0);
  EXPECT_FLOAT_EQ(model->mat_rgba[4 * textured + 3], 0.3f);
  EXPECT_FLOAT_EQ(model->mat_specular[textured], 0.8f);
  const int detail = mj_name2id(model.get(), mjOBJ_MATERIAL, "g_detail");
  EXPECT_FLOAT_EQ(model->mat_reflectance[detail], 0.25f);
}

TEST(ProductMaterials, CatalogueGlassesAreSeeThroughCansMetalAndTheRestKeepTheDefaultFinish) {
  const ObjectCatalogue& c = ObjectCatalogue::builtin();
  for (const ObjectSpec* o : c.in_category("glass", "icwt")) {
    EXPECT_LT(o->material.alpha, 0.5) << o->name;
    const MjcfFragment f = object_fragment(*o, {.body_name = "b"});
    EXPECT_NE(material_line(f, "_textured").find("rgba=\"1 1 1 0."), std::string::npos) << f.assets;
  }
  // The ring binder's rings are metal; its MJCF has the metal material.
  const MjcfFragment binder = object_fragment(c.get("ringbinder1"), {.body_name = "r"});
  EXPECT_NE(material_line(binder, "_metal").find("specular=\"1\""), std::string::npos);
  for (const std::string set : {"categorization", "icubworld1"}) {
    for (const ObjectSpec* o : c.in_set(set)) {
      const MjcfFragment f = object_fragment(*o, {.body_name = "o"});
      // The categorization cans are printed metal; every other object here is plastic.
      const bool can = set == "categorization" && o->category == "can";
      EXPECT_NE(material_line(f, "_textured")
                    .find(can ? "specular=\"1\" shininess=\"0.9\""
                              : "rgba=\"1 1 1 1\" specular=\"0.3\" shininess=\"0.3\""),
                std::string::npos)
          << o->name << ": " << material_line(f, "_textured");
      EXPECT_EQ(material_line(f, "_clear"), "") << o->name;
    }
  }
  // Every icwt category uses at least two finishes or a see-through one across its instances.
  for (const std::string& category : c.categories("icwt")) {
    std::set<std::pair<double, double>> finishes;
    for (const ObjectSpec* o : c.in_category(category, "icwt"))
      finishes.insert({o->material.specular, o->material.alpha});
    EXPECT_GE(finishes.size(), 2u) << category;
  }
}

}  // namespace
}  // namespace icub::sim
