// Lab days (sim/lab/lab_day.hpp).
#include "sim/lab/lab_day.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include "common/error.hpp"
#include "exploration/day_random.hpp"

namespace icub::sim {
namespace {

// The lab's own stream of the day seed (the scene's jitters use another).
class DayLabRandom : public detail::DayRandom {
 public:
  explicit DayLabRandom(std::uint64_t seed) : DayRandom(seed, 0x1AB0DA7ull) {}
};

// How far a prop of each kind wanders between days: position (m) and yaw (rad).
std::pair<double, double> day_motion(LabPropKind kind) {
  switch (kind) {
    case LabPropKind::chair:
      return {0.3, 0.8};
    case LabPropKind::monitor:
      return {0.04, 0.25};
    case LabPropKind::desk:
      return {0.06, 0.04};
    default:
      return {0.04, 0.03};
  }
}

void move_prop(LabProp& prop, const RoomSpec& room, DayLabRandom& random) {
  const auto [reach, turn] = day_motion(prop.kind);
  LabProp moved = prop;
  moved.position += Eigen::Vector2d(random.uniform(-reach, reach), random.uniform(-reach, reach));
  moved.yaw = prop.yaw.value_or(std::atan2(-prop.position.y(), -prop.position.x())) +
              random.uniform(-turn, turn);
  try {
    check_lab_prop(moved, room, "lab");
    prop = moved;
  } catch (const Error&) {
    // Against a wall or too near the robot: the prop stays where the scene puts it today.
  }
}

// Daylight: morning (warm, low), overcast (cool, diffuse) or afternoon (neutral, high).
void set_daylight(LabProp& window, DayLabRandom& random) {
  const double kind = random.uniform(0.0, 1.0);
  Eigen::Vector3d colour = kind < 0.33   ? Eigen::Vector3d(1.0, 0.86, 0.70)
                           : kind < 0.66 ? Eigen::Vector3d(0.82, 0.88, 1.0)
                                         : Eigen::Vector3d(1.0, 0.97, 0.92);
  for (int c = 0; c < 3; ++c)
    colour[c] = std::clamp(colour[c] + random.uniform(-0.04, 0.04), 0.0, 1.0);
  window.light_colour = colour;
  const double base = window.intensity < 0.0 ? 0.35 : window.intensity;
  window.intensity = std::clamp(base * random.uniform(0.55, 1.3), 0.05, 1.0);
  // Inward from the wall, turned ±0.5 rad in azimuth, 15-55° below the horizon.
  const double inward = window.wall == LabWall::front  ? M_PI
                        : window.wall == LabWall::back ? 0.0
                        : window.wall == LabWall::left ? -M_PI / 2
                                                       : M_PI / 2;
  const double azimuth = inward + random.uniform(-0.5, 0.5);
  const double elevation = random.uniform(0.26, 0.96);
  window.light_direction =
      Eigen::Vector3d(std::cos(elevation) * std::cos(azimuth),
                      std::cos(elevation) * std::sin(azimuth), -std::sin(elevation));
}

}  // namespace

void apply_lab_day(SceneSpec& scene, const AcquisitionDay& day) {
  if (!day.backgrounds.empty()) scene.lab.photos = day.backgrounds;
  DayLabRandom random(day.seed);
  const std::uint64_t poster_shift = random.next() % 1024;
  int lights_on = 0;
  int poster_ordinal = 0;
  for (LabProp& prop : scene.lab.props) {
    const std::uint64_t look = random.next();
    switch (prop.kind) {
      case LabPropKind::ceiling_light:
        prop.on = random.uniform(0.0, 1.0) < 0.75;
        lights_on += prop.on ? 1 : 0;
        break;
      case LabPropKind::window:
        set_daylight(prop, random);
        break;
      case LabPropKind::poster:
        // Another poster; with photos, the ones after it in turn.
        prop.seed = look;
        prop.photo = static_cast<int>(
            (static_cast<std::uint64_t>(prop.photo >= 0 ? prop.photo : poster_ordinal) +
             poster_shift) %
            1000000);
        ++poster_ordinal;
        break;
      case LabPropKind::monitor:
        prop.seed = look;  // other windows on the screen
        move_prop(prop, scene.room, random);
        break;
      case LabPropKind::whiteboard:
        prop.seed = look;  // wiped and written again
        break;
      default:
        if (placement_of(prop.kind) == LabPlacement::floor) move_prop(prop, scene.room, random);
    }
  }
  // Nobody works in the dark: a day with every panel off switches the first one back on.
  if (lights_on == 0)
    for (LabProp& prop : scene.lab.props)
      if (prop.kind == LabPropKind::ceiling_light) {
        prop.on = true;
        break;
      }
}

}  // namespace icub::sim
