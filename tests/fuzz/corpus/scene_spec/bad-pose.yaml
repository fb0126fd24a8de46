objects:
  - {catalogue: mug_1, pose: [0.4, 0.0]}
  - {catalogue: box_1, pose: [0.5, 0.1, 0.8, 1]}
