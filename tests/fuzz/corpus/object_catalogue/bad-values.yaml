objects:
  - {name: mug_1, id: 5, set: categorization, category: mug, instance: 1, shape: mug,
     size: [0.115, 0.08, 0.095], mass: 9, friction: 0.8, detail: "#c8282",
     texture: {pattern: solid, base: "#c82828", seed: 21}}
  - {name: mug_1, id: 21, set: categorization, category: mug, instance: 1, shape: spoon, params: {nothing: 1}}
