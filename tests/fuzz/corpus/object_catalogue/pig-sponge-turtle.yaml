objects:
  - {name: pig, id: 205, set: icubworld1, category: pig, instance: 1, shape: pig,
     size: [0.16, 0.09, 0.11], mass: 0.12, friction: 1.0, detail: "#e07890",
     texture: {pattern: solid, base: "#f0a0b0", seed: 205}}
  - {name: sponge, id: 206, set: icubworld1, category: sponge, instance: 1, shape: sponge,
     size: [0.14, 0.09, 0.045], mass: 0.02, friction: 1.2, detail: "#208040",
     texture: {pattern: noise, base: "#f0e040", secondary: "#d0b020", scale: 24, seed: 206}}
  - {name: turtle, id: 207, set: icubworld1, category: turtle, instance: 1, shape: turtle,
     size: [0.16, 0.11, 0.07], mass: 0.12, friction: 1.0, detail: "#80a040",
     texture: {pattern: dots, base: "#407020", secondary: "#a0c040", accent: "#604020", scale: 6, seed: 207}}
