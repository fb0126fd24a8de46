# The table-top use case (paper §2.2): four objects stand on the table; the robot finds candidates
# in its own images (depth table plane, never the ground-truth segmentation), the teacher names
# each one from a single viewpoint, then asks "what"/"where" and has the robot point at, touch,
# push and grasp EVERY object (16 action requests). Actions are judged physically (point:
# fingertip ray within 3 cm; touch: contact; push: target ≥ 5 cm, others < 1 cm; grasp: lifted
# ≥ 5 cm for 2 s, physical grasp — no weld) and count only when the recognised object is the
# requested one.
# The scene (models/scenes/tabletop-actions.yaml) holds objects chosen to be graspable by the
# iCub's hand: two bottles and two cans (5.5-6.6 cm across, 12-20 cm tall). The default scene's
# mug, toy car and ball are not held by the physical side grasp (docs/scenarios.md).
name: table-top
mode: table-top
seed: 1
world:
  scene: ../models/scenes/tabletop-actions.yaml
pipeline: {coder.type: bce, pooling.type: max, dictionary.size: 64, classifier.type: rls}
script:
  - name bottle
  - name can
  - name slim_can
  - name green_bottle
  - what bottle
  - what slim_can
  - where can
  - where green_bottle
  - point bottle
  - point can
  - point slim_can
  - point green_bottle
  - touch bottle
  - touch can
  - touch slim_can
  - touch green_bottle
  - push bottle
  - push can
  - push slim_can
  - push green_bottle
  - grasp bottle
  - grasp can
  - grasp slim_can
  - grasp green_bottle
criteria:
  - {metric: request_accuracy, op: ">=", value: 0.5, units: fraction}
  - {metric: where_accuracy, op: ">=", value: 0.5, units: fraction}
  - {metric: action_success_rate, op: ">=", value: 0.8, units: fraction}
