// Bystanders (SceneSpec::people): add_people builds them standing at their start, labelled as
// scenery; update_people walks a walker to its turning point and back, legs swinging, and leaves
// a standing person where they stand. Bad specs are errors naming the field.
#include <gtest/gtest.h>

#include <cmath>

#include "common/error.hpp"
#include "sim/model/person_fragment.hpp"
#include "sim/objects/object_catalogue.hpp"
#include "sim/runtime/world.hpp"

namespace icub::sim {
namespace {

std::vector<PersonSpec> two_people() {
  PersonSpec walker;
  walker.name = "walker";
  walker.position = {2.0, 1.2};
  walker.walk_to = Eigen::Vector2d(2.0, -1.2);
  walker.speed = 0.8;
  walker.look_seed = 4;
  PersonSpec stander;
  stander.name = "stander";
  stander.position = {1.6, 0.3};
  stander.look_seed = 5;
  return {walker, stander};
}

Eigen::Vector3d mocap(const World& world, const std::string& body) {
  const int m = world.model().body_mocapid[world.body_id(body)];
  return Eigen::Vector3d(world.data().mocap_pos + 3 * m);
}
Eigen::Quaterniond mocap_rotation(const World& world, const std::string& body) {
  const int m = world.model().body_mocapid[world.body_id(body)];
  const mjtNum* q = world.data().mocap_quat + 4 * m;
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
}

TEST(Bystanders, WalkersGoAndComeBackWithSwingingLegsAndStandersStay) {
  SceneSpec spec = load_scene_spec(default_scene_path());
  spec.people = two_people();
  World world(build_scene(spec, {}));  // build_scene adds the scene's people
  const PersonBodies walker = person_bodies("person_walker"),
                     stander = person_bodies("person_stander");
  for (const std::string* b : {&walker.torso, &walker.head, &stander.leg[0]})
    EXPECT_EQ(world.segmentation_id_of_body(world.body_id(*b)), segmentation_id::room);
  // Built in the pose of time 0: on the floor at the start.
  const PersonBuild build = person_build(person_look(4));
  EXPECT_NEAR(mocap(world, walker.torso).y(), 1.2, 1e-9);
  EXPECT_NEAR(mocap(world, walker.torso).z(), build.hip_height, 1e-9);

  const double period = 2.0 * 2.4 / 0.8;  // there and back
  auto torso_at = [&](double t) {
    update_people(world, world.spec().people, t);
    world.forward();
    return world.body_pose(walker.torso).position;
  };
  const Eigen::Vector3d start = torso_at(0.0);
  EXPECT_NEAR(start.y(), 1.2, 1e-9);
  EXPECT_NEAR(torso_at(period / 4).y(), 0.0, 1e-9);
  EXPECT_NEAR(torso_at(period / 2).y(), -1.2, 1e-9);
  EXPECT_NEAR(torso_at(3 * period / 4).y(), 0.0, 1e-9);
  EXPECT_LT((torso_at(period) - start).norm(), 1e-9);
  EXPECT_LT((torso_at(2.5 * period) - torso_at(0.5 * period)).norm(), 1e-9);
  // Going out it faces −y, coming back +y.
  torso_at(period / 8);
  const Eigen::Vector3d out = mocap_rotation(world, walker.torso) * Eigen::Vector3d::UnitX();
  torso_at(5 * period / 8);
  const Eigen::Vector3d back = mocap_rotation(world, walker.torso) * Eigen::Vector3d::UnitX();
  EXPECT_LT(out.y(), -0.9);
  EXPECT_GT(back.y(), 0.9);
  // The legs swing: the right foot is ahead of the hip at some times and behind it at others.
  double most_ahead = -1.0, most_behind = 1.0;
  for (int k = 0; k < 40; ++k) {
    torso_at(k * period / 80);
    const Eigen::Vector3d hip = mocap(world, walker.leg[0]);
    const Eigen::Vector3d foot =
        hip + mocap_rotation(world, walker.leg[0]) * Eigen::Vector3d(0, 0, -build.leg);
    const double ahead = (foot - hip).dot(out);
    most_ahead = std::max(most_ahead, ahead);
    most_behind = std::min(most_behind, ahead);
    EXPECT_NEAR(foot.z(), 0.0, 0.12) << "the foot stays near the floor";
  }
  EXPECT_GT(most_ahead, 0.15);
  EXPECT_LT(most_behind, -0.15);
  // The stander does not move.
  const Eigen::Vector3d stands = mocap(world, stander.torso);
  torso_at(1.7);
  EXPECT_LT((mocap(world, stander.torso) - stands).norm(), 1e-12);
  EXPECT_NEAR(stands.x(), 1.6, 1e-9);
}

TEST(Bystanders, LooksComeFromTheSeedAndBadSpecsAreErrors) {
  SceneSpec spec = load_scene_spec(default_scene_path());
  BuiltScene built = build_scene(spec, {});
  std::vector<PersonSpec> people = two_people();
  people[1].name = "walker";
  try {
    add_people(built, people);
    FAIL() << "two people of one name";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("people[1].name"), std::string::npos) << e.what();
  }
  people = two_people();
  people[0].speed = 0.0;
  EXPECT_THROW(add_people(built, people), Error);
  people = two_people();
  people[0].name = "a<b";
  EXPECT_THROW(add_people(built, people), Error);
}

}  // namespace
}  // namespace icub::sim
