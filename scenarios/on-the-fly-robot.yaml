# On-the-fly learning in robot mode (paper §2.2): each object is handed to the iCub's
# right hand; the arm explores random waypoints while the gaze follows the hand, and the crop
# (160×160) is a square around the hand projected through the kinematics. Every hand-over holds
# the object differently, so each object is taught twice (two hand-overs, as a teacher would);
# then the robot is handed each object once more and asked "what".
name: on-the-fly-robot
mode: robot
seed: 2
world:
  day: {index: 1, seed: 21}
  objects: {mug: mug_1, car: car_2, box: box_2}
pipeline: {coder.type: bce, pooling.type: max, dictionary.size: 128, classifier.type: rls}
defaults: {train_seconds: 6, what_seconds: 4}
script:
  - train mug
  - train car
  - train box
  - train mug
  - train car
  - train box
  - what mug
  - what car
  - what box
criteria:
  - {metric: frame_accuracy, op: ">=", value: 0.7, units: fraction}
  - {metric: voted_accuracy, op: ">=", value: 0.8, units: fraction}
  - {metric: reaction_time_max_s, op: "<=", value: 1.5, units: s}
