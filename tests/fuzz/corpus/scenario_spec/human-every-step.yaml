const char* kHuman = R"(name: t
mode: human
seed: 4
world:
  objects: {mug: mug_2, car: car_1}
  test_day: {index: 2, seed: 9}
pipeline: {coder: llc, pooling: mlcw, dictionary_size: 64, classifier: svm, c: 2}
voting: {buffer: 10, share: 0.8}
defaults: {train_seconds: 3, what_seconds: 2}
script:
  - train mug
  - train: {label: car, seconds: 1.5}
  - what mug
  - what: {object: car_1, expect: car, seconds: 1, day: 1}
  - forget all
criteria:
  - {metric: voted_accuracy, op: ">=", value: 0.8, units: fraction}
)";

