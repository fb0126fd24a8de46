objects:
  - {name: bottle_1, id: 11, set: categorization, category: bottle, instance: 1, shape: bottle,
     size: [0.065, 0.065, 0.20], mass: 0.22, friction: 0.9, detail: "#f0f0f0",
     texture: {pattern: label, base: "#2f6fd0", secondary: "#ffffff", accent: "#d02020", text: "AQUA", seed: 11}}
  - {name: mug_1, id: 21, set: categorization, category: mug, instance: 1, shape: mug,
     size: [0.115, 0.08, 0.095], mass: 0.30, friction: 0.8, detail: "#c82828",
     texture: {pattern: solid, base: "#c82828", seed: 21}}
  - {name: box_1, id: 31, set: categorization, category: box, instance: 1, shape: box,
     size: [0.06, 0.16, 0.22], mass: 0.25, friction: 0.7,
     texture: {pattern: label, base: "#f0d020", secondary: "#c02020", accent: "#ffffff", text: "CORN", seed: 31}}
  - {name: can_1, id: 41, set: categorization, category: can, instance: 1, shape: can,
     size: [0.066, 0.066, 0.122], mass: 0.35, friction: 0.6,
     texture: {pattern: label, base: "#d01818", secondary: "#f8f8f8", accent: "#d01818", text: "COLA", seed: 41}}
