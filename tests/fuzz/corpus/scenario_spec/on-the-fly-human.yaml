# On-the-fly learning in human mode (paper §2.2): a demonstrator holds each object in
# front of the iCub and moves it; the robot tracks it with its motion detector, crops 80×80 around
# the detected box and learns it on the fly ("train <label>"). Then the objects are shown again
# and the robot is asked "what"; answers are voted over 15 frames (share ≥ 0.75) as in the real
# app. `icub-twin demo` runs this file. Schema: scenarios/include/scenarios/scenario_spec.hpp.
# The teacher shows every object twice, 6 s each time (12 s per object, the real app's ~10 s):
# a second showing is another trajectory — other poses and distances — and the examples are
# added to the class; one showing left an object unnamed when its question showed a pose its one
# training trajectory never had (docs/tuning.md#two-showings-per-object).
name: on-the-fly-human
mode: human
seed: 1
world:
  day: {index: 1, seed: 11}
  objects: {mug: mug_2, car: car_1, ball: ball_3, bottle: bottle_1}
# 256 words: with the demonstrator's hand and shirt in every crop, 128 left two of the five
# first answers wrong (docs/tuning.md#demo-dictionary).
pipeline: {coder.type: bce, pooling.type: max, dictionary.size: 256, classifier.type: rls}
voting: {buffer: 15, share: 0.75}
defaults: {train_seconds: 6, what_seconds: 4}
script:
  - train mug
  - train car
  - train ball
  - train bottle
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
  # Voted reaction time, from the request (or the object entering the view) to the first right
  # answer; the floor is 0.7 s (3 frames for the motion detector, 12 votes at 20 frames/s). The
  # typical and the mean over every request (all are answered, above) are within 1.5 s. The
  # slowest request (reaction_time_max_s, also p90) is NOT bounded by 1.5 s: a burst of wrong
  # frame answers can delay it (docs/tuning.md#two-showings-per-object).
  - {metric: reaction_time_median_s, op: "<=", value: 1.5, units: s}
  - {metric: reaction_time_mean_s, op: "<=", value: 1.5, units: s}
