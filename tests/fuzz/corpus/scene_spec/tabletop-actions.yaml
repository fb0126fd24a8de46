# The table-top scene of the shipped table-top scenario (scenarios/table-top.yaml): the default
# table (models/scenes/tabletop.yaml) with four objects the iCub's hand can close around — two
# bottles and two cans, 5.5-6.6 cm across and 12-20 cm tall. The default scene's mug (7.5 cm
# across, 9 cm tall), toy car (6 cm tall) and ball slip out of, are too low for, or roll away from
# the physical side grasp (docs/scenarios.md). The objects stand in two rows so that every push
# has a free corridor and a forearm path that sweeps no other object (front row 26 cm apart,
# back row 20 cm, 17 cm between the rows). Units: metres, radians; +x forward from the robot,
# +y left, +z up. Schema: sim/include/sim/model/scene_spec.hpp (unknown keys are errors).
name: tabletop-actions
timestep: 0.002

table:
  position: [0.45, 0.0]
  size: [0.6, 1.0]
  height: 0.55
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

objects:
  - {name: bottle, catalogue: bottle_1, pose: [0.33, -0.13]}        # blue "AQUA" label, 0.22 kg
  - {name: can, catalogue: can_1, pose: [0.33, 0.13]}               # 0.35 kg
  - {name: slim_can, catalogue: can_4, pose: [0.50, -0.10]}         # 5.5 cm across, 0.30 kg
  - {name: green_bottle, catalogue: bottle_2, pose: [0.50, 0.10]}   # 0.18 kg

robot:
  camera: {width: 320, height: 240}
  look_at: [0.42, 0.0, 0.60]
  # Both forearms raised, the hands above the table's near edge (the table-top actions' home:
  # the palm 25 cm above the table, 25 cm to the side). The arms hanging beside the table (all
  # zeros) get caught on its edge when the torso leans for a reach.
  joints: {l_shoulder_pitch: -1.356, l_shoulder_roll: 2.806, l_shoulder_yaw: 1.641, l_elbow: 1.850,
           l_wrist_prosup: -0.873, l_wrist_pitch: 0.175, l_wrist_yaw: -0.436,
           r_shoulder_pitch: -1.357, r_shoulder_roll: 2.806, r_shoulder_yaw: 1.641, r_elbow: 1.850,
           r_wrist_prosup: -0.873, r_wrist_pitch: 0.175, r_wrist_yaw: -0.436}

variation:
  seed: 0
