// Tests of the iCWT product shapes: for a sweep of each parameter over its catalogue range, every
// part is a closed mesh inside the object's bounding box; each parameter changes the geometry;
// unknown parameters are errors naming the field; the triangle count stays within a render budget.
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "sim/objects/object_catalogue.hpp"
#include "sim/objects/object_shapes.hpp"
#include "sim/objects/procedural_mesh.hpp"

namespace icub::sim {
namespace {

struct Range {
  double lo = 0;
  double hi = 0;
};

// Each product shape's parameters and the ranges the generator draws them from (wider at the
// ends, so the builders are checked past what the catalogue uses).
const std::map<std::string, std::map<std::string, Range>>& sweeps() {
  static const std::map<std::string, std::map<std::string, Range>> table{
      {"book", {{"cover", {0.001, 0.004}}}},
      {"cellphone", {{"corner", {0.03, 0.25}}, {"bezel", {0.01, 0.1}}}},
      {"mouse", {{"button_length", {0.28, 0.5}}, {"wheel_radius", {0.1, 0.3}}}},
      {"pencilcase", {{"roundness", {0.1, 0.5}}, {"pull_at", {0.0, 1.0}}}},
      {"ringbinder", {{"cover", {0.002, 0.005}}, {"rings", {2, 4}}, {"label_width", {0.4, 1.0}}}},
      {"hairbrush",
       {{"head_length", {0.3, 0.55}}, {"handle_width", {0.3, 0.6}}, {"bristle_rows", {3, 9}}}},
      {"hairclip", {{"teeth", {3, 10}}, {"arch", {0.5, 1.0}}}},
      {"perfume", {{"cap_height", {0.12, 0.35}}, {"cap_style", {0, 2}}, {"corner", {0.02, 0.45}}}},
      {"sunglasses", {{"bridge", {0.06, 0.2}}, {"lens_round", {0.0, 1.0}}}},
      {"wallet", {{"flap", {0.0, 0.7}}, {"corner", {0.02, 0.3}}}},
      {"flower", {{"petals", {3, 12}}, {"heart", {0.2, 0.5}}, {"leaves", {1, 4}}}},
      {"glass", {{"taper", {0.0, 0.3}}, {"wall", {0.0015, 0.005}}, {"base", {0.03, 0.2}}}},
      {"mug", {{"wall", {0.003, 0.007}}, {"handle_radius", {0.004, 0.008}}, {"taper", {0, 0.2}}}},
      {"remote", {{"button_rows", {2, 8}}, {"button_columns", {2, 4}}, {"corner", {0.05, 0.5}}}},
      {"soapdispenser",
       {{"neck_radius", {0.2, 0.4}}, {"shoulder", {0.6, 0.9}}, {"pump", {0.07, 0.16}}}},
      {"bodylotion",
       {{"neck_radius", {0.3, 0.55}}, {"shoulder", {0.6, 0.9}}, {"cap_height", {0.05, 0.15}}}},
      {"ovenglove",
       {{"cuff", {0.08, 0.32}}, {"thumb_length", {0.3, 0.6}}, {"thumb_angle", {0.3, 0.9}}}},
      {"sodabottle",
       {{"cap_height", {0.03, 0.06}},
        {"shoulder", {0.5, 0.75}},
        {"ribs", {0, 6}},
        {"waist", {0.0, 0.1}},
        {"label_height", {0.2, 0.5}}}},
      {"sprayer",
       {{"neck_radius", {0.24, 0.38}},
        {"shoulder", {0.5, 0.72}},
        {"head", {0.15, 0.28}},
        {"trigger", {0.3, 0.8}}}},
      {"squeezer", {{"dish", {0.25, 0.55}}, {"ribs", {4, 16}}}},
  };
  return table;
}

// The first icwt instance of the category whose shape this is (its size and look).
ObjectSpec base_spec(const std::string& shape) {
  for (const ObjectSpec* o : ObjectCatalogue::builtin().in_set("icwt")) {
    if (o->shape == shape) {
      ObjectSpec spec = *o;
      spec.shape_params.clear();
      return spec;
    }
  }
  throw Error("no icwt object has shape " + shape);
}

// Checks the parts of `spec` and returns all their vertices (to compare geometries).
std::vector<Eigen::Vector3d> checked_vertices(const ObjectSpec& spec, int segments) {
  const std::vector<ObjectPart> parts = build_parts(spec, segments);
  EXPECT_GE(parts.size(), 2u) << "a product has more than one part";
  std::vector<Eigen::Vector3d> all;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = -lo;
  for (const ObjectPart& p : parts) {
    EXPECT_FALSE(p.mesh.triangles.empty()) << p.name;
    EXPECT_EQ(open_edge_count(p.mesh), 0) << p.name;
    EXPECT_GT(volume(p.mesh), 0) << p.name;
    lo = lo.cwiseMin(bounds_min(p.mesh));
    hi = hi.cwiseMax(bounds_max(p.mesh));
    all.insert(all.end(), p.mesh.positions.begin(), p.mesh.positions.end());
  }
  EXPECT_LT((hi - lo - spec.size).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_NEAR(lo.z(), 0.0, 1e-12);
  EXPECT_NEAR(lo.x() + hi.x(), 0.0, 1e-9);
  EXPECT_NEAR(lo.y() + hi.y(), 0.0, 1e-9);
  return all;
}

bool same_geometry(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if ((a[i] - b[i]).norm() > 1e-9) return false;
  }
  return true;
}

TEST(ProductShapes, EveryParameterSweepBuildsClosedPartsInsideTheBoxAndChangesTheGeometry) {
  for (const auto& [shape, params] : sweeps()) {
    SCOPED_TRACE(shape);
    const ObjectSpec spec = base_spec(shape);
    // Every parameter of the shape is swept, and the sweep names no unknown one.
    EXPECT_EQ(params.size(), shape_defaults(shape).size());
    for (const auto& [key, value] : shape_defaults(shape)) EXPECT_TRUE(params.count(key)) << key;
    for (int segments : {12, 32}) {
      const std::vector<Eigen::Vector3d> defaults = checked_vertices(spec, segments);
      for (const auto& [key, range] : params) {
        SCOPED_TRACE(key);
        std::vector<std::vector<Eigen::Vector3d>> sweep;
        for (int k = 0; k <= 4; ++k) {
          ObjectSpec s = spec;
          s.shape_params[key] = range.lo + (range.hi - range.lo) * k / 4;
          sweep.push_back(checked_vertices(s, segments));
        }
        EXPECT_FALSE(same_geometry(sweep.front(), sweep.back()))
            << "the parameter does not change the shape";
      }
      ObjectSpec all_lo = spec, all_hi = spec;
      for (const auto& [key, range] : params) {
        all_lo.shape_params[key] = range.lo;
        all_hi.shape_params[key] = range.hi;
      }
      EXPECT_FALSE(
          same_geometry(checked_vertices(all_lo, segments), checked_vertices(all_hi, segments)));
      EXPECT_FALSE(defaults.empty());
    }
  }
}

TEST(ProductShapes, EveryCategoryHasItsOwnShapeAndInstancesDifferInShape) {
  std::map<std::string, std::string> shape_of;
  for (const ObjectSpec* o : ObjectCatalogue::builtin().in_set("icwt")) {
    shape_of[o->category] = o->shape;
    EXPECT_TRUE(sweeps().count(o->shape)) << o->name << ": " << o->shape;
  }
  std::map<std::string, int> uses;
  for (const auto& [category, shape] : shape_of) ++uses[shape];
  for (const auto& [shape, n] : uses) EXPECT_EQ(n, 1) << shape << " serves several categories";
  for (const std::string& category : ObjectCatalogue::builtin().categories("icwt")) {
    const auto members = ObjectCatalogue::builtin().in_category(category, "icwt");
    // No two instances share size and parameters, and most draw parameters of their own.
    std::set<std::map<std::string, double>> params;
    std::set<std::pair<std::vector<double>, std::map<std::string, double>>> geometries;
    for (const ObjectSpec* o : members) {
      EXPECT_FALSE(o->shape_params.empty()) << o->name;
      params.insert(o->shape_params);
      const std::vector<double> size{o->size.x(), o->size.y(), o->size.z()};
      EXPECT_TRUE(geometries.insert({size, o->shape_params}).second) << o->name;
    }
    EXPECT_GE(params.size(), 5u) << category;
  }
}

TEST(ProductShapes, UnknownParametersAreErrorsNamingTheField) {
  ObjectSpec spec = base_spec("sprayer");
  spec.shape_params["nozzle_size"] = 1;
  try {
    spec.check();
    FAIL() << "an unknown parameter was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.field().value_or(""), "params.nozzle_size");
    EXPECT_NE(std::string(e.what()).find("sprayer"), std::string::npos) << e.what();
  }
  const std::string yaml =
      "objects:\n"
      "  - {name: s, id: 900, set: icwt, category: sprayer, instance: 1, shape: sprayer,\n"
      "     size: [0.12, 0.08, 0.25], mass: 0.3, friction: 0.7, params: {trigger_size: 0.5},\n"
      "     texture: {pattern: product, text: KLAR, seed: 3}}\n";
  try {
    ObjectCatalogue::parse(yaml, "test.yaml");
    FAIL() << "an unknown parameter was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.field().value_or(""), "objects[0].params.trigger_size");
    EXPECT_EQ(e.line().value_or(0), 3);
  }
}

TEST(ProductShapes, TrianglesPerObjectStayWithinTheRenderBudget) {
  for (const ObjectSpec* o : ObjectCatalogue::builtin().in_set("icwt")) {
    std::size_t triangles = 0;
    for (const ObjectPart& p : build_parts(*o, 32)) triangles += p.mesh.triangles.size();
    EXPECT_GT(triangles, 24u) << o->name;
    EXPECT_LT(triangles, 12000u) << o->name;
  }
}

}  // namespace
}  // namespace icub::sim
