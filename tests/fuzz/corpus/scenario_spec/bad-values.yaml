name: t
mode: human
seed: -3
world: {objects: {mug: mug_2}}
script:
  - train mug
  - what: {object: nothing, seconds: .inf}
