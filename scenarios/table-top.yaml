# The table-top use case (paper §2.2): objects stand on the table; the robot finds candidates in
# its own images (depth table plane + colour blobs, never the ground-truth segmentation), the
# teacher names each one from a single viewpoint, then asks "what"/"where" and has the robot
# point at, touch, push and grasp the requested objects. Actions are judged physically (point:
# fingertip ray within 3 cm; touch: contact; push: target ≥ 5 cm, others < 1 cm; grasp: lifted
# ≥ 5 cm for 2 s) and count only when the recognised object is the requested one.
name: table-top
mode: table-top
seed: 4
world:
  table_objects: 4      # the default scene's first four objects (mug, bottle, car, ball)
  grasp_weld: true      # the hand's weld fallback holds a grasp target its fingers touch
pipeline: {coder: bce, pooling: max, dictionary_size: 64, classifier: rls}
script:
  - name mug
  - name bottle
  - name car
  - name ball
  - what mug
  - what ball
  - where bottle
  - where car
  - point ball
  - touch car
  - push mug
  - grasp bottle
criteria:
  - {metric: request_accuracy, op: ">=", value: 0.5, units: fraction}
  - {metric: where_accuracy, op: ">=", value: 0.5, units: fraction}
  - {metric: action_success_rate, op: ">=", value: 0.8, units: fraction}
