# The object catalogue of icub-twin (read by sim/src/objects/object_catalogue.cpp, see
# sim/include/sim/objects/object_catalogue.hpp and sim/include/sim/objects/object_shapes.hpp).
#
# Every object: name (unique), id (stable segmentation id >= 10; never renumber), set
# ("categorization": 10 shape categories x 4 instances; "icubworld1": the 7 iCubWorld 1.0 objects;
# "icwt": the 20 iCubWorld Transformations categories x 10 instances, generated, see the end),
# category, instance (1-based), shape (geometry builder), size [x, y, z] = bounding box in metres
# (upright, x forward: mug handle, car front, hammer head), mass (kg), friction (sliding), params
# (optional shape parameters), texture {pattern: solid|stripes|checks|dots|gradient|noise|label,
# base, secondary, accent: "#rrggbb", scale, angle (degrees), text, seed}, detail (colour of caps,
# handles, wheels, beaks, pages...).
# Ids: category k of the categorization set uses 10*k + instance (bottle 11..14, mug 21..24, ...),
# the iCubWorld 1.0 objects 201..207, icwt category k (0..19) instance N uses 300 + 10*k + (N-1)
# (book1 300 .. squeezer10 499). Reserved: 0 background, 1 robot, 2 table, 3 room/clutter,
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
  # --- car (toy cars; category names have no "_", which scripts split on): extruded body with windows, four wheels
  - {name: car_1, id: 61, set: categorization, category: car, instance: 1, shape: toy_car,
     size: [0.14, 0.07, 0.06], mass: 0.12, friction: 0.8,
     texture: {pattern: label, base: "#d02020", secondary: "#f8f8f8", accent: "#101010", text: "07", seed: 61}}
  - {name: car_2, id: 62, set: categorization, category: car, instance: 2, shape: toy_car,
     size: [0.12, 0.06, 0.05], mass: 0.10, friction: 0.8,
     texture: {pattern: stripes, base: "#2050d0", secondary: "#f0f0f0", scale: 3, seed: 62}}
  - {name: car_3, id: 63, set: categorization, category: car, instance: 3, shape: toy_car,
     size: [0.16, 0.075, 0.065], mass: 0.15, friction: 0.8,
     texture: {pattern: checks, base: "#f0c000", secondary: "#202020", scale: 8, seed: 63}}
  - {name: car_4, id: 64, set: categorization, category: car, instance: 4, shape: toy_car,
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
  # >>> icwt: BEGIN generated section
  # Written by tools/catalogue/make_icwt_objects.py; do not edit by hand. Re-run it with
  #   /usr/bin/python3 tools/catalogue/make_icwt_objects.py
  # (--check tells whether this section is up to date). iCubWorld Transformations:
  # 20 categories x 10 instances named <category><N>, ids 300 + 10 k + (N - 1), built
  # from the existing shapes as stand-ins for the real products (docs/objects.md).
  # --- part 1, book -> book: covers and spine around a block of pages
  - {name: book1, id: 300, set: icwt, category: book, instance: 1, shape: book,
     size: [0.219, 0.188, 0.022], mass: 0.636, friction: 0.6, detail: "#f0ece0",
     params: {cover: 0.0014},
     texture: {pattern: label, base: "#181818", secondary: "#c8e8f8", accent: "#3070e0", text: "MYTHS", seed: 300}}
  - {name: book2, id: 301, set: icwt, category: book, instance: 2, shape: book,
     size: [0.22, 0.151, 0.016], mass: 0.347, friction: 0.6, detail: "#f0ece0",
     params: {cover: 0.0014},
     texture: {pattern: label, base: "#20a0b0", secondary: "#c0f0e8", accent: "#c82828", text: "OCEANS", seed: 301}}
  - {name: book3, id: 302, set: icwt, category: book, instance: 3, shape: book,
     size: [0.257, 0.161, 0.015], mass: 0.443, friction: 0.6, detail: "#f4f0e0",
     params: {cover: 0.0018},
     texture: {pattern: stripes, base: "#c0d030", secondary: "#e0e8f0", scale: 8, angle: 90, seed: 302}}
  - {name: book4, id: 303, set: icwt, category: book, instance: 4, shape: book,
     size: [0.224, 0.177, 0.014], mass: 0.348, friction: 0.6, detail: "#fafaf4",
     params: {cover: 0.002},
     texture: {pattern: gradient, base: "#8040a0", secondary: "#f4f4f4", seed: 303}}
  - {name: book5, id: 304, set: icwt, category: book, instance: 5, shape: book,
     size: [0.227, 0.137, 0.014], mass: 0.259, friction: 0.6, detail: "#f0e8d0",
     params: {cover: 0.0014},
     texture: {pattern: noise, base: "#c82828", secondary: "#e0e8f0", scale: 6, seed: 304}}
  - {name: book6, id: 305, set: icwt, category: book, instance: 6, shape: book,
     size: [0.234, 0.132, 0.044], mass: 0.854, friction: 0.6, detail: "#fafaf4",
     params: {cover: 0.0024},
     texture: {pattern: label, base: "#20a040", secondary: "#c0f0e8", accent: "#a06030", text: "RECIPES", seed: 305}}
  - {name: book7, id: 306, set: icwt, category: book, instance: 7, shape: book,
     size: [0.22, 0.131, 0.029], mass: 0.583, friction: 0.6, detail: "#f0ece0",
     params: {cover: 0.0029},
     texture: {pattern: label, base: "#a06030", secondary: "#f4f4f4", accent: "#181818", text: "NOVEL", seed: 306}}
  - {name: book8, id: 307, set: icwt, category: book, instance: 8, shape: book,
     size: [0.204, 0.111, 0.02], mass: 0.28, friction: 0.6, detail: "#f4f0e0",
     params: {cover: 0.0013},
     texture: {pattern: stripes, base: "#2050c0", secondary: "#c8e8f8", scale: 12, angle: 45, seed: 307}}
  - {name: book9, id: 308, set: icwt, category: book, instance: 9, shape: book,
     size: [0.156, 0.188, 0.036], mass: 0.676, friction: 0.6, detail: "#f0e8d0",
     params: {cover: 0.0025},
     texture: {pattern: gradient, base: "#f0c020", secondary: "#e0e8f0", seed: 308}}
  - {name: book10, id: 309, set: icwt, category: book, instance: 10, shape: book,
     size: [0.165, 0.187, 0.024], mass: 0.447, friction: 0.6, detail: "#f0ece0",
     params: {cover: 0.0017},
     texture: {pattern: noise, base: "#e05090", secondary: "#e0e8f0", scale: 10, seed: 309}}
  # --- part 1, cellphone -> box: a flat slab
  - {name: cellphone1, id: 310, set: icwt, category: cellphone, instance: 1, shape: box,
     size: [0.132, 0.073, 0.011], mass: 0.112, friction: 0.5,
     texture: {pattern: gradient, base: "#d8b070", secondary: "#101010", seed: 310}}
  - {name: cellphone2, id: 311, set: icwt, category: cellphone, instance: 2, shape: box,
     size: [0.135, 0.068, 0.012], mass: 0.199, friction: 0.5,
     texture: {pattern: label, base: "#302018", secondary: "#303848", accent: "#f0c020", text: "KITE", seed: 311}}
  - {name: cellphone3, id: 312, set: icwt, category: cellphone, instance: 3, shape: box,
     size: [0.142, 0.073, 0.013], mass: 0.119, friction: 0.5,
     texture: {pattern: solid, base: "#3a1a1a", seed: 312}}
  - {name: cellphone4, id: 313, set: icwt, category: cellphone, instance: 4, shape: box,
     size: [0.156, 0.072, 0.011], mass: 0.134, friction: 0.5,
     texture: {pattern: label, base: "#e8e8ec", secondary: "#606060", accent: "#f0c020", text: "NOVA", seed: 313}}
  - {name: cellphone5, id: 314, set: icwt, category: cellphone, instance: 5, shape: box,
     size: [0.156, 0.07, 0.012], mass: 0.166, friction: 0.5,
     texture: {pattern: noise, base: "#101820", secondary: "#202020", scale: 6, seed: 314}}
  - {name: cellphone6, id: 315, set: icwt, category: cellphone, instance: 6, shape: box,
     size: [0.15, 0.065, 0.012], mass: 0.143, friction: 0.5,
     texture: {pattern: gradient, base: "#181818", secondary: "#606060", seed: 315}}
  - {name: cellphone7, id: 316, set: icwt, category: cellphone, instance: 7, shape: box,
     size: [0.137, 0.062, 0.012], mass: 0.184, friction: 0.5,
     texture: {pattern: label, base: "#203020", secondary: "#606060", accent: "#f0f0f0", text: "VOLT", seed: 316}}
  - {name: cellphone8, id: 317, set: icwt, category: cellphone, instance: 8, shape: box,
     size: [0.154, 0.079, 0.01], mass: 0.185, friction: 0.5,
     texture: {pattern: solid, base: "#c8c8cc", seed: 317}}
  - {name: cellphone9, id: 318, set: icwt, category: cellphone, instance: 9, shape: box,
     size: [0.137, 0.077, 0.011], mass: 0.191, friction: 0.5,
     texture: {pattern: label, base: "#202830", secondary: "#405070", accent: "#f0c020", text: "PIXO", seed: 318}}
  - {name: cellphone10, id: 319, set: icwt, category: cellphone, instance: 10, shape: box,
     size: [0.135, 0.066, 0.012], mass: 0.114, friction: 0.5,
     texture: {pattern: noise, base: "#1c2c4c", secondary: "#606060", scale: 5, seed: 319}}
  # --- part 1, mouse -> ball: a flattened ellipsoid
  - {name: mouse1, id: 320, set: icwt, category: mouse, instance: 1, shape: ball,
     size: [0.119, 0.061, 0.035], mass: 0.068, friction: 0.7,
     texture: {pattern: solid, base: "#2050c0", seed: 320}}
  - {name: mouse2, id: 321, set: icwt, category: mouse, instance: 2, shape: ball,
     size: [0.109, 0.063, 0.038], mass: 0.111, friction: 0.7,
     texture: {pattern: gradient, base: "#e8e8ec", secondary: "#a0a0a8", seed: 321}}
  - {name: mouse3, id: 322, set: icwt, category: mouse, instance: 3, shape: ball,
     size: [0.12, 0.061, 0.032], mass: 0.127, friction: 0.7,
     texture: {pattern: noise, base: "#f0f0f0", secondary: "#606878", scale: 3, seed: 322}}
  - {name: mouse4, id: 323, set: icwt, category: mouse, instance: 4, shape: ball,
     size: [0.123, 0.066, 0.039], mass: 0.108, friction: 0.7,
     texture: {pattern: stripes, base: "#c8c8cc", secondary: "#606878", scale: 16, angle: 0, seed: 323}}
  - {name: mouse5, id: 324, set: icwt, category: mouse, instance: 5, shape: ball,
     size: [0.114, 0.056, 0.039], mass: 0.121, friction: 0.7,
     texture: {pattern: solid, base: "#f07020", seed: 324}}
  - {name: mouse6, id: 325, set: icwt, category: mouse, instance: 6, shape: ball,
     size: [0.112, 0.064, 0.038], mass: 0.123, friction: 0.7,
     texture: {pattern: solid, base: "#181818", seed: 325}}
  - {name: mouse7, id: 326, set: icwt, category: mouse, instance: 7, shape: ball,
     size: [0.099, 0.055, 0.032], mass: 0.101, friction: 0.7,
     texture: {pattern: gradient, base: "#8040a0", secondary: "#f0f0f0", seed: 326}}
  - {name: mouse8, id: 327, set: icwt, category: mouse, instance: 8, shape: ball,
     size: [0.097, 0.06, 0.039], mass: 0.115, friction: 0.7,
     texture: {pattern: noise, base: "#20a040", secondary: "#f0f0f0", scale: 10, seed: 327}}
  - {name: mouse9, id: 328, set: icwt, category: mouse, instance: 9, shape: ball,
     size: [0.115, 0.069, 0.039], mass: 0.12, friction: 0.7,
     texture: {pattern: stripes, base: "#c82828", secondary: "#f0f0f0", scale: 8, angle: 0, seed: 328}}
  - {name: mouse10, id: 329, set: icwt, category: mouse, instance: 10, shape: ball,
     size: [0.103, 0.055, 0.041], mass: 0.099, friction: 0.7,
     texture: {pattern: solid, base: "#202830", seed: 329}}
  # --- part 1, pencilcase -> box: an elongated carton
  - {name: pencilcase1, id: 330, set: icwt, category: pencilcase, instance: 1, shape: box,
     size: [0.223, 0.099, 0.06], mass: 0.087, friction: 0.9,
     texture: {pattern: checks, base: "#3070e0", secondary: "#d0f0c0", scale: 5, seed: 330}}
  - {name: pencilcase2, id: 331, set: icwt, category: pencilcase, instance: 2, shape: box,
     size: [0.196, 0.096, 0.057], mass: 0.244, friction: 0.9,
     texture: {pattern: dots, base: "#8040a0", secondary: "#f4f4f4", accent: "#8040a0", scale: 5, seed: 331}}
  - {name: pencilcase3, id: 332, set: icwt, category: pencilcase, instance: 3, shape: box,
     size: [0.213, 0.078, 0.039], mass: 0.21, friction: 0.9,
     texture: {pattern: label, base: "#f0f0f0", secondary: "#c0f0e8", accent: "#d04060", text: "COLOR", seed: 332}}
  - {name: pencilcase4, id: 333, set: icwt, category: pencilcase, instance: 4, shape: box,
     size: [0.192, 0.064, 0.068], mass: 0.104, friction: 0.9,
     texture: {pattern: stripes, base: "#d04060", secondary: "#f0e0a0", scale: 5, angle: 45, seed: 333}}
  - {name: pencilcase5, id: 334, set: icwt, category: pencilcase, instance: 5, shape: box,
     size: [0.192, 0.084, 0.046], mass: 0.176, friction: 0.9,
     texture: {pattern: noise, base: "#181818", secondary: "#f8e0c0", scale: 12, seed: 334}}
  - {name: pencilcase6, id: 335, set: icwt, category: pencilcase, instance: 6, shape: box,
     size: [0.22, 0.077, 0.037], mass: 0.225, friction: 0.9,
     texture: {pattern: checks, base: "#f07020", secondary: "#f0f0b0", scale: 3, seed: 335}}
  - {name: pencilcase7, id: 336, set: icwt, category: pencilcase, instance: 7, shape: box,
     size: [0.206, 0.066, 0.045], mass: 0.166, friction: 0.9,
     texture: {pattern: dots, base: "#e05090", secondary: "#e0e8f0", accent: "#181818", scale: 5, seed: 336}}
  - {name: pencilcase8, id: 337, set: icwt, category: pencilcase, instance: 8, shape: box,
     size: [0.235, 0.077, 0.056], mass: 0.115, friction: 0.9,
     texture: {pattern: label, base: "#c0d030", secondary: "#d0f0c0", accent: "#8040a0", text: "DOODLE", seed: 337}}
  - {name: pencilcase9, id: 338, set: icwt, category: pencilcase, instance: 9, shape: box,
     size: [0.235, 0.08, 0.047], mass: 0.059, friction: 0.9,
     texture: {pattern: stripes, base: "#f0c020", secondary: "#f4f4f4", scale: 8, angle: 90, seed: 338}}
  - {name: pencilcase10, id: 339, set: icwt, category: pencilcase, instance: 10, shape: box,
     size: [0.195, 0.085, 0.049], mass: 0.166, friction: 0.9,
     texture: {pattern: noise, base: "#c82828", secondary: "#f0f0b0", scale: 3, seed: 339}}
  # --- part 1, ringbinder -> book: thick covers around the sheets
  - {name: ringbinder1, id: 340, set: icwt, category: ringbinder, instance: 1, shape: book,
     size: [0.302, 0.273, 0.078], mass: 0.798, friction: 0.6, detail: "#f8f4e8",
     params: {cover: 0.0034},
     texture: {pattern: solid, base: "#f0f0f0", seed: 340}}
  - {name: ringbinder2, id: 341, set: icwt, category: ringbinder, instance: 2, shape: book,
     size: [0.305, 0.282, 0.05], mass: 0.502, friction: 0.6, detail: "#f4f4f4",
     params: {cover: 0.0034},
     texture: {pattern: label, base: "#20a040", secondary: "#e8d0f0", accent: "#20a040", text: "INVOICES", seed: 341}}
  - {name: ringbinder3, id: 342, set: icwt, category: ringbinder, instance: 3, shape: book,
     size: [0.315, 0.264, 0.051], mass: 0.558, friction: 0.6, detail: "#f4f4f4",
     params: {cover: 0.0033},
     texture: {pattern: gradient, base: "#f07020", secondary: "#c8e8f8", seed: 342}}
  - {name: ringbinder4, id: 343, set: icwt, category: ringbinder, instance: 4, shape: book,
     size: [0.31, 0.277, 0.058], mass: 0.569, friction: 0.6, detail: "#fafaf4",
     params: {cover: 0.0033},
     texture: {pattern: label, base: "#d04060", secondary: "#f0f0b0", accent: "#20a040", text: "FILES", seed: 343}}
  - {name: ringbinder5, id: 344, set: icwt, category: ringbinder, instance: 5, shape: book,
     size: [0.294, 0.267, 0.054], mass: 0.479, friction: 0.6, detail: "#f4f4f4",
     params: {cover: 0.0032},
     texture: {pattern: stripes, base: "#e05090", secondary: "#f8e0c0", scale: 12, angle: 90, seed: 344}}
  - {name: ringbinder6, id: 345, set: icwt, category: ringbinder, instance: 6, shape: book,
     size: [0.307, 0.277, 0.045], mass: 0.427, friction: 0.6, detail: "#fafaf4",
     params: {cover: 0.0038},
     texture: {pattern: solid, base: "#3070e0", seed: 345}}
  - {name: ringbinder7, id: 346, set: icwt, category: ringbinder, instance: 7, shape: book,
     size: [0.298, 0.256, 0.055], mass: 0.46, friction: 0.6, detail: "#fafaf4",
     params: {cover: 0.0036},
     texture: {pattern: label, base: "#8040a0", secondary: "#c0f0e8", accent: "#181818", text: "NOTES", seed: 346}}
  - {name: ringbinder8, id: 347, set: icwt, category: ringbinder, instance: 8, shape: book,
     size: [0.314, 0.271, 0.045], mass: 0.486, friction: 0.6, detail: "#f4f4f4",
     params: {cover: 0.0037},
     texture: {pattern: gradient, base: "#f0c020", secondary: "#e8d0f0", seed: 347}}
  - {name: ringbinder9, id: 348, set: icwt, category: ringbinder, instance: 9, shape: book,
     size: [0.293, 0.281, 0.056], mass: 0.598, friction: 0.6, detail: "#fafaf4",
     params: {cover: 0.0033},
     texture: {pattern: label, base: "#c82828", secondary: "#c0f0e8", accent: "#8040a0", text: "DRAFTS", seed: 348}}
  - {name: ringbinder10, id: 349, set: icwt, category: ringbinder, instance: 10, shape: book,
     size: [0.305, 0.259, 0.079], mass: 0.811, friction: 0.6, detail: "#fafaf4",
     params: {cover: 0.0039},
     texture: {pattern: stripes, base: "#20a0b0", secondary: "#f8c8d0", scale: 3, angle: 0, seed: 349}}
  # --- part 2, hairbrush -> hammer: the head is the bristle block, the grip the handle
  - {name: hairbrush1, id: 350, set: icwt, category: hairbrush, instance: 1, shape: hammer,
     size: [0.222, 0.053, 0.026], mass: 0.083, friction: 0.8, detail: "#181818",
     params: {handle_radius: 0.7},
     texture: {pattern: solid, base: "#e0d8c8", seed: 350}}
  - {name: hairbrush2, id: 351, set: icwt, category: hairbrush, instance: 2, shape: hammer,
     size: [0.247, 0.049, 0.026], mass: 0.091, friction: 0.8, detail: "#20a0b0",
     params: {handle_radius: 0.67},
     texture: {pattern: gradient, base: "#a06030", secondary: "#f0e0a0", seed: 351}}
  - {name: hairbrush3, id: 352, set: icwt, category: hairbrush, instance: 3, shape: hammer,
     size: [0.222, 0.055, 0.036], mass: 0.062, friction: 0.8, detail: "#181818",
     params: {handle_radius: 0.66},
     texture: {pattern: stripes, base: "#8040a0", secondary: "#e0e8f0", scale: 10, angle: 0, seed: 352}}
  - {name: hairbrush4, id: 353, set: icwt, category: hairbrush, instance: 4, shape: hammer,
     size: [0.211, 0.068, 0.034], mass: 0.06, friction: 0.8, detail: "#3070e0",
     params: {handle_radius: 0.6},
     texture: {pattern: noise, base: "#181818", secondary: "#f8e0c0", scale: 3, seed: 353}}
  - {name: hairbrush5, id: 354, set: icwt, category: hairbrush, instance: 5, shape: hammer,
     size: [0.207, 0.073, 0.028], mass: 0.122, friction: 0.8, detail: "#f07020",
     params: {handle_radius: 0.46},
     texture: {pattern: solid, base: "#2050c0", seed: 354}}
  - {name: hairbrush6, id: 355, set: icwt, category: hairbrush, instance: 6, shape: hammer,
     size: [0.243, 0.062, 0.036], mass: 0.121, friction: 0.8, detail: "#f07020",
     params: {handle_radius: 0.47},
     texture: {pattern: solid, base: "#d04060", seed: 355}}
  - {name: hairbrush7, id: 356, set: icwt, category: hairbrush, instance: 7, shape: hammer,
     size: [0.196, 0.077, 0.033], mass: 0.098, friction: 0.8, detail: "#3070e0",
     params: {handle_radius: 0.65},
     texture: {pattern: gradient, base: "#20a040", secondary: "#f8e0c0", seed: 356}}
  - {name: hairbrush8, id: 357, set: icwt, category: hairbrush, instance: 8, shape: hammer,
     size: [0.204, 0.045, 0.035], mass: 0.136, friction: 0.8, detail: "#c0d030",
     params: {handle_radius: 0.69},
     texture: {pattern: stripes, base: "#f07020", secondary: "#f0e0a0", scale: 3, angle: 90, seed: 357}}
  - {name: hairbrush9, id: 358, set: icwt, category: hairbrush, instance: 9, shape: hammer,
     size: [0.182, 0.05, 0.026], mass: 0.057, friction: 0.8, detail: "#c82828",
     params: {handle_radius: 0.5},
     texture: {pattern: noise, base: "#c0d030", secondary: "#e0e8f0", scale: 8, seed: 358}}
  - {name: hairbrush10, id: 359, set: icwt, category: hairbrush, instance: 10, shape: hammer,
     size: [0.224, 0.055, 0.028], mass: 0.108, friction: 0.8, detail: "#101820",
     params: {handle_radius: 0.63},
     texture: {pattern: solid, base: "#f0c020", seed: 359}}
  # --- part 2, hairclip -> banana: a small bent claw
  - {name: hairclip1, id: 360, set: icwt, category: hairclip, instance: 1, shape: banana,
     size: [0.117, 0.034, 0.018], mass: 0.018, friction: 0.8,
     texture: {pattern: solid, base: "#e05090", seed: 360}}
  - {name: hairclip2, id: 361, set: icwt, category: hairclip, instance: 2, shape: banana,
     size: [0.105, 0.034, 0.024], mass: 0.033, friction: 0.8,
     texture: {pattern: noise, base: "#8040a0", secondary: "#c0f0e8", scale: 10, seed: 361}}
  - {name: hairclip3, id: 362, set: icwt, category: hairclip, instance: 3, shape: banana,
     size: [0.11, 0.037, 0.019], mass: 0.021, friction: 0.8,
     texture: {pattern: dots, base: "#a06030", secondary: "#f8e0c0", accent: "#20a0b0", scale: 4, seed: 362}}
  - {name: hairclip4, id: 363, set: icwt, category: hairclip, instance: 4, shape: banana,
     size: [0.116, 0.034, 0.021], mass: 0.029, friction: 0.8,
     texture: {pattern: gradient, base: "#f0f0f0", secondary: "#f8e0c0", seed: 363}}
  - {name: hairclip5, id: 364, set: icwt, category: hairclip, instance: 5, shape: banana,
     size: [0.11, 0.036, 0.022], mass: 0.014, friction: 0.8,
     texture: {pattern: solid, base: "#2050c0", seed: 364}}
  - {name: hairclip6, id: 365, set: icwt, category: hairclip, instance: 6, shape: banana,
     size: [0.126, 0.038, 0.023], mass: 0.022, friction: 0.8,
     texture: {pattern: solid, base: "#c82828", seed: 365}}
  - {name: hairclip7, id: 366, set: icwt, category: hairclip, instance: 7, shape: banana,
     size: [0.121, 0.037, 0.024], mass: 0.032, friction: 0.8,
     texture: {pattern: noise, base: "#f0c020", secondary: "#c0f0e8", scale: 12, seed: 366}}
  - {name: hairclip8, id: 367, set: icwt, category: hairclip, instance: 8, shape: banana,
     size: [0.11, 0.036, 0.021], mass: 0.032, friction: 0.8,
     texture: {pattern: dots, base: "#181818", secondary: "#1c2c4c", accent: "#c0d030", scale: 6, seed: 367}}
  - {name: hairclip9, id: 368, set: icwt, category: hairclip, instance: 9, shape: banana,
     size: [0.124, 0.033, 0.02], mass: 0.01, friction: 0.8,
     texture: {pattern: gradient, base: "#d8b070", secondary: "#f4f4f4", seed: 368}}
  - {name: hairclip10, id: 369, set: icwt, category: hairclip, instance: 10, shape: banana,
     size: [0.123, 0.036, 0.021], mass: 0.024, friction: 0.8,
     texture: {pattern: solid, base: "#20a0b0", seed: 369}}
  # --- part 2, perfume -> bottle: flat, with a big cap
  - {name: perfume1, id: 370, set: icwt, category: perfume, instance: 1, shape: bottle,
     size: [0.044, 0.073, 0.119], mass: 0.127, friction: 0.5, detail: "#e8e8ec",
     params: {neck_radius: 0.24, shoulder: 0.76, neck: 0.81, cap_height: 0.2},
     texture: {pattern: gradient, base: "#f0b0b0", secondary: "#c0a080", seed: 370}}
  - {name: perfume2, id: 371, set: icwt, category: perfume, instance: 2, shape: bottle,
     size: [0.045, 0.071, 0.13], mass: 0.2, friction: 0.5, detail: "#b0b8c0",
     params: {neck_radius: 0.24, shoulder: 0.78, neck: 0.85, cap_height: 0.2},
     texture: {pattern: label, base: "#d0e4ec", secondary: "#c0a080", accent: "#181818", text: "AMBRE", seed: 371}}
  - {name: perfume3, id: 372, set: icwt, category: perfume, instance: 3, shape: bottle,
     size: [0.04, 0.054, 0.096], mass: 0.177, friction: 0.5, detail: "#b0b8c0",
     params: {neck_radius: 0.25, shoulder: 0.69, neck: 0.84, cap_height: 0.18},
     texture: {pattern: gradient, base: "#f8e0a0", secondary: "#e0a0c0", seed: 372}}
  - {name: perfume4, id: 373, set: icwt, category: perfume, instance: 4, shape: bottle,
     size: [0.04, 0.054, 0.124], mass: 0.101, friction: 0.5, detail: "#b0b8c0",
     params: {neck_radius: 0.23, shoulder: 0.71, neck: 0.8, cap_height: 0.19},
     texture: {pattern: solid, base: "#e4ecdf", seed: 373}}
  - {name: perfume5, id: 374, set: icwt, category: perfume, instance: 5, shape: bottle,
     size: [0.049, 0.056, 0.138], mass: 0.175, friction: 0.5, detail: "#2c2c2c",
     params: {neck_radius: 0.24, shoulder: 0.72, neck: 0.8, cap_height: 0.23},
     texture: {pattern: label, base: "#f0c8d8", secondary: "#a0c0e0", accent: "#181818", text: "EAU", seed: 374}}
  - {name: perfume6, id: 375, set: icwt, category: perfume, instance: 6, shape: bottle,
     size: [0.041, 0.061, 0.096], mass: 0.172, friction: 0.5, detail: "#b0b8c0",
     params: {neck_radius: 0.21, shoulder: 0.69, neck: 0.83, cap_height: 0.16},
     texture: {pattern: gradient, base: "#f0d0b0", secondary: "#d8b070", seed: 375}}
  - {name: perfume7, id: 376, set: icwt, category: perfume, instance: 7, shape: bottle,
     size: [0.047, 0.059, 0.117], mass: 0.139, friction: 0.5, detail: "#c8c8cc",
     params: {neck_radius: 0.23, shoulder: 0.71, neck: 0.8, cap_height: 0.19},
     texture: {pattern: label, base: "#dfe9ee", secondary: "#c0a080", accent: "#181818", text: "SOLEIL", seed: 376}}
  - {name: perfume8, id: 377, set: icwt, category: perfume, instance: 8, shape: bottle,
     size: [0.047, 0.053, 0.114], mass: 0.101, friction: 0.5, detail: "#e0d8c8",
     params: {neck_radius: 0.26, shoulder: 0.7, neck: 0.85, cap_height: 0.23},
     texture: {pattern: gradient, base: "#e0c0f0", secondary: "#d8b070", seed: 377}}
  - {name: perfume9, id: 378, set: icwt, category: perfume, instance: 9, shape: bottle,
     size: [0.043, 0.074, 0.111], mass: 0.255, friction: 0.5, detail: "#181818",
     params: {neck_radius: 0.3, shoulder: 0.77, neck: 0.83, cap_height: 0.24},
     texture: {pattern: solid, base: "#e8f0f0", seed: 378}}
  - {name: perfume10, id: 379, set: icwt, category: perfume, instance: 10, shape: bottle,
     size: [0.049, 0.07, 0.117], mass: 0.192, friction: 0.5, detail: "#e8e8ec",
     params: {neck_radius: 0.24, shoulder: 0.7, neck: 0.84, cap_height: 0.2},
     texture: {pattern: label, base: "#c0e0f0", secondary: "#d8b070", accent: "#181818", text: "VELOURS", seed: 379}}
  # --- part 2, sunglasses -> box: a thin slab the size of folded glasses (a stand-in)
  - {name: sunglasses1, id: 380, set: icwt, category: sunglasses, instance: 1, shape: box,
     size: [0.057, 0.15, 0.044], mass: 0.029, friction: 0.7,
     texture: {pattern: gradient, base: "#2c2c2c", secondary: "#404040", seed: 380}}
  - {name: sunglasses2, id: 381, set: icwt, category: sunglasses, instance: 2, shape: box,
     size: [0.049, 0.136, 0.046], mass: 0.026, friction: 0.7,
     texture: {pattern: solid, base: "#3a1a1a", seed: 381}}
  - {name: sunglasses3, id: 382, set: icwt, category: sunglasses, instance: 3, shape: box,
     size: [0.054, 0.138, 0.044], mass: 0.032, friction: 0.7,
     texture: {pattern: noise, base: "#a06030", secondary: "#404040", scale: 3, seed: 382}}
  - {name: sunglasses4, id: 383, set: icwt, category: sunglasses, instance: 4, shape: box,
     size: [0.049, 0.144, 0.046], mass: 0.043, friction: 0.7,
     texture: {pattern: gradient, base: "#302018", secondary: "#505020", seed: 383}}
  - {name: sunglasses5, id: 384, set: icwt, category: sunglasses, instance: 5, shape: box,
     size: [0.048, 0.141, 0.038], mass: 0.045, friction: 0.7,
     texture: {pattern: solid, base: "#202830", seed: 384}}
  - {name: sunglasses6, id: 385, set: icwt, category: sunglasses, instance: 6, shape: box,
     size: [0.053, 0.135, 0.035], mass: 0.041, friction: 0.7,
     texture: {pattern: gradient, base: "#101820", secondary: "#505020", seed: 385}}
  - {name: sunglasses7, id: 386, set: icwt, category: sunglasses, instance: 7, shape: box,
     size: [0.058, 0.139, 0.049], mass: 0.031, friction: 0.7,
     texture: {pattern: solid, base: "#181818", seed: 386}}
  - {name: sunglasses8, id: 387, set: icwt, category: sunglasses, instance: 8, shape: box,
     size: [0.054, 0.132, 0.043], mass: 0.031, friction: 0.7,
     texture: {pattern: noise, base: "#203020", secondary: "#505020", scale: 10, seed: 387}}
  - {name: sunglasses9, id: 388, set: icwt, category: sunglasses, instance: 9, shape: box,
     size: [0.045, 0.149, 0.045], mass: 0.031, friction: 0.7,
     texture: {pattern: gradient, base: "#1c2c4c", secondary: "#404040", seed: 388}}
  - {name: sunglasses10, id: 389, set: icwt, category: sunglasses, instance: 10, shape: box,
     size: [0.051, 0.135, 0.044], mass: 0.032, friction: 0.7,
     texture: {pattern: solid, base: "#c82828", seed: 389}}
  # --- part 2, wallet -> box: a flat slab
  - {name: wallet1, id: 390, set: icwt, category: wallet, instance: 1, shape: box,
     size: [0.115, 0.095, 0.021], mass: 0.068, friction: 0.8,
     texture: {pattern: noise, base: "#303848", secondary: "#201810", scale: 6, seed: 390}}
  - {name: wallet2, id: 391, set: icwt, category: wallet, instance: 2, shape: box,
     size: [0.092, 0.094, 0.02], mass: 0.068, friction: 0.8,
     texture: {pattern: solid, base: "#602040", seed: 391}}
  - {name: wallet3, id: 392, set: icwt, category: wallet, instance: 3, shape: box,
     size: [0.115, 0.077, 0.013], mass: 0.152, friction: 0.8,
     texture: {pattern: stripes, base: "#c09060", secondary: "#e0c090", scale: 5, angle: 90, seed: 392}}
  - {name: wallet4, id: 393, set: icwt, category: wallet, instance: 4, shape: box,
     size: [0.11, 0.09, 0.014], mass: 0.121, friction: 0.8,
     texture: {pattern: noise, base: "#284030", secondary: "#804020", scale: 4, seed: 393}}
  - {name: wallet5, id: 394, set: icwt, category: wallet, instance: 5, shape: box,
     size: [0.11, 0.076, 0.022], mass: 0.055, friction: 0.8,
     texture: {pattern: label, base: "#7a4a28", secondary: "#c09060", accent: "#181818", text: "MILO", seed: 394}}
  - {name: wallet6, id: 395, set: icwt, category: wallet, instance: 6, shape: box,
     size: [0.105, 0.088, 0.022], mass: 0.08, friction: 0.8,
     texture: {pattern: noise, base: "#3a2a20", secondary: "#e0c090", scale: 6, seed: 395}}
  - {name: wallet7, id: 396, set: icwt, category: wallet, instance: 7, shape: box,
     size: [0.119, 0.081, 0.013], mass: 0.106, friction: 0.8,
     texture: {pattern: solid, base: "#5a3018", seed: 396}}
  - {name: wallet8, id: 397, set: icwt, category: wallet, instance: 8, shape: box,
     size: [0.097, 0.077, 0.023], mass: 0.147, friction: 0.8,
     texture: {pattern: stripes, base: "#a07050", secondary: "#e0c090", scale: 16, angle: 0, seed: 397}}
  - {name: wallet9, id: 398, set: icwt, category: wallet, instance: 9, shape: box,
     size: [0.115, 0.086, 0.014], mass: 0.096, friction: 0.8,
     texture: {pattern: noise, base: "#201818", secondary: "#c09060", scale: 6, seed: 398}}
  - {name: wallet10, id: 399, set: icwt, category: wallet, instance: 10, shape: box,
     size: [0.109, 0.089, 0.012], mass: 0.089, friction: 0.8,
     texture: {pattern: label, base: "#8a2020", secondary: "#804020", accent: "#c0d030", text: "VERA", seed: 399}}
  # --- part 3, flower -> octopus: a centre and eight curled petals (a stand-in)
  - {name: flower1, id: 400, set: icwt, category: flower, instance: 1, shape: octopus,
     size: [0.12, 0.12, 0.09], mass: 0.049, friction: 1,
     texture: {pattern: noise, base: "#f07020", secondary: "#f8d0e0", scale: 3, seed: 400}}
  - {name: flower2, id: 401, set: icwt, category: flower, instance: 2, shape: octopus,
     size: [0.119, 0.119, 0.086], mass: 0.054, friction: 1,
     texture: {pattern: gradient, base: "#e060a0", secondary: "#f8d0e0", seed: 401}}
  - {name: flower3, id: 402, set: icwt, category: flower, instance: 3, shape: octopus,
     size: [0.129, 0.129, 0.074], mass: 0.047, friction: 1,
     texture: {pattern: solid, base: "#8040c0", seed: 402}}
  - {name: flower4, id: 403, set: icwt, category: flower, instance: 4, shape: octopus,
     size: [0.113, 0.113, 0.081], mass: 0.056, friction: 1,
     texture: {pattern: dots, base: "#4060e0", secondary: "#f8d0e0", accent: "#3070e0", scale: 3, seed: 403}}
  - {name: flower5, id: 404, set: icwt, category: flower, instance: 5, shape: octopus,
     size: [0.137, 0.137, 0.07], mass: 0.018, friction: 1,
     texture: {pattern: noise, base: "#e02040", secondary: "#f8f0a0", scale: 5, seed: 404}}
  - {name: flower6, id: 405, set: icwt, category: flower, instance: 6, shape: octopus,
     size: [0.124, 0.124, 0.075], mass: 0.036, friction: 1,
     texture: {pattern: noise, base: "#f0d020", secondary: "#c01830", scale: 3, seed: 405}}
  - {name: flower7, id: 406, set: icwt, category: flower, instance: 7, shape: octopus,
     size: [0.145, 0.145, 0.074], mass: 0.021, friction: 1,
     texture: {pattern: gradient, base: "#c01830", secondary: "#f8d0e0", seed: 406}}
  - {name: flower8, id: 407, set: icwt, category: flower, instance: 8, shape: octopus,
     size: [0.15, 0.15, 0.088], mass: 0.018, friction: 1,
     texture: {pattern: solid, base: "#f8f8f8", seed: 407}}
  - {name: flower9, id: 408, set: icwt, category: flower, instance: 9, shape: octopus,
     size: [0.178, 0.178, 0.097], mass: 0.043, friction: 1,
     texture: {pattern: dots, base: "#f0a0b0", secondary: "#c01830", accent: "#ffffff", scale: 16, seed: 408}}
  - {name: flower10, id: 409, set: icwt, category: flower, instance: 10, shape: octopus,
     size: [0.139, 0.139, 0.078], mass: 0.02, friction: 1,
     texture: {pattern: noise, base: "#f8e070", secondary: "#c01830", scale: 4, seed: 409}}
  # --- part 3, glass -> can: a pale, glass-coloured cylinder
  - {name: glass1, id: 410, set: icwt, category: glass, instance: 1, shape: can,
     size: [0.065, 0.065, 0.109], mass: 0.219, friction: 0.5,
     texture: {pattern: gradient, base: "#d8e8e0", secondary: "#c0d8e4", seed: 410}}
  - {name: glass2, id: 411, set: icwt, category: glass, instance: 2, shape: can,
     size: [0.064, 0.064, 0.126], mass: 0.173, friction: 0.5,
     texture: {pattern: gradient, base: "#d0e4ec", secondary: "#f8fcff", seed: 411}}
  - {name: glass3, id: 412, set: icwt, category: glass, instance: 3, shape: can,
     size: [0.078, 0.078, 0.146], mass: 0.206, friction: 0.5,
     texture: {pattern: stripes, base: "#e8f0f0", secondary: "#e8f4f0", scale: 3, angle: 45, seed: 412}}
  - {name: glass4, id: 413, set: icwt, category: glass, instance: 4, shape: can,
     size: [0.073, 0.073, 0.091], mass: 0.254, friction: 0.5,
     texture: {pattern: solid, base: "#e8e0ec", seed: 413}}
  - {name: glass5, id: 414, set: icwt, category: glass, instance: 5, shape: can,
     size: [0.063, 0.063, 0.091], mass: 0.244, friction: 0.5,
     texture: {pattern: noise, base: "#f0f0e8", secondary: "#e8f4f0", scale: 8, seed: 414}}
  - {name: glass6, id: 415, set: icwt, category: glass, instance: 6, shape: can,
     size: [0.066, 0.066, 0.118], mass: 0.334, friction: 0.5,
     texture: {pattern: gradient, base: "#e4ecdf", secondary: "#b8d0dc", seed: 415}}
  - {name: glass7, id: 416, set: icwt, category: glass, instance: 7, shape: can,
     size: [0.062, 0.062, 0.098], mass: 0.161, friction: 0.5,
     texture: {pattern: gradient, base: "#eef2f6", secondary: "#ffffff", seed: 416}}
  - {name: glass8, id: 417, set: icwt, category: glass, instance: 8, shape: can,
     size: [0.075, 0.075, 0.129], mass: 0.35, friction: 0.5,
     texture: {pattern: stripes, base: "#dfe9ee", secondary: "#f8fcff", scale: 10, angle: 0, seed: 417}}
  - {name: glass9, id: 418, set: icwt, category: glass, instance: 9, shape: can,
     size: [0.062, 0.062, 0.128], mass: 0.339, friction: 0.5,
     texture: {pattern: solid, base: "#d4e0e8", seed: 418}}
  - {name: glass10, id: 419, set: icwt, category: glass, instance: 10, shape: can,
     size: [0.078, 0.078, 0.122], mass: 0.18, friction: 0.5,
     texture: {pattern: noise, base: "#dce8f4", secondary: "#ffffff", scale: 10, seed: 419}}
  # --- part 3, mug -> mug: cup with a cavity and a handle
  - {name: mug1, id: 420, set: icwt, category: mug, instance: 1, shape: mug,
     size: [0.116, 0.088, 0.093], mass: 0.277, friction: 0.8, detail: "#f0c020",
     params: {wall: 0.0044, handle_radius: 0.0065},
     texture: {pattern: solid, base: "#d04060", seed: 420}}
  - {name: mug2, id: 421, set: icwt, category: mug, instance: 2, shape: mug,
     size: [0.11, 0.084, 0.106], mass: 0.346, friction: 0.8, detail: "#a06030",
     params: {wall: 0.006, handle_radius: 0.0063},
     texture: {pattern: label, base: "#2050c0", secondary: "#f8c8d0", accent: "#3070e0", text: "MONDAY", seed: 421}}
  - {name: mug3, id: 422, set: icwt, category: mug, instance: 3, shape: mug,
     size: [0.107, 0.077, 0.102], mass: 0.31, friction: 0.8, detail: "#2050c0",
     params: {wall: 0.005, handle_radius: 0.0052},
     texture: {pattern: dots, base: "#8040a0", secondary: "#e8d0f0", accent: "#20a040", scale: 4, seed: 422}}
  - {name: mug4, id: 423, set: icwt, category: mug, instance: 4, shape: mug,
     size: [0.116, 0.083, 0.098], mass: 0.323, friction: 0.8, detail: "#e05090",
     params: {wall: 0.005, handle_radius: 0.0053},
     texture: {pattern: stripes, base: "#f07020", secondary: "#c8e8f8", scale: 10, angle: 45, seed: 423}}
  - {name: mug5, id: 424, set: icwt, category: mug, instance: 5, shape: mug,
     size: [0.118, 0.088, 0.103], mass: 0.365, friction: 0.8, detail: "#8040a0",
     params: {wall: 0.005, handle_radius: 0.0054},
     texture: {pattern: label, base: "#f0f0f0", secondary: "#e8d0f0", accent: "#20a0b0", text: "CHAI", seed: 424}}
  - {name: mug6, id: 425, set: icwt, category: mug, instance: 6, shape: mug,
     size: [0.115, 0.08, 0.094], mass: 0.304, friction: 0.8, detail: "#20a040",
     params: {wall: 0.005, handle_radius: 0.0069},
     texture: {pattern: solid, base: "#3070e0", seed: 425}}
  - {name: mug7, id: 426, set: icwt, category: mug, instance: 7, shape: mug,
     size: [0.119, 0.086, 0.107], mass: 0.361, friction: 0.8, detail: "#f0f0f0",
     params: {wall: 0.0056, handle_radius: 0.007},
     texture: {pattern: label, base: "#a06030", secondary: "#e0e8f0", accent: "#e05090", text: "ROAST", seed: 426}}
  - {name: mug8, id: 427, set: icwt, category: mug, instance: 8, shape: mug,
     size: [0.121, 0.088, 0.086], mass: 0.416, friction: 0.8, detail: "#20a040",
     params: {wall: 0.0048, handle_radius: 0.0067},
     texture: {pattern: dots, base: "#f0c020", secondary: "#f8e0c0", accent: "#3070e0", scale: 12, seed: 427}}
  - {name: mug9, id: 428, set: icwt, category: mug, instance: 9, shape: mug,
     size: [0.104, 0.077, 0.09], mass: 0.398, friction: 0.8, detail: "#d04060",
     params: {wall: 0.004, handle_radius: 0.0063},
     texture: {pattern: stripes, base: "#20a040", secondary: "#d0f0c0", scale: 6, angle: 0, seed: 428}}
  - {name: mug10, id: 429, set: icwt, category: mug, instance: 10, shape: mug,
     size: [0.117, 0.087, 0.089], mass: 0.353, friction: 0.8, detail: "#f07020",
     params: {wall: 0.004, handle_radius: 0.0065},
     texture: {pattern: label, base: "#20a0b0", secondary: "#f0e0a0", accent: "#a06030", text: "LATTE", seed: 429}}
  # --- part 3, remote -> box: an elongated flat slab
  - {name: remote1, id: 430, set: icwt, category: remote, instance: 1, shape: box,
     size: [0.18, 0.046, 0.024], mass: 0.14, friction: 0.7,
     texture: {pattern: dots, base: "#203020", secondary: "#20a040", accent: "#ffffff", scale: 16, seed: 430}}
  - {name: remote2, id: 431, set: icwt, category: remote, instance: 2, shape: box,
     size: [0.153, 0.047, 0.021], mass: 0.107, friction: 0.7,
     texture: {pattern: gradient, base: "#3a1a1a", secondary: "#c82828", seed: 431}}
  - {name: remote3, id: 432, set: icwt, category: remote, instance: 3, shape: box,
     size: [0.159, 0.045, 0.023], mass: 0.125, friction: 0.7,
     texture: {pattern: dots, base: "#f0f0f0", secondary: "#606060", accent: "#f0c020", scale: 8, seed: 432}}
  - {name: remote4, id: 433, set: icwt, category: remote, instance: 4, shape: box,
     size: [0.15, 0.041, 0.019], mass: 0.113, friction: 0.7,
     texture: {pattern: solid, base: "#302018", seed: 433}}
  - {name: remote5, id: 434, set: icwt, category: remote, instance: 5, shape: box,
     size: [0.159, 0.054, 0.021], mass: 0.143, friction: 0.7,
     texture: {pattern: label, base: "#1c2c4c", secondary: "#c82828", accent: "#ffffff", text: "BOX", seed: 434}}
  - {name: remote6, id: 435, set: icwt, category: remote, instance: 6, shape: box,
     size: [0.207, 0.045, 0.025], mass: 0.144, friction: 0.7,
     texture: {pattern: dots, base: "#2c2c2c", secondary: "#20a040", accent: "#ffffff", scale: 8, seed: 435}}
  - {name: remote7, id: 436, set: icwt, category: remote, instance: 7, shape: box,
     size: [0.162, 0.054, 0.021], mass: 0.158, friction: 0.7,
     texture: {pattern: gradient, base: "#202830", secondary: "#20a040", seed: 436}}
  - {name: remote8, id: 437, set: icwt, category: remote, instance: 8, shape: box,
     size: [0.176, 0.045, 0.021], mass: 0.158, friction: 0.7,
     texture: {pattern: dots, base: "#101820", secondary: "#c0c0c0", accent: "#181818", scale: 16, seed: 437}}
  - {name: remote9, id: 438, set: icwt, category: remote, instance: 9, shape: box,
     size: [0.183, 0.043, 0.021], mass: 0.125, friction: 0.7,
     texture: {pattern: solid, base: "#c8c8cc", seed: 438}}
  - {name: remote10, id: 439, set: icwt, category: remote, instance: 10, shape: box,
     size: [0.211, 0.054, 0.025], mass: 0.137, friction: 0.7,
     texture: {pattern: label, base: "#181818", secondary: "#c82828", accent: "#f0f0f0", text: "TV", seed: 439}}
  # --- part 3, soapdispenser -> bottle: round, with a pump head
  - {name: soapdispenser1, id: 440, set: icwt, category: soapdispenser, instance: 1, shape: bottle,
     size: [0.072, 0.072, 0.196], mass: 0.303, friction: 0.6, detail: "#20a040",
     params: {neck_radius: 0.31, shoulder: 0.81, neck: 0.86, cap_height: 0.12},
     texture: {pattern: label, base: "#dfe9ee", secondary: "#20a040", accent: "#f0f0f0", text: "SOAP", seed: 440}}
  - {name: soapdispenser2, id: 441, set: icwt, category: soapdispenser, instance: 2, shape: bottle,
     size: [0.061, 0.061, 0.184], mass: 0.25, friction: 0.6, detail: "#181818",
     params: {neck_radius: 0.26, shoulder: 0.74, neck: 0.82, cap_height: 0.13},
     texture: {pattern: gradient, base: "#d0f0c0", secondary: "#8040a0", seed: 441}}
  - {name: soapdispenser3, id: 442, set: icwt, category: soapdispenser, instance: 3, shape: bottle,
     size: [0.075, 0.075, 0.159], mass: 0.241, friction: 0.6, detail: "#c8c8cc",
     params: {neck_radius: 0.34, shoulder: 0.8, neck: 0.83, cap_height: 0.15},
     texture: {pattern: label, base: "#e8d0f0", secondary: "#c82828", accent: "#ffffff", text: "HANDS", seed: 442}}
  - {name: soapdispenser4, id: 443, set: icwt, category: soapdispenser, instance: 4, shape: bottle,
     size: [0.071, 0.071, 0.174], mass: 0.317, friction: 0.6, detail: "#20a040",
     params: {neck_radius: 0.33, shoulder: 0.81, neck: 0.85, cap_height: 0.15},
     texture: {pattern: solid, base: "#e8f0f0", seed: 443}}
  - {name: soapdispenser5, id: 444, set: icwt, category: soapdispenser, instance: 5, shape: bottle,
     size: [0.077, 0.077, 0.179], mass: 0.496, friction: 0.6, detail: "#f0f0f0",
     params: {neck_radius: 0.29, shoulder: 0.76, neck: 0.85, cap_height: 0.11},
     texture: {pattern: label, base: "#f8e0c0", secondary: "#f07020", accent: "#f0f0f0", text: "MILD", seed: 444}}
  - {name: soapdispenser6, id: 445, set: icwt, category: soapdispenser, instance: 6, shape: bottle,
     size: [0.074, 0.074, 0.172], mass: 0.317, friction: 0.6, detail: "#f0f0f0",
     params: {neck_radius: 0.34, shoulder: 0.79, neck: 0.88, cap_height: 0.11},
     texture: {pattern: label, base: "#f0e0a0", secondary: "#c82828", accent: "#f0c020", text: "FRESH", seed: 445}}
  - {name: soapdispenser7, id: 446, set: icwt, category: soapdispenser, instance: 7, shape: bottle,
     size: [0.067, 0.067, 0.191], mass: 0.349, friction: 0.6, detail: "#20a040",
     params: {neck_radius: 0.34, shoulder: 0.81, neck: 0.87, cap_height: 0.13},
     texture: {pattern: gradient, base: "#f4f4f4", secondary: "#c82828", seed: 446}}
  - {name: soapdispenser8, id: 447, set: icwt, category: soapdispenser, instance: 8, shape: bottle,
     size: [0.07, 0.07, 0.171], mass: 0.298, friction: 0.6, detail: "#f0f0f0",
     params: {neck_radius: 0.31, shoulder: 0.77, neck: 0.88, cap_height: 0.11},
     texture: {pattern: label, base: "#f8c8d0", secondary: "#e05090", accent: "#f0f0f0", text: "CLEAN", seed: 447}}
  - {name: soapdispenser9, id: 448, set: icwt, category: soapdispenser, instance: 9, shape: bottle,
     size: [0.075, 0.075, 0.155], mass: 0.358, friction: 0.6, detail: "#181818",
     params: {neck_radius: 0.25, shoulder: 0.74, neck: 0.88, cap_height: 0.12},
     texture: {pattern: solid, base: "#c8e8f8", seed: 448}}
  - {name: soapdispenser10, id: 449, set: icwt, category: soapdispenser, instance: 10, shape: bottle,
     size: [0.063, 0.063, 0.168], mass: 0.415, friction: 0.6, detail: "#f0f0f0",
     params: {neck_radius: 0.29, shoulder: 0.81, neck: 0.86, cap_height: 0.14},
     texture: {pattern: label, base: "#e0e8f0", secondary: "#2050c0", accent: "#f0f0f0", text: "ALOE", seed: 449}}
  # --- part 4, bodylotion -> bottle: flat, with a flip cap
  - {name: bodylotion1, id: 450, set: icwt, category: bodylotion, instance: 1, shape: bottle,
     size: [0.052, 0.066, 0.211], mass: 0.429, friction: 0.6, detail: "#181818",
     params: {neck_radius: 0.41, shoulder: 0.79, neck: 0.88, cap_height: 0.07},
     texture: {pattern: label, base: "#d0f0c0", secondary: "#20a040", accent: "#f0f0f0", text: "SOFT", seed: 450}}
  - {name: bodylotion2, id: 451, set: icwt, category: bodylotion, instance: 2, shape: bottle,
     size: [0.051, 0.071, 0.21], mass: 0.429, friction: 0.6, detail: "#2050c0",
     params: {neck_radius: 0.41, shoulder: 0.8, neck: 0.89, cap_height: 0.07},
     texture: {pattern: gradient, base: "#f0e0a0", secondary: "#a06030", seed: 451}}
  - {name: bodylotion3, id: 452, set: icwt, category: bodylotion, instance: 3, shape: bottle,
     size: [0.06, 0.08, 0.211], mass: 0.305, friction: 0.6, detail: "#181818",
     params: {neck_radius: 0.45, shoulder: 0.78, neck: 0.88, cap_height: 0.08},
     texture: {pattern: label, base: "#c8e8f8", secondary: "#20a0b0", accent: "#ffffff", text: "CALM", seed: 452}}
  - {name: bodylotion4, id: 453, set: icwt, category: bodylotion, instance: 4, shape: bottle,
     size: [0.046, 0.076, 0.174], mass: 0.249, friction: 0.6, detail: "#f0f0f0",
     params: {neck_radius: 0.36, shoulder: 0.81, neck: 0.88, cap_height: 0.07},
     texture: {pattern: solid, base: "#e0e8f0", seed: 453}}
  - {name: bodylotion5, id: 454, set: icwt, category: bodylotion, instance: 5, shape: bottle,
     size: [0.053, 0.071, 0.167], mass: 0.358, friction: 0.6, detail: "#181818",
     params: {neck_radius: 0.44, shoulder: 0.83, neck: 0.86, cap_height: 0.06},
     texture: {pattern: label, base: "#e8d0f0", secondary: "#c82828", accent: "#f0f0f0", text: "SHEA", seed: 454}}
  - {name: bodylotion6, id: 455, set: icwt, category: bodylotion, instance: 6, shape: bottle,
     size: [0.052, 0.066, 0.165], mass: 0.277, friction: 0.6, detail: "#2050c0",
     params: {neck_radius: 0.42, shoulder: 0.79, neck: 0.88, cap_height: 0.09},
     texture: {pattern: label, base: "#c0f0e8", secondary: "#a06030", accent: "#ffffff", text: "CREMA", seed: 455}}
  - {name: bodylotion7, id: 456, set: icwt, category: bodylotion, instance: 7, shape: bottle,
     size: [0.047, 0.082, 0.213], mass: 0.253, friction: 0.6, detail: "#181818",
     params: {neck_radius: 0.44, shoulder: 0.8, neck: 0.86, cap_height: 0.08},
     texture: {pattern: gradient, base: "#f8c8d0", secondary: "#8040a0", seed: 456}}
  - {name: bodylotion8, id: 457, set: icwt, category: bodylotion, instance: 8, shape: bottle,
     size: [0.045, 0.078, 0.198], mass: 0.443, friction: 0.6, detail: "#f0c020",
     params: {neck_radius: 0.42, shoulder: 0.83, neck: 0.9, cap_height: 0.08},
     texture: {pattern: label, base: "#f0f0b0", secondary: "#f0c020", accent: "#181818", text: "DERMA", seed: 457}}
  - {name: bodylotion9, id: 458, set: icwt, category: bodylotion, instance: 9, shape: bottle,
     size: [0.048, 0.084, 0.161], mass: 0.212, friction: 0.6, detail: "#181818",
     params: {neck_radius: 0.39, shoulder: 0.82, neck: 0.88, cap_height: 0.06},
     texture: {pattern: solid, base: "#f4f4f4", seed: 458}}
  - {name: bodylotion10, id: 459, set: icwt, category: bodylotion, instance: 10, shape: bottle,
     size: [0.05, 0.08, 0.177], mass: 0.316, friction: 0.6, detail: "#181818",
     params: {neck_radius: 0.37, shoulder: 0.81, neck: 0.88, cap_height: 0.08},
     texture: {pattern: label, base: "#f8e0c0", secondary: "#20a040", accent: "#ffffff", text: "COCO", seed: 459}}
  # --- part 4, ovenglove -> sponge: a padded block with a trim layer (a stand-in)
  - {name: ovenglove1, id: 460, set: icwt, category: ovenglove, instance: 1, shape: sponge,
     size: [0.261, 0.165, 0.04], mass: 0.104, friction: 1.2, detail: "#f0f0f0",
     params: {scourer: 0.15},
     texture: {pattern: checks, base: "#f0e0a0", secondary: "#c8e8f8", scale: 16, seed: 460}}
  - {name: ovenglove2, id: 461, set: icwt, category: ovenglove, instance: 2, shape: sponge,
     size: [0.284, 0.15, 0.032], mass: 0.124, friction: 1.2, detail: "#8040a0",
     params: {scourer: 0.22},
     texture: {pattern: stripes, base: "#e05090", secondary: "#e0e8f0", scale: 6, angle: 0, seed: 461}}
  - {name: ovenglove3, id: 462, set: icwt, category: ovenglove, instance: 3, shape: sponge,
     size: [0.289, 0.174, 0.032], mass: 0.1, friction: 1.2, detail: "#d04060",
     params: {scourer: 0.17},
     texture: {pattern: dots, base: "#2050c0", secondary: "#c8e8f8", accent: "#a06030", scale: 8, seed: 462}}
  - {name: ovenglove4, id: 463, set: icwt, category: ovenglove, instance: 4, shape: sponge,
     size: [0.263, 0.144, 0.04], mass: 0.111, friction: 1.2, detail: "#c82828",
     params: {scourer: 0.28},
     texture: {pattern: noise, base: "#f07020", secondary: "#f4f4f4", scale: 10, seed: 463}}
  - {name: ovenglove5, id: 464, set: icwt, category: ovenglove, instance: 5, shape: sponge,
     size: [0.274, 0.154, 0.039], mass: 0.126, friction: 1.2, detail: "#c0d030",
     params: {scourer: 0.18},
     texture: {pattern: checks, base: "#f0c020", secondary: "#e0e8f0", scale: 12, seed: 464}}
  - {name: ovenglove6, id: 465, set: icwt, category: ovenglove, instance: 6, shape: sponge,
     size: [0.275, 0.141, 0.041], mass: 0.145, friction: 1.2, detail: "#3070e0",
     params: {scourer: 0.26},
     texture: {pattern: checks, base: "#c82828", secondary: "#f4f4f4", scale: 5, seed: 465}}
  - {name: ovenglove7, id: 466, set: icwt, category: ovenglove, instance: 7, shape: sponge,
     size: [0.287, 0.173, 0.03], mass: 0.155, friction: 1.2, detail: "#20a0b0",
     params: {scourer: 0.22},
     texture: {pattern: stripes, base: "#20a040", secondary: "#c8e8f8", scale: 6, angle: 45, seed: 466}}
  - {name: ovenglove8, id: 467, set: icwt, category: ovenglove, instance: 8, shape: sponge,
     size: [0.259, 0.141, 0.033], mass: 0.104, friction: 1.2, detail: "#20a040",
     params: {scourer: 0.2},
     texture: {pattern: dots, base: "#20a0b0", secondary: "#f4f4f4", accent: "#181818", scale: 8, seed: 467}}
  - {name: ovenglove9, id: 468, set: icwt, category: ovenglove, instance: 9, shape: sponge,
     size: [0.249, 0.179, 0.032], mass: 0.151, friction: 1.2, detail: "#2050c0",
     params: {scourer: 0.25},
     texture: {pattern: noise, base: "#a06030", secondary: "#c0f0e8", scale: 3, seed: 468}}
  - {name: ovenglove10, id: 469, set: icwt, category: ovenglove, instance: 10, shape: sponge,
     size: [0.262, 0.184, 0.033], mass: 0.144, friction: 1.2, detail: "#e05090",
     params: {scourer: 0.16},
     texture: {pattern: checks, base: "#8040a0", secondary: "#f4f4f4", scale: 16, seed: 469}}
  # --- part 4, sodabottle -> bottle: tall, with a small screw cap
  - {name: sodabottle1, id: 470, set: icwt, category: sodabottle, instance: 1, shape: bottle,
     size: [0.086, 0.086, 0.249], mass: 0.449, friction: 0.7, detail: "#2050c0",
     params: {neck_radius: 0.27, shoulder: 0.58, neck: 0.82, cap_height: 0.05},
     texture: {pattern: label, base: "#8040a0", secondary: "#f8f8f8", accent: "#a06030", text: "COLA", seed: 470}}
  - {name: sodabottle2, id: 471, set: icwt, category: sodabottle, instance: 2, shape: bottle,
     size: [0.077, 0.077, 0.202], mass: 0.384, friction: 0.7, detail: "#d01818",
     params: {neck_radius: 0.32, shoulder: 0.6, neck: 0.82, cap_height: 0.04},
     texture: {pattern: label, base: "#f0f0f0", secondary: "#d01818", accent: "#ffffff", text: "TONIC", seed: 471}}
  - {name: sodabottle3, id: 472, set: icwt, category: sodabottle, instance: 3, shape: bottle,
     size: [0.089, 0.089, 0.217], mass: 0.353, friction: 0.7, detail: "#20a040",
     params: {neck_radius: 0.26, shoulder: 0.68, neck: 0.82, cap_height: 0.04},
     texture: {pattern: gradient, base: "#f0c020", secondary: "#f8f8f8", seed: 472}}
  - {name: sodabottle4, id: 473, set: icwt, category: sodabottle, instance: 4, shape: bottle,
     size: [0.071, 0.071, 0.295], mass: 0.393, friction: 0.7, detail: "#d01818",
     params: {neck_radius: 0.28, shoulder: 0.68, neck: 0.81, cap_height: 0.04},
     texture: {pattern: label, base: "#c0d030", secondary: "#d01818", accent: "#c0d030", text: "POP", seed: 473}}
  - {name: sodabottle5, id: 474, set: icwt, category: sodabottle, instance: 5, shape: bottle,
     size: [0.083, 0.083, 0.222], mass: 0.126, friction: 0.7, detail: "#f0c020",
     params: {neck_radius: 0.27, shoulder: 0.65, neck: 0.85, cap_height: 0.04},
     texture: {pattern: stripes, base: "#2050c0", secondary: "#f8f8f8", scale: 16, angle: 45, seed: 474}}
  - {name: sodabottle6, id: 475, set: icwt, category: sodabottle, instance: 6, shape: bottle,
     size: [0.083, 0.083, 0.291], mass: 0.535, friction: 0.7, detail: "#f0f0f0",
     params: {neck_radius: 0.3, shoulder: 0.61, neck: 0.8, cap_height: 0.05},
     texture: {pattern: label, base: "#d01818", secondary: "#f8f8f8", accent: "#20a040", text: "FIZZ", seed: 475}}
  - {name: sodabottle7, id: 476, set: icwt, category: sodabottle, instance: 7, shape: bottle,
     size: [0.077, 0.077, 0.244], mass: 0.349, friction: 0.7, detail: "#f0c020",
     params: {neck_radius: 0.28, shoulder: 0.69, neck: 0.84, cap_height: 0.04},
     texture: {pattern: label, base: "#20a040", secondary: "#f8f8f8", accent: "#e05090", text: "ZEST", seed: 476}}
  - {name: sodabottle8, id: 477, set: icwt, category: sodabottle, instance: 8, shape: bottle,
     size: [0.077, 0.077, 0.291], mass: 0.302, friction: 0.7, detail: "#2050c0",
     params: {neck_radius: 0.31, shoulder: 0.69, neck: 0.82, cap_height: 0.04},
     texture: {pattern: gradient, base: "#f07020", secondary: "#f8f8f8", seed: 477}}
  - {name: sodabottle9, id: 478, set: icwt, category: sodabottle, instance: 9, shape: bottle,
     size: [0.084, 0.084, 0.246], mass: 0.066, friction: 0.7, detail: "#d01818",
     params: {neck_radius: 0.26, shoulder: 0.64, neck: 0.84, cap_height: 0.04},
     texture: {pattern: label, base: "#e0f0ff", secondary: "#d01818", accent: "#f0f0f0", text: "GINGER", seed: 478}}
  - {name: sodabottle10, id: 479, set: icwt, category: sodabottle, instance: 10, shape: bottle,
     size: [0.073, 0.073, 0.3], mass: 0.213, friction: 0.7, detail: "#2050c0",
     params: {neck_radius: 0.26, shoulder: 0.66, neck: 0.84, cap_height: 0.05},
     texture: {pattern: stripes, base: "#181818", secondary: "#181818", scale: 6, angle: 90, seed: 479}}
  # --- part 4, sprayer -> bottle: with a tall trigger head
  - {name: sprayer1, id: 480, set: icwt, category: sprayer, instance: 1, shape: bottle,
     size: [0.089, 0.089, 0.235], mass: 0.537, friction: 0.7, detail: "#f0f0f0",
     params: {neck_radius: 0.34, shoulder: 0.67, neck: 0.73, cap_height: 0.22},
     texture: {pattern: label, base: "#d04060", secondary: "#f8f8f8", accent: "#f07020", text: "BRILL", seed: 480}}
  - {name: sprayer2, id: 481, set: icwt, category: sprayer, instance: 2, shape: bottle,
     size: [0.086, 0.086, 0.28], mass: 0.253, friction: 0.7, detail: "#c82828",
     params: {neck_radius: 0.33, shoulder: 0.66, neck: 0.73, cap_height: 0.2},
     texture: {pattern: gradient, base: "#20a040", secondary: "#f8f8f8", seed: 481}}
  - {name: sprayer3, id: 482, set: icwt, category: sprayer, instance: 3, shape: bottle,
     size: [0.08, 0.08, 0.264], mass: 0.561, friction: 0.7, detail: "#f0f0f0",
     params: {neck_radius: 0.28, shoulder: 0.6, neck: 0.72, cap_height: 0.17},
     texture: {pattern: label, base: "#f0c020", secondary: "#c82828", accent: "#c0d030", text: "CLEAN", seed: 482}}
  - {name: sprayer4, id: 483, set: icwt, category: sprayer, instance: 4, shape: bottle,
     size: [0.09, 0.09, 0.289], mass: 0.207, friction: 0.7, detail: "#181818",
     params: {neck_radius: 0.33, shoulder: 0.61, neck: 0.75, cap_height: 0.21},
     texture: {pattern: solid, base: "#e05090", seed: 483}}
  - {name: sprayer5, id: 484, set: icwt, category: sprayer, instance: 5, shape: bottle,
     size: [0.087, 0.087, 0.249], mass: 0.256, friction: 0.7, detail: "#c82828",
     params: {neck_radius: 0.34, shoulder: 0.61, neck: 0.71, cap_height: 0.23},
     texture: {pattern: label, base: "#3070e0", secondary: "#f8f8f8", accent: "#e05090", text: "SPARK", seed: 484}}
  - {name: sprayer6, id: 485, set: icwt, category: sprayer, instance: 6, shape: bottle,
     size: [0.081, 0.081, 0.287], mass: 0.542, friction: 0.7, detail: "#20a040",
     params: {neck_radius: 0.31, shoulder: 0.62, neck: 0.72, cap_height: 0.2},
     texture: {pattern: label, base: "#c0d030", secondary: "#f8f8f8", accent: "#181818", text: "KLAR", seed: 485}}
  - {name: sprayer7, id: 486, set: icwt, category: sprayer, instance: 7, shape: bottle,
     size: [0.086, 0.086, 0.225], mass: 0.367, friction: 0.7, detail: "#f0f0f0",
     params: {neck_radius: 0.3, shoulder: 0.62, neck: 0.71, cap_height: 0.24},
     texture: {pattern: gradient, base: "#20a0b0", secondary: "#f8f8f8", seed: 486}}
  - {name: sprayer8, id: 487, set: icwt, category: sprayer, instance: 8, shape: bottle,
     size: [0.088, 0.088, 0.298], mass: 0.29, friction: 0.7, detail: "#f0c020",
     params: {neck_radius: 0.28, shoulder: 0.67, neck: 0.75, cap_height: 0.17},
     texture: {pattern: label, base: "#f07020", secondary: "#f8f8f8", accent: "#f07020", text: "FRESH", seed: 487}}
  - {name: sprayer9, id: 488, set: icwt, category: sprayer, instance: 9, shape: bottle,
     size: [0.083, 0.083, 0.277], mass: 0.422, friction: 0.7, detail: "#20a040",
     params: {neck_radius: 0.31, shoulder: 0.59, neck: 0.73, cap_height: 0.24},
     texture: {pattern: solid, base: "#c8e8f8", seed: 488}}
  - {name: sprayer10, id: 489, set: icwt, category: sprayer, instance: 10, shape: bottle,
     size: [0.095, 0.095, 0.292], mass: 0.173, friction: 0.7, detail: "#c82828",
     params: {neck_radius: 0.31, shoulder: 0.61, neck: 0.71, cap_height: 0.17},
     texture: {pattern: label, base: "#f0f0f0", secondary: "#c82828", accent: "#f0c020", text: "WIPE", seed: 489}}
  # --- part 4, squeezer -> bottle: a wide dish below a tapering reamer dome
  - {name: squeezer1, id: 490, set: icwt, category: squeezer, instance: 1, shape: bottle,
     size: [0.111, 0.111, 0.111], mass: 0.399, friction: 0.8, detail: "#f0c020",
     params: {neck_radius: 0.1, shoulder: 0.24, neck: 0.85, cap_height: 0.04},
     texture: {pattern: solid, base: "#f0f0f0", seed: 490}}
  - {name: squeezer2, id: 491, set: icwt, category: squeezer, instance: 2, shape: bottle,
     size: [0.136, 0.136, 0.08], mass: 0.109, friction: 0.8, detail: "#20a040",
     params: {neck_radius: 0.09, shoulder: 0.2, neck: 0.9, cap_height: 0.05},
     texture: {pattern: gradient, base: "#e8f0f0", secondary: "#a0d0a0", seed: 491}}
  - {name: squeezer3, id: 492, set: icwt, category: squeezer, instance: 3, shape: bottle,
     size: [0.121, 0.121, 0.1], mass: 0.22, friction: 0.8, detail: "#20a040",
     params: {neck_radius: 0.1, shoulder: 0.22, neck: 0.84, cap_height: 0.05},
     texture: {pattern: solid, base: "#f0c020", seed: 492}}
  - {name: squeezer4, id: 493, set: icwt, category: squeezer, instance: 4, shape: bottle,
     size: [0.121, 0.121, 0.117], mass: 0.401, friction: 0.8, detail: "#f0f0f0",
     params: {neck_radius: 0.12, shoulder: 0.3, neck: 0.88, cap_height: 0.06},
     texture: {pattern: noise, base: "#dfe9ee", secondary: "#e0e0e0", scale: 3, seed: 493}}
  - {name: squeezer5, id: 494, set: icwt, category: squeezer, instance: 5, shape: bottle,
     size: [0.137, 0.137, 0.085], mass: 0.336, friction: 0.8, detail: "#20a040",
     params: {neck_radius: 0.07, shoulder: 0.23, neck: 0.9, cap_height: 0.04},
     texture: {pattern: gradient, base: "#e05090", secondary: "#a0d0a0", seed: 494}}
  - {name: squeezer6, id: 495, set: icwt, category: squeezer, instance: 6, shape: bottle,
     size: [0.116, 0.116, 0.103], mass: 0.39, friction: 0.8, detail: "#f0f0f0",
     params: {neck_radius: 0.07, shoulder: 0.29, neck: 0.88, cap_height: 0.05},
     texture: {pattern: solid, base: "#20a040", seed: 495}}
  - {name: squeezer7, id: 496, set: icwt, category: squeezer, instance: 7, shape: bottle,
     size: [0.138, 0.138, 0.104], mass: 0.429, friction: 0.8, detail: "#20a040",
     params: {neck_radius: 0.08, shoulder: 0.25, neck: 0.9, cap_height: 0.06},
     texture: {pattern: gradient, base: "#f07020", secondary: "#a0d0a0", seed: 496}}
  - {name: squeezer8, id: 497, set: icwt, category: squeezer, instance: 8, shape: bottle,
     size: [0.145, 0.145, 0.084], mass: 0.126, friction: 0.8, detail: "#e0e8f0",
     params: {neck_radius: 0.08, shoulder: 0.3, neck: 0.86, cap_height: 0.04},
     texture: {pattern: solid, base: "#d0e4ec", seed: 497}}
  - {name: squeezer9, id: 498, set: icwt, category: squeezer, instance: 9, shape: bottle,
     size: [0.126, 0.126, 0.096], mass: 0.222, friction: 0.8, detail: "#f0f0f0",
     params: {neck_radius: 0.11, shoulder: 0.24, neck: 0.85, cap_height: 0.06},
     texture: {pattern: noise, base: "#3070e0", secondary: "#f0e080", scale: 10, seed: 498}}
  - {name: squeezer10, id: 499, set: icwt, category: squeezer, instance: 10, shape: bottle,
     size: [0.137, 0.137, 0.117], mass: 0.21, friction: 0.8, detail: "#f0c020",
     params: {neck_radius: 0.1, shoulder: 0.22, neck: 0.88, cap_height: 0.04},
     texture: {pattern: gradient, base: "#c8c8cc", secondary: "#e0e0e0", seed: 499}}
  # <<< icwt: END generated section
