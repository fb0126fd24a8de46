name: lab
timestep: 0.001
table: {position: [0.5, 0.1], size: [0.7, 1.2], height: 0.7, thickness: 0.04,
        surface: {colour: [0.1, 0.2, 0.3], texture: noise, texture_scale: 0.2}}
room: {floor: {texture: plain}, walls: {colour: [1, 1, 1]}, half_extent: 3, wall_height: 2}
lights:
  - {position: [1, 2, 3], direction: [0, 0, -2], intensity: 0.4, colour: [1, 0.9, 0.8], cast_shadow: false}
objects:
  - {catalogue: mug_1, pose: [0.4, 0.0]}
  - {name: tilted, catalogue: box_1, pose: [0.5, 0.1, 0.8, 0, 1, 0, 0], free: false}
clutter: {count: 2, seed: 9, categories: [ball, can], margin: 0.03}
robot: {urdf: robot.urdf, camera: {width: 640, height: 480, fx: 440}, joints: {neck_pitch: -0.2},
        look_at: [0.4, 0, 0.7]}
variation: {seed: 3, light_intensity: 0.1, colour: 0.05, object_position: 0.01, object_yaw: 0.2,
            object_look: true}
