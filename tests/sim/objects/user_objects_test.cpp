// User objects: OBJ and STL (binary, ASCII) files the test writes itself are read, rotated to
// the catalogue's axes, scaled and normalised (bounding box bottom centre at the origin); ids
// and instances are assigned from sorted file names; every bad input is an error naming the
// file and the field.
#include "sim/objects/user_objects.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <limits>

#include "common/error.hpp"
#include "sim/objects/mesh_file_reader.hpp"
#include "support/user_object_files.hpp"

namespace icub::sim {
namespace {

namespace fs = std::filesystem;
using icub::testing::write_text;

class UserObjects : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("user_objects_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
            std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // The error's text ("file:line: field: message") when `f` throws icub::Error.
  template <typename F>
  std::string error_of(F&& f) {
    try {
      f();
    } catch (const Error& e) {
      return e.what();
    }
    ADD_FAILURE() << "no error";
    return "";
  }

  fs::path dir_;
};

// A y-up box in millimetres, 80 × 120 (up) × 60, off the origin.
std::string millimetre_box() {
  return icub::testing::box_obj({10, 5, -30}, {80, 120, 60});
}

TEST_F(UserObjects, ObjWithUvIsRotatedScaledAndNormalised) {
  write_text(dir_ / "crate.obj", millimetre_box());
  icub::testing::write_png(dir_ / "crate.png", {30, 60, 220});
  write_text(dir_ / "crate.yaml",
             "mesh: crate.obj\ntexture: crate.png\ncategory: crate\nmass: 0.3\nscale: 0.001\n"
             "up_axis: +y\nforward_axis: +x\nfriction: 0.6\n");
  const ObjectSpec o = read_user_object((dir_ / "crate.yaml").string(), 1234, 2);
  EXPECT_EQ(o.name, "crate");
  EXPECT_EQ(o.id, 1234);
  EXPECT_EQ(o.instance, 2);
  EXPECT_EQ(o.set, "user");
  EXPECT_EQ(o.shape, "user_mesh");
  EXPECT_DOUBLE_EQ(o.mass, 0.3);
  EXPECT_DOUBLE_EQ(o.friction, 0.6);
  // Up (mesh y) → z, forward (mesh x) → x, mesh z → −y.
  EXPECT_NEAR(o.size.x(), 0.08, 1e-9);
  EXPECT_NEAR(o.size.y(), 0.06, 1e-9);
  EXPECT_NEAR(o.size.z(), 0.12, 1e-9);
  ASSERT_TRUE(o.user_mesh);
  const Mesh& m = o.user_mesh->mesh;
  EXPECT_LT((bounds_min(m) - Eigen::Vector3d(-0.04, -0.03, 0)).norm(), 1e-9);
  EXPECT_LT((bounds_max(m) - Eigen::Vector3d(0.04, 0.03, 0.12)).norm(), 1e-9);
  EXPECT_EQ(m.triangles.size(), 12u);  // 6 quads → 12 triangles
  // One vertex per distinct (v, vt) pair: more than the 8 corners, at most 4 per face.
  EXPECT_GT(m.positions.size(), 8u);
  EXPECT_LE(m.positions.size(), 24u);
  EXPECT_EQ(m.uvs.size(), m.positions.size());
  EXPECT_NEAR(volume(m), 0.08 * 0.06 * 0.12, 1e-9);
  EXPECT_EQ(open_edge_count(m), 0);
  bool has_uv_one = false;
  for (const auto& uv : m.uvs) has_uv_one = has_uv_one || (uv.x() == 1 && uv.y() == 1);
  EXPECT_TRUE(has_uv_one);
  EXPECT_EQ(o.user_mesh->texture_png.substr(1, 3), "PNG");
}

TEST_F(UserObjects, BinaryAndAsciiStlLoadAndClockwiseMeshesAreTurnedOutward) {
  const auto triangles = icub::testing::box_triangles({1, 2, 3}, {0.1, 0.05, 0.2});
  write_text(dir_ / "binary.stl", icub::testing::binary_stl(triangles));
  write_text(dir_ / "ascii.stl",
             icub::testing::ascii_stl(icub::testing::box_triangles({1, 2, 3}, {0.1, 0.05, 0.2},
                                                                   /*clockwise=*/true)));
  for (const char* file : {"binary.stl", "ascii.stl"}) {
    SCOPED_TRACE(file);
    const Mesh raw = read_mesh_file((dir_ / file).string());
    EXPECT_EQ(raw.positions.size(), 8u);  // welded
    EXPECT_EQ(raw.triangles.size(), 12u);
    write_text(dir_ / "o.yaml", std::string("mesh: ") + file + "\ncategory: block\nmass: 0.1\n");
    const ObjectSpec o = read_user_object((dir_ / "o.yaml").string(), 1000, 1);
    EXPECT_NEAR(o.size.x(), 0.1, 1e-6);
    EXPECT_NEAR(o.size.y(), 0.05, 1e-6);
    EXPECT_NEAR(o.size.z(), 0.2, 1e-6);
    EXPECT_NEAR(bounds_min(o.user_mesh->mesh).z(), 0.0, 1e-12);
    EXPECT_NEAR(bounds_min(o.user_mesh->mesh).x() + bounds_max(o.user_mesh->mesh).x(), 0, 1e-9);
    EXPECT_GT(volume(o.user_mesh->mesh), 0.0);  // outward either way
  }
}

TEST_F(UserObjects, FolderAssignsIdsAndInstancesFromSortedNamesAndMergesWithTheCatalogue) {
  write_text(dir_ / "box.obj", millimetre_box());
  for (const char* name : {"c_cup", "a_cup", "b_jar"}) {
    write_text(dir_ / (std::string(name) + ".yaml"),
               std::string("mesh: box.obj\nscale: 0.001\nmass: 0.2\ncategory: ") +
                   (name[2] == 'c' ? "cup" : "jar") + "\n");
  }
  write_text(dir_ / "notes.txt", "not an object");
  const std::vector<ObjectSpec> objects = read_user_objects(dir_.string());
  ASSERT_EQ(objects.size(), 3u);
  EXPECT_EQ(objects[0].name, "a_cup");
  EXPECT_EQ(objects[0].id, 1000);
  EXPECT_EQ(objects[0].instance, 1);
  EXPECT_EQ(objects[1].name, "b_jar");
  EXPECT_EQ(objects[1].id, 1001);
  EXPECT_EQ(objects[1].instance, 1);
  EXPECT_EQ(objects[2].name, "c_cup");
  EXPECT_EQ(objects[2].id, 1002);
  EXPECT_EQ(objects[2].instance, 2);

  const ObjectCatalogue& builtin = ObjectCatalogue::builtin();
  const ObjectCatalogue merged = builtin.with_user_objects(dir_.string());
  EXPECT_EQ(merged.objects().size(), builtin.objects().size() + 3);
  EXPECT_EQ(merged.get("c_cup").id, 1002);
  EXPECT_EQ(merged.by_id(1001).name, "b_jar");
  EXPECT_EQ(merged.in_category("cup", "user").size(), 2u);
  EXPECT_EQ(merged.in_set("user").size(), 3u);
  for (const ObjectSpec& o : builtin.objects()) EXPECT_LT(o.id, segmentation_id::first_user_object);
}

TEST_F(UserObjects, EveryBadInputNamesTheFileAndTheField) {
  const std::string yaml = (dir_ / "thing.yaml").string();
  write_text(dir_ / "box.obj", millimetre_box());
  const auto object_error = [&](const std::string& text) {
    write_text(yaml, text);
    return error_of([&] { read_user_object(yaml, 1000, 1); });
  };
  const std::string good = "mesh: box.obj\nscale: 0.001\ncategory: thing\n";
  // YAML fields.
  EXPECT_NE(object_error(good).find("thing.yaml:1: mass: missing key"), std::string::npos);
  EXPECT_NE(object_error(good + "mass: heavy\n").find("thing.yaml:4: mass: expected a number"),
            std::string::npos);
  EXPECT_NE(object_error(good + "mass: 5\n").find("mass: must lie in"), std::string::npos);
  EXPECT_NE(object_error(good + "mass: 0.1\ncolor: red\n").find("thing.yaml:5: color: unknown key"),
            std::string::npos);
  EXPECT_NE(object_error(good + "mass: 0.1\nid: 12\n").find("id: must lie in [1000, 9999]"),
            std::string::npos);
  EXPECT_NE(object_error(good + "mass: 0.1\nup_axis: up\n").find("up_axis: expected one of"),
            std::string::npos);
  EXPECT_NE(object_error(good + "mass: 0.1\nup_axis: -x\nforward_axis: +x\n")
                .find("forward_axis: the up and forward axes must be perpendicular"),
            std::string::npos);
  EXPECT_NE(object_error(good + "mass: 0.1\nscale: 0.1\n").find("given twice"), std::string::npos);
  EXPECT_NE(object_error("mesh: box.obj\ncategory: thing\nmass: 0.1\n")
                .find("scale: the scaled mesh measures 80 x 120 x 60 m"),
            std::string::npos);
  EXPECT_NE(object_error(good + "mass: 0.1\ncategory: Big Things\n").find("given twice"),
            std::string::npos);
  EXPECT_NE(object_error("mesh: box.obj\nscale: 0.001\nmass: 0.1\ncategory: Big\n")
                .find("category: expected lower-case"),
            std::string::npos);
  // Files.
  EXPECT_NE(object_error("mesh: gone.obj\ncategory: thing\nmass: 0.1\n").find("gone.obj: mesh:"),
            std::string::npos);
  EXPECT_NE(object_error("mesh: box.ply\ncategory: thing\nmass: 0.1\n")
                .find("box.ply: mesh: a mesh file must be .obj or .stl"),
            std::string::npos);
  write_text(dir_ / "fake.png", "not a png at all, only text pretending to be a picture");
  EXPECT_NE(object_error(good + "mass: 0.1\ntexture: fake.png\n")
                .find("fake.png: texture: the texture is not a PNG"),
            std::string::npos);
  EXPECT_NE(object_error(good + "mass: 0.1\ntexture: none.png\n").find("none.png: texture:"),
            std::string::npos);
  std::string flipped = millimetre_box();
  const std::size_t last_face = flipped.rfind("f ");
  flipped = flipped.substr(0, last_face) +
            "f -2/-1/-1 -1/-2/-1 -3/-3/-1 -4/-4/-1\n";  // the top, reversed
  write_text(dir_ / "flipped.obj", flipped);
  EXPECT_NE(object_error("mesh: flipped.obj\ncategory: thing\nmass: 0.1\nscale: 0.001\n")
                .find("flipped.obj: mesh: triangle 11 is wound against a neighbour"),
            std::string::npos);
  write_text(dir_ / "open.obj", "v 0 0 0\nv 0.1 0 0\nv 0.1 0.1 0\nv 0 0.1 0\nf 1 2 3 4\n");
  EXPECT_NE(object_error("mesh: open.obj\ncategory: thing\nmass: 0.1\n")
                .find("open.obj: mesh: the mesh encloses no volume"),
            std::string::npos);
}

TEST_F(UserObjects, HostileMeshFilesAreErrorsWithTheLine) {
  const MeshFileLimits limits;
  const auto obj_error = [&](const std::string& text, const MeshFileLimits& l) {
    return error_of([&] { parse_obj(text, "hostile.obj", l); });
  };
  const std::string tetra = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n";
  EXPECT_NE(obj_error(tetra + "f 1 2 9\n", limits)
                .find("hostile.obj:5: f: vertex index 9 is out of range"),
            std::string::npos);
  EXPECT_NE(obj_error(tetra + "f 1 2 -5\n", limits).find("hostile.obj:5: f:"), std::string::npos);
  EXPECT_NE(obj_error(tetra + "f 0 1 2\n", limits).find("out of range"), std::string::npos);
  EXPECT_NE(obj_error(tetra + "f 1/3 2/1 3/1\n", limits).find("texture coordinate index"),
            std::string::npos);
  EXPECT_NE(obj_error(tetra + "f 1//1 2 3\n", limits).find("normal index 1 is out of range"),
            std::string::npos);
  EXPECT_NE(obj_error(tetra + "f 1 x 3\n", limits).find("expected a vertex index, got 'x'"),
            std::string::npos);
  EXPECT_NE(obj_error(tetra + "f 1 2\n", limits).find("at least 3 corners"), std::string::npos);
  EXPECT_NE(obj_error("v nan 0 0\n", limits).find("hostile.obj:1: v: expected a finite number"),
            std::string::npos);
  EXPECT_NE(obj_error("v 0 inf 0\n", limits).find("hostile.obj:1: v:"), std::string::npos);
  EXPECT_NE(obj_error("v 1e300 0 0\n", limits).find("within"), std::string::npos);
  EXPECT_NE(obj_error("v 0 0\n", limits).find("hostile.obj:1: v: expected 'v x y z'"),
            std::string::npos);
  EXPECT_NE(obj_error(tetra, limits).find("no faces"), std::string::npos);
  EXPECT_NE(obj_error(tetra + "f 1 1 2\n", limits).find("degenerate"), std::string::npos);
  MeshFileLimits small;
  small.max_vertices = 3;
  EXPECT_NE(obj_error(tetra + "f 1 2 3\n", small).find("hostile.obj:4: v: more than 3 vertices"),
            std::string::npos);
  small = {};
  small.max_triangles = 1;
  EXPECT_NE(obj_error(tetra + "f 1 2 3 4\n", small).find("more than 1 triangles"),
            std::string::npos);
  small = {};
  small.max_file_bytes = 10;
  EXPECT_NE(obj_error(tetra, small).find("larger than 10 bytes"), std::string::npos);

  // STL.
  const auto stl_error = [&](const std::string& bytes) {
    return error_of([&] { parse_stl(bytes, "hostile.stl", limits); });
  };
  const std::string binary =
      icub::testing::binary_stl(icub::testing::box_triangles({0, 0, 0}, {0.1, 0.1, 0.1}));
  EXPECT_NE(stl_error(binary.substr(0, binary.size() - 7))
                .find("hostile.stl: triangle count: truncated binary STL: the header announces 12"),
            std::string::npos);
  EXPECT_NE(stl_error(binary.substr(0, 50)).find("truncated binary STL: 50 bytes"),
            std::string::npos);
  std::string huge = binary;
  const std::uint32_t many = 0xFFFFFFFFu;
  std::memcpy(huge.data() + 80, &many, 4);
  EXPECT_NE(stl_error(huge).find("announces 4294967295 triangles, more than"), std::string::npos);
  std::string not_finite = binary;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(not_finite.data() + 84 + 50 * 3 + 16, &nan, 4);
  EXPECT_NE(stl_error(not_finite).find("triangle 3: non-finite or huge coordinate at byte 250"),
            std::string::npos);
  const std::string ascii =
      icub::testing::ascii_stl(icub::testing::box_triangles({0, 0, 0}, {0.1, 0.1, 0.1}));
  EXPECT_NE(stl_error(ascii.substr(0, ascii.find('\n', ascii.size() / 2) + 1))
                .find("truncated ASCII STL"),
            std::string::npos);
  EXPECT_NE(stl_error("solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 nan\n")
                .find("hostile.stl:4: vertex: expected a finite number"),
            std::string::npos);
  EXPECT_NE(stl_error("solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nendloop\n")
                .find("hostile.stl:5: endloop: a loop has exactly 3 vertices"),
            std::string::npos);
}

TEST_F(UserObjects, RepeatedNamesIdsAndInstancesAreErrorsNamingTheLaterFile) {
  write_text(dir_ / "box.obj", millimetre_box());
  const std::string common = "mesh: box.obj\nscale: 0.001\nmass: 0.2\ncategory: cup\n";
  write_text(dir_ / "a.yaml", common + "name: cup_one\n");
  write_text(dir_ / "b.yaml", common + "name: cup_one\n");
  EXPECT_NE(error_of([&] {
              read_user_objects(dir_.string());
            }).find("b.yaml: name: the name 'cup_one' is also given by"),
            std::string::npos);
  write_text(dir_ / "b.yaml", common + "id: 1000\n");  // a.yaml's default id
  EXPECT_NE(error_of([&] {
              read_user_objects(dir_.string());
            }).find("b.yaml: id: the id 1000 is also given by"),
            std::string::npos);
  write_text(dir_ / "b.yaml", common + "instance: 1\n");
  EXPECT_NE(error_of([&] {
              read_user_objects(dir_.string());
            }).find("b.yaml: instance: instance 1 of 'cup' is also given by"),
            std::string::npos);
  write_text(dir_ / "b.yaml", common + "name: mug_1\n");  // a built-in name
  EXPECT_NE(error_of([&] {
              ObjectCatalogue::builtin().with_user_objects(dir_.string());
            }).find("b.yaml: name: the name 'mug_1' is already a catalogue object's"),
            std::string::npos);
  fs::remove(dir_ / "a.yaml");
  fs::remove(dir_ / "b.yaml");
  EXPECT_NE(error_of([&] { read_user_objects(dir_.string()); }).find("no object files"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              read_user_objects((dir_ / "missing").string());
            }).find("not a folder of user objects"),
            std::string::npos);
}

}  // namespace
}  // namespace icub::sim
