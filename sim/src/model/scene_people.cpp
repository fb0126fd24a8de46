// The `people:` list of a scene file (SceneSpec::people) and the checks of a PersonSpec.
#include "model/scene_people.hpp"

#include <cmath>
#include <set>

#include "common/error.hpp"

namespace icub::sim {
namespace {

using namespace yaml;

constexpr double kBodyRadius = 0.3;  // a person keeps this far from the walls, m

void require(bool ok, const std::string& field, const std::string& message) {
  if (!ok) throw Error(message).field(field);
}

// Distance from the origin (the robot) to the segment a → b.
double segment_distance(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = b - a;
  const double length2 = d.squaredNorm();
  const double t = length2 > 0.0 ? std::clamp(-a.dot(d) / length2, 0.0, 1.0) : 0.0;
  return (a + t * d).norm();
}

bool inside(const Eigen::Vector2d& p, const RoomSpec& room) {
  return std::abs(p.x()) <= room.half_extent - kBodyRadius &&
         std::abs(p.y()) <= room.half_extent - kBodyRadius;
}

}  // namespace

void check_person(const PersonSpec& person, const RoomSpec& room, const std::string& field) {
  require(!person.name.empty() && person.name.size() <= 64 &&
              person.name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                            "0123456789_-") == std::string::npos,
          field + ".name", "must be 1-64 letters, digits, '_' or '-'");
  const std::string room_text = "inside the room (" + std::to_string(kBodyRadius) +
                                " m from walls at ±" + std::to_string(room.half_extent) + " m)";
  require(inside(person.position, room), field + ".position", "must stand " + room_text);
  const double distance = person.position.norm();
  require(distance >= kMinPersonDistance && distance <= kMaxPersonDistance, field + ".position",
          "must stand 1 to 4.5 m from the robot, got " + std::to_string(distance) + " m");
  require(std::isfinite(person.facing) && std::abs(person.facing) <= 7.0, field + ".facing",
          "must lie in [-7, 7] rad");
  require(std::isfinite(person.speed) && person.speed > 0.0 && person.speed <= 3.0,
          field + ".speed", "must lie in (0, 3] m/s");
  if (person.walk_to) {
    require(inside(*person.walk_to, room), field + ".walk_to", "must lie " + room_text);
    require(person.walk_to->norm() <= kMaxPersonDistance &&
                segment_distance(person.position, *person.walk_to) >= kMinPersonDistance,
            field + ".walk_to", "the walk must stay 1 to 4.5 m from the robot");
  }
}

void check_people(const std::vector<PersonSpec>& people, const RoomSpec& room) {
  require(people.size() <= kMaxPeople, "people",
          "at most " + std::to_string(kMaxPeople) + " people");
  std::set<std::string> names;
  for (std::size_t i = 0; i < people.size(); ++i) {
    const std::string field = "people[" + std::to_string(i) + "]";
    check_person(people[i], room, field);
    require(names.insert(people[i].name).second, field + ".name",
            "person name '" + people[i].name + "' is used twice");
  }
}

namespace detail {

void read_people(const YAML::Node& node, const YamlContext& context, const RoomSpec& room,
                 std::vector<PersonSpec>& people) {
  if (!node.IsSequence()) context.fail(node, "people", "expected a list of people");
  if (node.size() > kMaxPeople)
    context.fail(node, "people", "at most " + std::to_string(kMaxPeople) + " people");
  const NumberRange coordinate{-50.0, 50.0};
  std::set<std::string> names;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const std::string field = "people[" + std::to_string(i) + "]";
    MapReader map(node[i], field, context);
    PersonSpec person;
    person.name = "person_" + std::to_string(i);
    if (auto n = map.take("name"); n) person.name = as_string(n, map.field("name"), context);
    if (auto n = map.take("position"); n) {
      const auto v = as_numbers(n, map.field("position"), context, {2}, coordinate);
      person.position = {v[0], v[1]};
    }
    if (auto n = map.take("facing"); n)
      person.facing = as_number(n, map.field("facing"), context, {-7.0, 7.0});
    if (auto n = map.take("walk_to"); n) {
      const auto v = as_numbers(n, map.field("walk_to"), context, {2}, coordinate);
      person.walk_to = Eigen::Vector2d(v[0], v[1]);
    }
    if (auto n = map.take("speed"); n)
      person.speed = as_number(n, map.field("speed"), context, {0.0, 3.0, Bound::open});
    if (auto n = map.take("look_seed"); n)
      person.look_seed = as_seed(n, map.field("look_seed"), context);
    map.finish();
    try {
      check_person(person, room, field);
    } catch (Error& e) {
      e.file(context.file);
      if (!node[i].Mark().is_null()) e.line(node[i].Mark().line + 1);
      throw;
    }
    if (!names.insert(person.name).second)
      context.fail(node[i], field + ".name", "person name '" + person.name + "' is used twice");
    people.push_back(std::move(person));
  }
}

}  // namespace detail
}  // namespace icub::sim
