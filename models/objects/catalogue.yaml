# The object catalogue of icub-twin (read by sim/src/objects/object_catalogue.cpp, see
# sim/include/sim/objects/object_catalogue.hpp and sim/include/sim/objects/object_shapes.hpp).
#
# Every object: name (unique), id (stable segmentation id >= 10; never renumber), set
# ("categorization": 10 shape categories x 4 instances; "icubworld1": the 7 iCubWorld 1.0 objects),
# category, instance (1-based), shape (geometry builder), size [x, y, z] = bounding box in metres
# (upright, x forward: mug handle, car front, hammer head), mass (kg), friction (sliding), params
# (optional shape parameters), texture {pattern: solid|stripes|checks|dots|gradient|noise|label,
# base, secondary, accent: "#rrggbb", scale, angle (degrees), text, seed}, detail (colour of caps,
# handles, wheels, beaks, pages...).
# Ids: category k of the categorization set uses 10*k + instance (bottle 11..14, mug 21..24, ...),
# the iCubWorld 1.0 objects 201..207. Reserved: 0 background, 1 robot, 2 table, 3 room/clutter,
# 4 human demonstrator.
objects:
  # --- bottle: body of revolution with shoulder, neck and cap
  - {name: bottle_1, id: 11, set: categorization, category: bottle, instance: 1, shape: bottle,
     size: [0.065, 0.065, 0.20], mass: 0.22, friction: 0.9, detail: "#f0f0f0",
     texture: {pattern: label, base: "#2f6fd0", secondary: "#ffffff", accent: "#d02020", text: "AQUA", seed: 11}}
  - {name: bottle_2, id: 12, set: categorization, category: bottle, instance: 2, shape: bottle,
     size: [0.055, 0.055, 0.17], mass: 0.18, friction: 0.9, detail: "#1a4d1a", params: {neck_radius: 0.3},
     texture: {pattern: stripes, base: "#2e8b3a", secondary: "#d8f0c0", scale: 6, seed: 12}}
  - {name: bottle_3, id: 13, set: categorization, category: bottle, instance: 3, shape: bottle,
     size: [0.075, 0.075, 0.24], mass: 0.30, friction: 0.9, detail: "#202020", params: {shoulder: 0.5, neck: 0.75},
     texture: {pattern: gradient, base: "#f0a020", secondary: "#c03010", seed: 13}}
  - {name: bottle_4, id: 14, set: categorization, category: bottle, instance: 4, shape: bottle,
     size: [0.06, 0.06, 0.19], mass: 0.20, friction: 0.9, detail: "#e05090",
     texture: {pattern: label, base: "#f4f4f4", secondary: "#e05090", accent: "#202060", text: "SODA", seed: 14}}
  # --- mug: cup with a real cavity and a handle (+x)
  - {name: mug_1, id: 21, set: categorization, category: mug, instance: 1, shape: mug,
     size: [0.115, 0.08, 0.095], mass: 0.30, friction: 0.8, detail: "#c82828",
     texture: {pattern: solid, base: "#c82828", seed: 21}}
  - {name: mug_2, id: 22, set: categorization, category: mug, instance: 2, shape: mug,
     size: [0.11, 0.075, 0.09], mass: 0.28, friction: 0.8, detail: "#f0f0f0",
     texture: {pattern: dots, base: "#f0f0f0", secondary: "#3050c0", accent: "#f0c020", scale: 10, seed: 22}}
  - {name: mug_3, id: 23, set: categorization, category: mug, instance: 3, shape: mug,
     size: [0.12, 0.085, 0.10], mass: 0.32, friction: 0.8, detail: "#8040a0",
     texture: {pattern: stripes, base: "#f0e0a0", secondary: "#8040a0", scale: 5, angle: 90, seed: 23}}
  - {name: mug_4, id: 24, set: categorization, category: mug, instance: 4, shape: mug,
     size: [0.10, 0.07, 0.085], mass: 0.25, friction: 0.8, detail: "#202020",
     texture: {pattern: label, base: "#202020", secondary: "#f0f0f0", accent: "#c06010", text: "CAFE", seed: 24}}
  # --- box: carton with printed faces
  - {name: box_1, id: 31, set: categorization, category: box, instance: 1, shape: box,
     size: [0.06, 0.16, 0.22], mass: 0.25, friction: 0.7,
     texture: {pattern: label, base: "#f0d020", secondary: "#c02020", accent: "#ffffff", text: "CORN", seed: 31}}
  - {name: box_2, id: 32, set: categorization, category: box, instance: 2, shape: box,
     size: [0.08, 0.12, 0.08], mass: 0.15, friction: 0.7,
     texture: {pattern: checks, base: "#2040a0", secondary: "#f0f0f0", scale: 6, seed: 32}}
  - {name: box_3, id: 33, set: categorization, category: box, instance: 3, shape: box,
     size: [0.10, 0.10, 0.14], mass: 0.20, friction: 0.7,
     texture: {pattern: label, base: "#40a040", secondary: "#f8f8f8", accent: "#106010", text: "TEA", seed: 33}}
  - {name: box_4, id: 34, set: categorization, category: box, instance: 4, shape: box,
     size: [0.05, 0.18, 0.12], mass: 0.18, friction: 0.7,
     texture: {pattern: stripes, base: "#f08030", secondary: "#803010", scale: 8, angle: 45, seed: 34}}
  # --- can: cylinder with rims
  - {name: can_1, id: 41, set: categorization, category: can, instance: 1, shape: can,
     size: [0.066, 0.066, 0.122], mass: 0.35, friction: 0.6,
     texture: {pattern: label, base: "#d01818", secondary: "#f8f8f8", accent: "#d01818", text: "COLA", seed: 41}}
  - {name: can_2, id: 42, set: categorization, category: can, instance: 2, shape: can,
     size: [0.066, 0.066, 0.115], mass: 0.33, friction: 0.6,
     texture: {pattern: stripes, base: "#c0c0c8", secondary: "#2050c0", scale: 3, angle: 90, seed: 42}}
  - {name: can_3, id: 43, set: categorization, category: can, instance: 3, shape: can,
     size: [0.075, 0.075, 0.10], mass: 0.40, friction: 0.6,
     texture: {pattern: label, base: "#f0e8d0", secondary: "#308030", accent: "#f0e000", text: "BEANS", seed: 43}}
  - {name: can_4, id: 44, set: categorization, category: can, instance: 4, shape: can,
     size: [0.055, 0.055, 0.14], mass: 0.30, friction: 0.6,
     texture: {pattern: dots, base: "#101010", secondary: "#30d040", accent: "#f0f0f0", scale: 8, seed: 44}}
  # --- ball: sphere
  - {name: ball_1, id: 51, set: categorization, category: ball, instance: 1, shape: ball,
     size: [0.07, 0.07, 0.07], mass: 0.058, friction: 1.0,
     texture: {pattern: noise, base: "#c8e030", secondary: "#e8f880", scale: 16, seed: 51}}
  - {name: ball_2, id: 52, set: categorization, category: ball, instance: 2, shape: ball,
     size: [0.10, 0.10, 0.10], mass: 0.15, friction: 1.0,
     texture: {pattern: checks, base: "#f8f8f8", secondary: "#181818", scale: 6, seed: 52}}
  - {name: ball_3, id: 53, set: categorization, category: ball, instance: 3, shape: ball,
     size: [0.08, 0.08, 0.08], mass: 0.10, friction: 1.0,
     texture: {pattern: stripes, base: "#e02020", secondary: "#f8f8f8", scale: 4, seed: 53}}
  - {name: ball_4, id: 54, set: categorization, category: ball, instance: 4, shape: ball,
     size: [0.12, 0.12, 0.12], mass: 0.20, friction: 1.0,
     texture: {pattern: dots, base: "#3060e0", secondary: "#f0f020", accent: "#f02020", scale: 8, seed: 54}}
  # --- toy_car: extruded body with windows, four wheels
  - {name: toy_car_1, id: 61, set: categorization, category: toy_car, instance: 1, shape: toy_car,
     size: [0.14, 0.07, 0.06], mass: 0.12, friction: 0.8,
     texture: {pattern: label, base: "#d02020", secondary: "#f8f8f8", accent: "#101010", text: "07", seed: 61}}
  - {name: toy_car_2, id: 62, set: categorization, category: toy_car, instance: 2, shape: toy_car,
     size: [0.12, 0.06, 0.05], mass: 0.10, friction: 0.8,
     texture: {pattern: stripes, base: "#2050d0", secondary: "#f0f0f0", scale: 3, seed: 62}}
  - {name: toy_car_3, id: 63, set: categorization, category: toy_car, instance: 3, shape: toy_car,
     size: [0.16, 0.075, 0.065], mass: 0.15, friction: 0.8,
     texture: {pattern: checks, base: "#f0c000", secondary: "#202020", scale: 8, seed: 63}}
  - {name: toy_car_4, id: 64, set: categorization, category: toy_car, instance: 4, shape: toy_car,
     size: [0.10, 0.05, 0.045], mass: 0.08, friction: 0.8,
     texture: {pattern: gradient, base: "#20a040", secondary: "#a0f0a0", seed: 64}}
  # --- banana: tapered bent tube lying on its side (size: length, curve height, thickness)
  - {name: banana_1, id: 71, set: categorization, category: banana, instance: 1, shape: banana,
     size: [0.19, 0.06, 0.038], mass: 0.15, friction: 0.8,
     texture: {pattern: noise, base: "#f0d830", secondary: "#a08020", scale: 10, seed: 71}}
  - {name: banana_2, id: 72, set: categorization, category: banana, instance: 2, shape: banana,
     size: [0.17, 0.055, 0.035], mass: 0.13, friction: 0.8,
     texture: {pattern: solid, base: "#f0dc40", seed: 72}}
  - {name: banana_3, id: 73, set: categorization, category: banana, instance: 3, shape: banana,
     size: [0.20, 0.07, 0.04], mass: 0.17, friction: 0.8,
     texture: {pattern: gradient, base: "#c8d040", secondary: "#70a030", seed: 73}}
  - {name: banana_4, id: 74, set: categorization, category: banana, instance: 4, shape: banana,
     size: [0.16, 0.05, 0.034], mass: 0.12, friction: 0.8,
     texture: {pattern: dots, base: "#f0d040", secondary: "#603010", accent: "#503010", scale: 12, seed: 74}}
  # --- book: covers and spine around a block of pages, lying flat
  - {name: book_1, id: 81, set: categorization, category: book, instance: 1, shape: book,
     size: [0.21, 0.15, 0.03], mass: 0.40, friction: 0.6, detail: "#f4f0e0",
     texture: {pattern: label, base: "#2040a0", secondary: "#f0f0f0", accent: "#c02020", text: "ATLAS", seed: 81}}
  - {name: book_2, id: 82, set: categorization, category: book, instance: 2, shape: book,
     size: [0.18, 0.12, 0.02], mass: 0.25, friction: 0.6, detail: "#f8f8f0",
     texture: {pattern: label, base: "#c02020", secondary: "#202020", accent: "#f0d020", text: "NOVEL", seed: 82}}
  - {name: book_3, id: 83, set: categorization, category: book, instance: 3, shape: book,
     size: [0.24, 0.17, 0.015], mass: 0.35, friction: 0.6, detail: "#f0ece0",
     texture: {pattern: stripes, base: "#208060", secondary: "#f0f0d0", scale: 5, angle: 90, seed: 83}}
  - {name: book_4, id: 84, set: categorization, category: book, instance: 4, shape: book,
     size: [0.15, 0.11, 0.04], mass: 0.30, friction: 0.6, detail: "#f0e8d0",
     texture: {pattern: noise, base: "#803020", secondary: "#c06030", scale: 12, seed: 84}}
  # --- duck: ellipsoid body, head, beak, eyes, tail
  - {name: duck_1, id: 91, set: categorization, category: duck, instance: 1, shape: duck,
     size: [0.10, 0.075, 0.09], mass: 0.06, friction: 0.9, detail: "#f08020",
     texture: {pattern: solid, base: "#f0d020", seed: 91}}
  - {name: duck_2, id: 92, set: categorization, category: duck, instance: 2, shape: duck,
     size: [0.08, 0.06, 0.075], mass: 0.04, friction: 0.9, detail: "#f08020",
     texture: {pattern: dots, base: "#f0f0f0", secondary: "#3070e0", accent: "#e03030", scale: 6, seed: 92}}
  - {name: duck_3, id: 93, set: categorization, category: duck, instance: 3, shape: duck,
     size: [0.12, 0.09, 0.11], mass: 0.09, friction: 0.9, detail: "#f0a020",
     texture: {pattern: stripes, base: "#f04080", secondary: "#f8a0c0", scale: 6, seed: 93}}
  - {name: duck_4, id: 94, set: categorization, category: duck, instance: 4, shape: duck,
     size: [0.09, 0.065, 0.08], mass: 0.05, friction: 0.9, detail: "#f06020",
     texture: {pattern: gradient, base: "#30a0f0", secondary: "#a0e0f8", seed: 94}}
  # --- hammer: shaft, grip and head (lying flat, head at +x spanning y)
  - {name: hammer_1, id: 101, set: categorization, category: hammer, instance: 1, shape: hammer,
     size: [0.28, 0.10, 0.028], mass: 0.40, friction: 0.8, detail: "#d02020",
     texture: {pattern: noise, base: "#c08850", secondary: "#8a5a30", scale: 20, seed: 101}}
  - {name: hammer_2, id: 102, set: categorization, category: hammer, instance: 2, shape: hammer,
     size: [0.25, 0.09, 0.025], mass: 0.35, friction: 0.8, detail: "#202020",
     texture: {pattern: stripes, base: "#e0b070", secondary: "#b07840", scale: 10, seed: 102}}
  - {name: hammer_3, id: 103, set: categorization, category: hammer, instance: 3, shape: hammer,
     size: [0.30, 0.11, 0.03], mass: 0.45, friction: 0.8, detail: "#202020",
     texture: {pattern: solid, base: "#f0c020", seed: 103}}
  - {name: hammer_4, id: 104, set: categorization, category: hammer, instance: 4, shape: hammer,
     size: [0.22, 0.08, 0.022], mass: 0.30, friction: 0.8, detail: "#3050d0",
     texture: {pattern: checks, base: "#3050d0", secondary: "#f0f0f0", scale: 8, seed: 104}}
  # --- iCubWorld 1.0 ("Hello iCubWorld"): 7 objects, each its own category
  - {name: bananas, id: 201, set: icubworld1, category: bananas, instance: 1, shape: bananas,
     size: [0.20, 0.14, 0.04], mass: 0.35, friction: 0.8, detail: "#604020",
     texture: {pattern: noise, base: "#f0d830", secondary: "#c0a020", scale: 12, seed: 201}}
  - {name: bottle, id: 202, set: icubworld1, category: bottle, instance: 1, shape: bottle,
     size: [0.07, 0.07, 0.23], mass: 0.25, friction: 0.9, detail: "#1060c0",
     texture: {pattern: label, base: "#e0f0ff", secondary: "#1060c0", accent: "#ffffff", text: "WATER", seed: 202}}
  - {name: box, id: 203, set: icubworld1, category: box, instance: 1, shape: box,
     size: [0.07, 0.13, 0.19], mass: 0.20, friction: 0.7,
     texture: {pattern: label, base: "#f08020", secondary: "#ffffff", accent: "#603010", text: "BISCUITS", seed: 203}}
  - {name: octopus, id: 204, set: icubworld1, category: octopus, instance: 1, shape: octopus,
     size: [0.18, 0.18, 0.12], mass: 0.10, friction: 1.0, detail: "#a040c0",
     texture: {pattern: dots, base: "#a040c0", secondary: "#e0a0f0", accent: "#f0f0f0", scale: 8, seed: 204}}
  - {name: pig, id: 205, set: icubworld1, category: pig, instance: 1, shape: pig,
     size: [0.16, 0.09, 0.11], mass: 0.12, friction: 1.0, detail: "#e07890",
     texture: {pattern: solid, base: "#f0a0b0", seed: 205}}
  - {name: sponge, id: 206, set: icubworld1, category: sponge, instance: 1, shape: sponge,
     size: [0.14, 0.09, 0.045], mass: 0.02, friction: 1.2, detail: "#208040",
     texture: {pattern: noise, base: "#f0e040", secondary: "#d0b020", scale: 24, seed: 206}}
  - {name: turtle, id: 207, set: icubworld1, category: turtle, instance: 1, shape: turtle,
     size: [0.16, 0.11, 0.07], mass: 0.12, friction: 1.0, detail: "#80a040",
     texture: {pattern: dots, base: "#407020", secondary: "#a0c040", accent: "#604020", scale: 6, seed: 207}}
