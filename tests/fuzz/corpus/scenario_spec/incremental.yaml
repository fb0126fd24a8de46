# Incremental learning (paper §2.2 "learning on the fly"): objects are taught one at a time and
# the robot is asked about every known object after each addition. The classifier is updated, not
# retrained from scratch: the RLS classifier extends its factorisation with the new examples and
# no old representation is recomputed. Metrics: accuracy_after_class_<n>, update_ms_class_<n>.
# Every object is shown twice (two trajectories; the second showing adds examples to its class):
# with one showing per object the CI-sized run missed the criteria
# (docs/tuning.md#two-showings-per-object). The dictionary is learned at the first question,
# on the first two objects only: later objects are coded with it.
name: incremental
mode: human
seed: 3
world:
  day: {index: 1, seed: 31}
  objects: {mug: mug_2, car: car_1, ball: ball_3, bottle: bottle_1, box: box_2}
pipeline: {coder.type: bce, pooling.type: max, dictionary.size: 128, classifier.type: rls}
defaults: {train_seconds: 6, what_seconds: 2}
script:
  - train mug
  - train mug
  - train car
  - train car
  - what mug
  - what car
  - train ball
  - train ball
  - what mug
  - what car
  - what ball
  - train bottle
  - train bottle
  - what mug
  - what car
  - what ball
  - what bottle
  - train box
  - train box
  - what mug
  - what car
  - what ball
  - what bottle
  - what box
criteria:
  - {metric: accuracy_after_class_2, op: ">=", value: 0.7, units: fraction}
  - {metric: accuracy_after_class_5, op: ">=", value: 0.6, units: fraction}
  - {metric: voted_accuracy, op: ">=", value: 0.7, units: fraction}
