# The scene of docs/images/user-mesh.png: two user objects (examples/objects/make_example_objects.py)
# beside a built-in mug, seen from the left eye:
#   icub-twin render --objects my_objects --scene examples/objects/user_objects_scene.yaml \
#     --out user-mesh.png --width 480 --height 360
name: user-objects
objects:
  - {catalogue: vase, pose: [0.36, 0.07]}
  - {catalogue: hex_block, pose: [0.34, -0.08]}
  - {catalogue: mug_1, pose: [0.44, 0.0]}
robot: {look_at: [0.38, 0.0, 0.65]}
