objects:
  - {name: ball_1, id: 51, set: categorization, category: ball, instance: 1, shape: ball,
     size: [0.07, 0.07, 0.07], mass: 0.058, friction: 1.0,
     texture: {pattern: noise, base: "#c8e030", secondary: "#e8f880", scale: 16, seed: 51}}
  - {name: car_1, id: 61, set: categorization, category: toy_car, instance: 1, shape: toy_car,
     size: [0.14, 0.07, 0.06], mass: 0.12, friction: 0.8,
     texture: {pattern: label, base: "#d02020", secondary: "#f8f8f8", accent: "#101010", text: "07", seed: 61}}
  - {name: banana_1, id: 71, set: categorization, category: banana, instance: 1, shape: banana,
     size: [0.19, 0.06, 0.038], mass: 0.15, friction: 0.8,
     texture: {pattern: noise, base: "#f0d830", secondary: "#a08020", scale: 10, seed: 71}}
  - {name: book_1, id: 81, set: categorization, category: book, instance: 1, shape: book,
     size: [0.21, 0.15, 0.03], mass: 0.40, friction: 0.6, detail: "#f4f0e0",
     texture: {pattern: label, base: "#2040a0", secondary: "#f0f0f0", accent: "#c02020", text: "ATLAS", seed: 81}}
