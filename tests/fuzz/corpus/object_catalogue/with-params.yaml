objects:
  - {name: bottle_2, id: 12, set: categorization, category: bottle, instance: 2, shape: bottle,
     size: [0.055, 0.055, 0.17], mass: 0.18, friction: 0.9, detail: "#1a4d1a", params: {neck_radius: 0.3},
     texture: {pattern: stripes, base: "#2e8b3a", secondary: "#d8f0c0", scale: 6, seed: 12}}
  - {name: bottle_3, id: 13, set: categorization, category: bottle, instance: 3, shape: bottle,
     size: [0.075, 0.075, 0.24], mass: 0.30, friction: 0.9, detail: "#202020", params: {shoulder: 0.5, neck: 0.75},
     texture: {pattern: gradient, base: "#f0a020", secondary: "#c03010", seed: 13}}
