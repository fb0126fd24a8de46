# On-the-fly learning in human mode (paper §2.2, FACTS §2): a demonstrator holds each object in
# front of the iCub and moves it; the robot tracks it with its motion detector, crops 80×80 around
# the detected box and learns it on the fly ("train <label>"). Then the objects are shown again
# and the robot is asked "what"; answers are voted over 15 frames (share ≥ 0.75) as in the real
# app. `icub-twin demo` runs this file. Schema: scenarios/include/scenarios/scenario_spec.hpp.
name: on-the-fly-human
mode: human
seed: 1
world:
  day: {index: 1, seed: 11}
  objects: {mug: mug_2, car: toy_car_1, ball: ball_3, bottle: bottle_1}
pipeline: {coder: bce, pooling: max, dictionary_size: 128, classifier: rls}
voting: {buffer: 15, share: 0.75}
defaults: {train_seconds: 8, what_seconds: 4}
script:
  - train mug
  - train car
  - train ball
  - train bottle
  - what mug
  - what car
  - what ball
  - what bottle
  - forget bottle
  - what ball
criteria:
  - {metric: frame_accuracy, op: ">=", value: 0.6, units: fraction}
  - {metric: voted_accuracy, op: ">=", value: 0.8, units: fraction}
  - {metric: request_accuracy, op: ">=", value: 0.8, units: fraction}
  - {metric: answered_fraction, op: ">=", value: 1.0, units: fraction}
  # The typical voted reaction time (paper §4.3's real-time use); the slowest request is reported
  # as reaction_time_max_s (2.65 s measured: a bottle seen at another distance than in training).
  - {metric: reaction_time_median_s, op: "<=", value: 1.5, units: s}
