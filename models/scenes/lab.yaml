# The lab: the table-top scene of tabletop.yaml (the same table, objects, lights and robot) in a
# lab room as the iCub's head sees it in iCubWorld — desks with lit monitors, chairs, shelves,
# a cabinet, posters, a whiteboard, a door, a window letting daylight in, fluorescent ceiling
# panels, and people at several depths behind the table. The dataset presets' default scene.
# Units: metres, radians; +x forward from the robot, +y left, +z up.
# Schema: sim/include/sim/model/scene_spec.hpp, the lab: sim/include/sim/lab/lab_spec.hpp and
# docs/lab.md (unknown keys are errors).
name: lab
timestep: 0.002

table:
  position: [0.45, 0.0]
  size: [0.6, 1.0]
  height: 0.55
  thickness: 0.03
  surface: {colour: [0.55, 0.40, 0.28], texture: wood, texture_scale: 0.3}

room:
  floor: {colour: [0.42, 0.44, 0.47], texture: noise, texture_scale: 1.0}   # linoleum
  walls: {colour: [0.86, 0.85, 0.80], texture: plain}
  half_extent: 4.5               # people stand up to 4 m away
  wall_height: 2.8

lights:
  - {position: [0.3, 0.8, 2.4], direction: [0.1, -0.3, -1.0], intensity: 0.55}
  - {position: [0.6, -1.0, 2.2], direction: [-0.1, 0.4, -1.0], intensity: 0.35, cast_shadow: false}

lab:
  props:
    # Desks with monitors on their far side (a monitor's position is its foot on the desk top).
    - {kind: desk, name: desk_left, position: [2.2, 2.0], seed: 11}
    - {kind: monitor, name: monitor_left, position: [2.35, 2.13], screen: code, seed: 12}
    - {kind: chair, name: chair_left, position: [1.75, 2.35], yaw: 0.9, seed: 13}
    - {kind: desk, name: desk_right, position: [2.4, -2.2], seed: 21}
    - {kind: monitor, name: monitor_right, position: [2.55, -2.33], screen: desktop, seed: 22}
    - {kind: chair, name: chair_right, position: [1.9, -1.75], yaw: -0.8, seed: 23}
    - {kind: desk, name: desk_front, position: [3.7, 0.6], seed: 31}
    - {kind: monitor, name: monitor_front_a, position: [3.85, 0.3], screen: plot, seed: 32}
    - {kind: monitor, name: monitor_front_b, position: [3.85, 0.9], screen: code, seed: 33}
    - {kind: chair, name: chair_front, position: [3.25, 0.85], yaw: 0.2, seed: 34}
    # Storage: a shelf with the lab's things (the catalogue's scenery set), another one with books
    # and jars.
    - {kind: shelf, name: shelf_front, position: [3.95, -2.45], seed: 41,
       objects: [hand_soap, pen_case, binder, pot_plant]}
    - {kind: shelf, name: shelf_side, position: [2.4, 3.95], yaw: -1.5708, seed: 42}
    - {kind: cabinet, name: cabinet, position: [3.95, 2.0], size: [0.5, 0.8, 0.9], seed: 43}
    # The front wall: a window, posters, the whiteboard and the door.
    - {kind: window, name: window, wall: front, at: 2.9, height: 1.55, seed: 51}
    - {kind: poster, name: poster_a, wall: front, at: 0.9, height: 1.75, seed: 52}
    - {kind: poster, name: poster_b, wall: front, at: 1.65, height: 1.65, size: [0.5, 0.7], seed: 53}
    - {kind: whiteboard, name: whiteboard, wall: front, at: -0.9, height: 1.5, seed: 54}
    - {kind: door, name: door, wall: front, at: -3.6, seed: 55}
    - {kind: poster, name: poster_c, wall: left, at: 3.2, height: 1.7, seed: 56}
    # Fluorescent panels; one of them also lights the room (each light costs render time).
    - {kind: ceiling_light, name: ceiling_a, position: [1.6, -1.0], intensity: 0.0}
    - {kind: ceiling_light, name: ceiling_b, position: [1.6, 1.0], intensity: 0.0}
    - {kind: ceiling_light, name: ceiling_c, position: [3.2, -1.0], intensity: 0.0}
    - {kind: ceiling_light, name: ceiling_d, position: [3.2, 1.0], intensity: 0.18}

people:                          # drawn and walked by the sessions (docs/lab.md); one walks
  - {name: colleague, position: [1.7, 1.3], facing: 2.6, look_seed: 1}
  - {name: student, position: [3.6, -1.0], facing: 3.14159, look_seed: 2}
  - {name: walker, position: [2.9, -2.5], walk_to: [2.9, 2.5], speed: 0.7, look_seed: 3}

objects:
  - {name: mug, catalogue: mug_2, pose: [0.38, 0.13]}
  - {name: bottle, catalogue: bottle_1, pose: [0.50, -0.14]}
  - {name: car, catalogue: car_1, pose: [0.36, -0.08, 0.551, 0.9239, 0, 0, 0.3827]}
  - {name: ball, catalogue: ball_3, pose: [0.46, 0.0]}
  - {name: box, catalogue: box_2, pose: [0.56, 0.17]}

robot:
  camera: {width: 320, height: 240}
  look_at: [0.46, 0.0, 0.58]

variation:
  seed: 0
