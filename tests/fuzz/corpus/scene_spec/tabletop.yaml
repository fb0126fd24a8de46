# The default table-top scene: the iCub at the origin facing +x, a wooden table in front of it
# with five catalogue objects (sim/objects/object_catalogue.hpp), the head and eyes fixating the middle of
# the table. Units: metres, radians; +x forward from the robot, +y left, +z up.
# Schema: sim/include/sim/model/scene_spec.hpp (unknown keys are errors).
name: tabletop
timestep: 0.002

table:
  position: [0.45, 0.0]      # centre of the top (x, y)
  size: [0.6, 1.0]           # depth (x) and width (y)
  height: 0.55               # top surface above the floor (the robot's waist is at 0.6)
  thickness: 0.03
  surface: {colour: [0.55, 0.40, 0.28], texture: wood, texture_scale: 0.3}

room:
  floor: {colour: [0.45, 0.45, 0.48], texture: checker, texture_scale: 0.5}
  walls: {colour: [0.80, 0.80, 0.76], texture: plain}
  half_extent: 2.5
  wall_height: 2.5

lights:
  - {position: [0.3, 0.8, 2.4], direction: [0.1, -0.3, -1.0], intensity: 0.55}
  - {position: [0.6, -1.0, 2.2], direction: [-0.1, 0.4, -1.0], intensity: 0.35, cast_shadow: false}

objects:                     # pose [x, y] stands the object on the table; [x, y, z, qw, qx, qy, qz]
  - {name: mug, catalogue: mug_2, pose: [0.38, 0.13]}
  - {name: bottle, catalogue: bottle_1, pose: [0.50, -0.14]}
  - {name: car, catalogue: car_1, pose: [0.36, -0.08, 0.551, 0.9239, 0, 0, 0.3827]}
  - {name: ball, catalogue: ball_3, pose: [0.46, 0.0]}
  - {name: box, catalogue: box_2, pose: [0.56, 0.17]}

robot:
  camera: {width: 320, height: 240}   # fx defaults to the real iCub's 219 px at 240 rows
  look_at: [0.46, 0.0, 0.58]          # both eyes fixate the middle of the objects at reset

variation:
  seed: 0                             # the table's wood grain; jitters below are off
