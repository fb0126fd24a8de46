// LabSpec — the furniture of a lab around the robot, read from a scene's `lab:` section
// (sim/model/scene_spec.hpp): desks, monitors with lit screens, chairs, shelves with objects,
// cabinets, posters, a window with daylight, a door, a whiteboard and fluorescent ceiling panels.
//
// Every prop is built from primitives and procedural textures (sim/lab/lab_fragment.hpp), takes
// its look from its own seed, and is scenery: segmentation id `room`. Three ways to place one:
//   floor props (desk, monitor, chair, shelf, cabinet): `position` [x, y] (or [x, y, z]: a monitor
//       stands on a desk top, z defaults to 0.74 for monitors and 0 otherwise) and `yaw`, the
//       direction its front faces (default: towards the robot at the origin);
//   wall props (poster, window, door, whiteboard): `wall` (front: x = +half_extent, back, left:
//       y = +half_extent, right), `at` (the horizontal coordinate along the wall: y on the front
//       and back walls, x on the side walls) and `height` of the centre above the floor;
//   ceiling lights: `position` [x, y] under the ceiling.
// `size` overrides the kind's default extents: floor props [depth, width, height], wall props and
// ceiling lights [width, height] (a panel's [length, width]). Floor props keep 1 m clear of the
// robot, so an object shown before the eyes stays the nearest thing (the depth cue).
//
//   lab:
//     photos: my-photos          # optional: PNG/JPEG photos hung as the posters
//     props:
//       - {kind: desk, position: [1.8, 1.2], seed: 3}
//       - {kind: monitor, position: [1.9, 1.2], content: code}
//       - {kind: poster, wall: front, at: -0.8, height: 1.6, seed: 5}
//       - {kind: ceiling_light, position: [1.5, 0.0], intensity: 0.15}
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/enum_names.hpp"

namespace icub::sim {

enum class LabPropKind {
  desk,
  monitor,
  chair,
  shelf,
  cabinet,
  poster,
  window,
  door,
  whiteboard,
  ceiling_light
};
inline constexpr auto kLabPropKindNames =
    enum_names<LabPropKind>("lab prop kind", {{LabPropKind::desk, "desk"},
                                              {LabPropKind::monitor, "monitor"},
                                              {LabPropKind::chair, "chair"},
                                              {LabPropKind::shelf, "shelf"},
                                              {LabPropKind::cabinet, "cabinet"},
                                              {LabPropKind::poster, "poster"},
                                              {LabPropKind::window, "window"},
                                              {LabPropKind::door, "door"},
                                              {LabPropKind::whiteboard, "whiteboard"},
                                              {LabPropKind::ceiling_light, "ceiling_light"}});

enum class LabPlacement { floor, wall, ceiling };
LabPlacement placement_of(LabPropKind kind);

enum class LabWall { front, back, left, right };
inline constexpr auto kLabWallNames = enum_names<LabWall>("wall", {{LabWall::front, "front"},
                                                                   {LabWall::back, "back"},
                                                                   {LabWall::left, "left"},
                                                                   {LabWall::right, "right"}});

// What a monitor shows; a poster without photos shows `art` or `chart`.
enum class LabScreen { desktop, code, plot };
inline constexpr auto kLabScreenNames = enum_names<LabScreen>(
    "screen content",
    {{LabScreen::desktop, "desktop"}, {LabScreen::code, "code"}, {LabScreen::plot, "plot"}});

struct LabProp {
  LabPropKind kind = LabPropKind::desk;
  std::string name;                    // unique among the props (geom prefix "lab_<name>")
  Eigen::Vector2d position{2.0, 0.0};  // floor props and ceiling lights: (x, y), m
  std::optional<double> elevation{};   // floor props: base height (unset: the kind's default)
  std::optional<double> yaw{};         // floor props: the front's direction, rad (unset: robot)
  LabWall wall = LabWall::front;       // wall props
  double at = 0.0;                     // wall props: position along the wall, m
  std::optional<double> height{};      // wall props: centre height, m (unset: the kind's)
  std::vector<double> size{};          // empty: the kind's default (see the header comment)
  std::uint64_t seed = 1;              // colours, texture, the shelf's primitive objects
  bool on = true;                      // ceiling lights and monitors: lit
  double intensity = -1.0;             // window daylight / ceiling light; < 0: the kind's
  std::optional<LabScreen> screen{};   // monitors (unset: from the seed)
  std::vector<std::string> objects{};  // shelves: catalogue objects on the boards
  std::optional<Eigen::Vector3d> light_direction{};  // window: daylight direction (unset: inward)
  Eigen::Vector3d light_colour{1.0, 0.96, 0.88};     // window daylight / ceiling light colour
  int photo = -1;  // posters with photos: which photo (−1: the poster's ordinal), modulo count
};

// Limits (docs/lab.md): the lab stays a few hundred geoms and within MuJoCo's eight GL lights.
inline constexpr std::size_t kMaxLabProps = 64;
inline constexpr std::size_t kMaxShelfObjects = 12;
// MuJoCo draws 8 GL lights, the headlight first; one more is kept for a session's own light.
inline constexpr std::size_t kMaxSceneLights = 6;

struct LabSpec {
  std::vector<LabProp> props{};
  // Photos for the posters: a directory of PNG/JPEG files (sim/lab/lab_photos.hpp); empty: the
  // posters are procedural. Relative paths in a scene file are relative to the file.
  std::string photos{};
};

struct RoomSpec;
// The default extents of a prop of this kind (3 numbers for floor props, 2 otherwise).
std::vector<double> default_lab_size(LabPropKind kind);
// The prop's extents: `size` or the default.
std::vector<double> lab_size(const LabProp& prop);
// Throws icub::Error naming `field` + ".<member>" for a prop outside the room, a bad size, a
// floor prop within 1 m of the robot, too many shelf objects, ...
void check_lab_prop(const LabProp& prop, const RoomSpec& room, const std::string& field);
// Every prop, unique names, the limits; `field` is "lab".
void check_lab(const LabSpec& lab, const RoomSpec& room, const std::string& field);
// The MuJoCo lights the props add (windows, lit ceiling lights with an intensity).
std::size_t lab_light_count(const LabSpec& lab);

}  // namespace icub::sim
