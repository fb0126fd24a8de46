objects:
  - {name: duck_1, id: 91, set: categorization, category: duck, instance: 1, shape: duck,
     size: [0.10, 0.075, 0.09], mass: 0.06, friction: 0.9, detail: "#f08020",
     texture: {pattern: solid, base: "#f0d020", seed: 91}}
  - {name: hammer_1, id: 101, set: categorization, category: hammer, instance: 1, shape: hammer,
     size: [0.28, 0.10, 0.028], mass: 0.40, friction: 0.8, detail: "#d02020",
     texture: {pattern: noise, base: "#c08850", secondary: "#8a5a30", scale: 20, seed: 101}}
  - {name: bananas, id: 201, set: icubworld1, category: bananas, instance: 1, shape: bananas,
     size: [0.20, 0.14, 0.04], mass: 0.35, friction: 0.8, detail: "#604020",
     texture: {pattern: noise, base: "#f0d830", secondary: "#c0a020", scale: 12, seed: 201}}
  - {name: octopus, id: 204, set: icubworld1, category: octopus, instance: 1, shape: octopus,
     size: [0.18, 0.18, 0.12], mass: 0.10, friction: 1.0, detail: "#a040c0",
     texture: {pattern: dots, base: "#a040c0", secondary: "#e0a0f0", accent: "#f0f0f0", scale: 8, seed: 204}}
