// Tests of the procedural meshes: every generator gives a closed surface (each edge shared by
// exactly two consistently wound triangles, after welding uv seams), outward oriented, whose
// volume matches the analytic volume of its profile; MuJoCo reads the OBJ with the same volume;
// bad profiles are errors. (MuJoCo's default, legacy mesh inertia is not exact: 0.92× the
// volume of a bottle-like profile; scenes should set <compiler exactmeshinertia='true'/>.)
#include "sim/objects/procedural_mesh.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <sstream>

#include "common/error.hpp"
#include "sim/runtime/mujoco_model.hpp"

namespace icub::sim {
namespace {

constexpr double kPi = std::numbers::pi;

// A regular n-gon inscribed in a circle encloses n·sin(2π/n)/(2π) of its area.
double polygon_factor(int n) {
  return n * std::sin(2 * kPi / n) / (2 * kPi);
}

TEST(ProceduralMesh, RevolvedCanIsClosedWithTheCylinderVolume) {
  const std::vector<ProfilePoint> profile{{0, 0}, {0.03, 0}, {0.03, 0.12}, {0, 0.12}};
  const Mesh can = revolve(profile, 64);
  EXPECT_EQ(open_edge_count(can), 0);
  const double exact = kPi * 0.03 * 0.03 * 0.12;
  EXPECT_NEAR(revolved_volume(profile), exact, 1e-12);
  EXPECT_NEAR(volume(can), exact * polygon_factor(64), 1e-9 * exact);
  EXPECT_NEAR(volume(can), exact, 0.005 * exact);
  EXPECT_NEAR(bounds_max(can).z(), 0.12, 1e-12);
  EXPECT_NEAR(bounds_max(can).x(), 0.03, 1e-12);
}

TEST(ProceduralMesh, CupWithCavityEnclosesOnlyItsWalls) {
  const double r = 0.04, h = 0.09, w = 0.005;
  const std::vector<ProfilePoint> cup{{0, 0}, {r, 0}, {r, h}, {r - w, h}, {r - w, w}, {0, w}};
  const Mesh mesh = revolve(cup, 48);
  EXPECT_EQ(open_edge_count(mesh), 0);
  const double walls = kPi * r * r * h - kPi * (r - w) * (r - w) * (h - w);
  EXPECT_NEAR(revolved_volume(cup), walls, 1e-12);
  EXPECT_NEAR(volume(mesh), walls, 0.01 * walls);
}

TEST(ProceduralMesh, EllipsoidBoxAndExtrusionMatchTheirAnalyticVolumes) {
  const Mesh e = ellipsoid({0.05, 0.03, 0.02}, 32, 64);
  EXPECT_EQ(open_edge_count(e), 0);
  const double ve = 4.0 / 3.0 * kPi * 0.05 * 0.03 * 0.02;
  EXPECT_NEAR(volume(e), ve, 0.01 * ve);

  const Mesh b = box({0.1, 0.2, 0.3});
  EXPECT_EQ(open_edge_count(b), 0);
  EXPECT_NEAR(volume(b), 0.006, 1e-12);
  EXPECT_NEAR(bounds_min(b).y(), -0.1, 1e-12);

  // A five-pointed star (non-convex, star-shaped about its centre); area by the shoelace formula.
  std::vector<Eigen::Vector2d> star;
  for (int k = 0; k < 10; ++k) {
    const double radius = k % 2 == 0 ? 0.04 : 0.018;
    star.emplace_back(radius * std::cos(kPi * k / 5), 0.05 + radius * std::sin(kPi * k / 5));
  }
  double area = 0;
  for (int k = 0; k < 10; ++k) {
    const Eigen::Vector2d& a = star[k];
    const Eigen::Vector2d& c = star[(k + 1) % 10];
    area += (a.x() * c.y() - c.x() * a.y()) / 2;
  }
  const Mesh x = extrude(star, 0.02);
  EXPECT_EQ(open_edge_count(x), 0);
  EXPECT_NEAR(volume(x), area * 0.02, 1e-12);
  EXPECT_NEAR(bounds_max(x).y(), 0.01, 1e-12);
}

TEST(ProceduralMesh, BentTubeMatchesPappusAndFlatSideKeepsTheVolume) {
  const std::vector<double> radii{0, 0.015, 0.02, 0.02, 0.015, 0};
  const double bend = 0.12, arc = 1.6;
  const double exact = bent_tube_volume(bend, arc, radii, 60);
  for (bool flat : {false, true}) {
    SCOPED_TRACE(flat ? "flat side" : "round");
    const Mesh tube = bent_tube(bend, arc, radii, 60, 32, flat);
    EXPECT_EQ(open_edge_count(tube), 0);
    EXPECT_GT(volume(tube), 0);
    EXPECT_NEAR(volume(tube), exact * polygon_factor(32), 0.02 * exact);
  }
  // Constant radius in the middle 3/5 of the arc, linear tapers over the first and last 1/5:
  // π r² L (3/5 + 2 · 1/5 · 1/3).
  const double expected = kPi * 0.01 * 0.01 * bend * arc * (0.6 + 0.4 / 3);
  EXPECT_NEAR(bent_tube_volume(bend, arc, {0, 0.01, 0.01, 0.01, 0.01, 0}, 2001), expected,
              1e-3 * expected);
  const Mesh flat = bent_tube(bend, arc, radii, 60, 32, true);
  EXPECT_NEAR(bounds_min(flat).y(), 0.0, 1e-9);
}

TEST(ProceduralMesh, TransformsKeepClosureAndMirroringKeepsOrientation) {
  Mesh m = revolve({{0, 0}, {0.02, 0}, {0.02, 0.05}, {0, 0.05}}, 24);
  const double v = volume(m);
  m.scale({-1, 1, 2});  // a mirror: the winding is flipped back so the volume stays positive
  EXPECT_NEAR(volume(m), 2 * v, 1e-12);
  m.rotate(Eigen::Matrix3d(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitX())));
  m.translate({1, 2, 3});
  EXPECT_NEAR(volume(m), 2 * v, 1e-12);
  EXPECT_EQ(open_edge_count(m), 0);
  Mesh two = m;
  two.append(box({0.01, 0.01, 0.01}));
  EXPECT_EQ(open_edge_count(two), 0);
  // A missing triangle opens three edges.
  two.triangles.pop_back();
  EXPECT_EQ(open_edge_count(two), 3);
}

TEST(ProceduralMesh, BadInputIsAnError) {
  EXPECT_THROW(revolve({{0, 0}, {0.01, 0}}, 16), Error);                         // too short
  EXPECT_THROW(revolve({{0.01, 0}, {0.02, 0.1}, {0, 0.1}}, 16), Error);          // off axis
  EXPECT_THROW(revolve({{0, 0}, {0, 0.05}, {0.01, 0.1}, {0, 0.1}}, 16), Error);  // on axis inside
  EXPECT_THROW(revolve({{0, 0}, {0.01, 0}, {0, 0.1}}, 2), Error);                // segments
  EXPECT_THROW(box({0.1, 0, 0.1}), Error);
  EXPECT_THROW(extrude({{0, 0}, {0.1, 0}, {0, 0.1}}, 0), Error);
  EXPECT_THROW(extrude({{0, 0}, {0, 0.1}, {0.1, 0}}, 0.1), Error);  // clockwise
  EXPECT_THROW(bent_tube(0.1, 1, {0.01, 0.02, 0}, 10, 8), Error);   // open end
  EXPECT_THROW(ellipsoid({0.1, -0.1, 0.1}, 8, 8), Error);
}

TEST(ProceduralMesh, ObjTextLoadsInMuJoCoWithTheSameVolume) {
  const std::vector<ProfilePoint> profile{{0, 0}, {0.03, 0}, {0.035, 0.05}, {0.01, 0.1}, {0, 0.1}};
  const Mesh mesh = revolve(profile, 32);
  const std::string obj = to_obj(mesh);
  std::istringstream lines(obj);
  std::string line;
  std::size_t v = 0, vt = 0, vn = 0, f = 0;
  while (std::getline(lines, line)) {
    if (line.rfind("v ", 0) == 0) ++v;
    if (line.rfind("vt ", 0) == 0) ++vt;
    if (line.rfind("vn ", 0) == 0) ++vn;
    if (line.rfind("f ", 0) == 0) ++f;
  }
  EXPECT_EQ(v, mesh.positions.size());
  EXPECT_EQ(vt, mesh.positions.size());
  EXPECT_EQ(vn, mesh.positions.size());
  EXPECT_EQ(f, mesh.triangles.size());

  VirtualFiles files;
  files.add("m.obj", obj);
  files.add("m.xml",
            "<mujoco><compiler exactmeshinertia='true'/>"
            "<asset><mesh name='m' file='m.obj'/></asset><worldbody><body>"
            "<freejoint/><geom type='mesh' mesh='m' density='1000'/></body></worldbody></mujoco>");
  ModelPtr model = compile_model(files, "m.xml");
  EXPECT_GE(model->mesh_texcoordadr[0], 0);  // the uvs were read
  // MuJoCo 2.2 keeps one vertex per triangle corner.
  EXPECT_EQ(model->mesh_vertnum[0], 3 * static_cast<int>(mesh.triangles.size()));
  EXPECT_NEAR(model->body_mass[1], 1000 * volume(mesh), 0.005 * 1000 * volume(mesh));
}

}  // namespace
}  // namespace icub::sim
