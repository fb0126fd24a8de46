# The object catalogue of icub-twin (read by sim/src/objects/object_catalogue.cpp, see
# sim/include/sim/objects/object_catalogue.hpp and sim/include/sim/objects/object_shapes.hpp).
#
# Every object: name (unique), id (stable segmentation id >= 10; never renumber), set
# ("categorization": 10 shape categories x 4 instances; "icubworld1": the 7 iCubWorld 1.0 objects;
# "icwt": the 20 iCubWorld Transformations categories x 10 instances, generated, see below;
# "scenery": the lab's own things, the default table clutter and shelf items, at the end),
# category, instance (1-based), shape (geometry builder), size [x, y, z] = bounding box in metres
# (upright, x forward: mug handle, car front, hammer head), mass (kg), friction (sliding), params
# (optional shape parameters), texture {pattern: solid|stripes|checks|dots|gradient|noise|label|
# product, base, secondary, accent: "#rrggbb", scale, angle (degrees), text, seed}, detail (colour
# of caps, handles, wheels, beaks, pages...).
# Optional materials: `material` (the textured parts) and `detail_material` (the detail-coloured
# parts), each {finish: matte|plastic|glossy|metal|glass, specular, shininess, reflectance, alpha}:
# the finish is a preset (plastic, the default, is specular 0.3 shininess 0.3; glass has alpha
# 0.35), the numbers (0..1; alpha 0.05..1, below 1 see-through) override it. MuJoCo 2.2 draws
# reflectance only on planes and boxes, so it does nothing on these meshes.
# A categorization category's instances share a kind of print, as real products of one kind do
# (labelled bottles, glazed mugs, metal cans; the table is in docs/objects.md).
# Ids: category k of the categorization set uses 10*k + instance (bottle 11..14, mug 21..24, ...),
# the iCubWorld 1.0 objects 201..207, icwt category k (0..19) instance N uses 300 + 10*k + (N-1)
# (book1 300 .. squeezer10 499), the scenery objects 500..599. Reserved: 0 background, 1 robot,
# 2 table, 3 room/clutter, 4 human demonstrator.
objects:
  # --- bottle: body of revolution with shoulder, neck and cap
  - {name: bottle_1, id: 11, set: categorization, category: bottle, instance: 1, shape: bottle,
     size: [0.065, 0.065, 0.20], mass: 0.22, friction: 0.9, detail: "#f0f0f0",
     texture: {pattern: label, base: "#2f6fd0", secondary: "#ffffff", accent: "#d02020", text: "AQUA", seed: 11}}
  - {name: bottle_2, id: 12, set: categorization, category: bottle, instance: 2, shape: bottle,
     size: [0.055, 0.055, 0.17], mass: 0.18, friction: 0.9, detail: "#1a4d1a", params: {neck_radius: 0.3},
     texture: {pattern: label, base: "#2e8b3a", secondary: "#d8f0c0", accent: "#10401a", text: "LIME", seed: 12}}
  - {name: bottle_3, id: 13, set: categorization, category: bottle, instance: 3, shape: bottle,
     size: [0.075, 0.075, 0.24], mass: 0.30, friction: 0.9, detail: "#202020", params: {shoulder: 0.5, neck: 0.75},
     texture: {pattern: label, base: "#f0a020", secondary: "#fff4e0", accent: "#c03010", text: "JUICE", seed: 13}}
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
     texture: {pattern: solid, base: "#8040a0", seed: 23}}
  - {name: mug_4, id: 24, set: categorization, category: mug, instance: 4, shape: mug,
     size: [0.10, 0.07, 0.085], mass: 0.25, friction: 0.8, detail: "#202020",
     texture: {pattern: dots, base: "#f4f0e4", secondary: "#c06010", accent: "#202020", scale: 9, seed: 24}}
  # --- box: carton with printed faces
  - {name: box_1, id: 31, set: categorization, category: box, instance: 1, shape: box,
     size: [0.06, 0.16, 0.22], mass: 0.25, friction: 0.7,
     texture: {pattern: product, base: "#f0d020", secondary: "#c02020", accent: "#ffffff", text: "CORN", seed: 31}}
  - {name: box_2, id: 32, set: categorization, category: box, instance: 2, shape: box,
     size: [0.08, 0.12, 0.08], mass: 0.15, friction: 0.7,
     texture: {pattern: checks, base: "#2040a0", secondary: "#f0f0f0", scale: 6, seed: 32}}
  - {name: box_3, id: 33, set: categorization, category: box, instance: 3, shape: box,
     size: [0.10, 0.10, 0.14], mass: 0.20, friction: 0.7,
     texture: {pattern: product, base: "#40a040", secondary: "#f8f8f8", accent: "#106010", text: "TEA", seed: 33}}
  - {name: box_4, id: 34, set: categorization, category: box, instance: 4, shape: box,
     size: [0.05, 0.18, 0.12], mass: 0.18, friction: 0.7,
     texture: {pattern: product, base: "#f08030", secondary: "#fff0e0", accent: "#803010", text: "RICE", seed: 34}}
  # --- can: cylinder with rims
  - {name: can_1, id: 41, set: categorization, category: can, instance: 1, shape: can,
     size: [0.066, 0.066, 0.122], mass: 0.35, friction: 0.6,
     texture: {pattern: label, base: "#d01818", secondary: "#f8f8f8", accent: "#d01818", text: "COLA", seed: 41},
     material: {finish: metal}}
  - {name: can_2, id: 42, set: categorization, category: can, instance: 2, shape: can,
     size: [0.066, 0.066, 0.115], mass: 0.33, friction: 0.6,
     texture: {pattern: label, base: "#c0c0c8", secondary: "#2050c0", accent: "#f0f0f0", text: "FIZZ", seed: 42},
     material: {finish: metal}}
  - {name: can_3, id: 43, set: categorization, category: can, instance: 3, shape: can,
     size: [0.075, 0.075, 0.10], mass: 0.40, friction: 0.6,
     texture: {pattern: label, base: "#f0e8d0", secondary: "#308030", accent: "#f0e000", text: "BEANS", seed: 43},
     material: {finish: metal}}
  - {name: can_4, id: 44, set: categorization, category: can, instance: 4, shape: can,
     size: [0.055, 0.055, 0.14], mass: 0.30, friction: 0.6,
     texture: {pattern: label, base: "#101010", secondary: "#30d040", accent: "#101010", text: "KIWI", seed: 44},
     material: {finish: metal}}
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
     texture: {pattern: label, base: "#f0c000", secondary: "#202020", accent: "#f0f0f0", text: "12", seed: 63}}
  - {name: car_4, id: 64, set: categorization, category: car, instance: 4, shape: toy_car,
     size: [0.10, 0.05, 0.045], mass: 0.08, friction: 0.8,
     texture: {pattern: stripes, base: "#20a040", secondary: "#f0f0f0", scale: 3, seed: 64}}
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
     texture: {pattern: label, base: "#208060", secondary: "#f0f0d0", accent: "#102020", text: "POEMS", seed: 83}}
  - {name: book_4, id: 84, set: categorization, category: book, instance: 4, shape: book,
     size: [0.15, 0.11, 0.04], mass: 0.30, friction: 0.6, detail: "#f0e8d0",
     texture: {pattern: label, base: "#803020", secondary: "#f0e0c0", accent: "#402010", text: "ROME", seed: 84}}
  # --- duck: ellipsoid body, head, beak, eyes, tail
  - {name: duck_1, id: 91, set: categorization, category: duck, instance: 1, shape: duck,
     size: [0.10, 0.075, 0.09], mass: 0.06, friction: 0.9, detail: "#f08020",
     texture: {pattern: solid, base: "#f0d020", seed: 91}}
  - {name: duck_2, id: 92, set: categorization, category: duck, instance: 2, shape: duck,
     size: [0.08, 0.06, 0.075], mass: 0.04, friction: 0.9, detail: "#f08020",
     texture: {pattern: solid, base: "#f0f0f0", seed: 92}}
  - {name: duck_3, id: 93, set: categorization, category: duck, instance: 3, shape: duck,
     size: [0.12, 0.09, 0.11], mass: 0.09, friction: 0.9, detail: "#f0a020",
     texture: {pattern: solid, base: "#f04080", seed: 93}}
  - {name: duck_4, id: 94, set: categorization, category: duck, instance: 4, shape: duck,
     size: [0.09, 0.065, 0.08], mass: 0.05, friction: 0.9, detail: "#f06020",
     texture: {pattern: solid, base: "#30a0f0", seed: 94}}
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
     texture: {pattern: solid, base: "#3050d0", seed: 104}}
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
  # 20 categories x 10 instances named <category><N>, ids 300 + 10 k + (N - 1), each
  # category with its own product shape (docs/objects.md).
  # --- part 1, book: covers, spine and a block of pages
  - {name: book1, id: 300, set: icwt, category: book, instance: 1, shape: book,
     size: [0.219, 0.188, 0.022], mass: 0.636, friction: 0.6, detail: "#f0ece0",
     params: {cover: 0.0014},
     material: {finish: matte, specular: 0.06, shininess: 0.04},
     detail_material: {finish: matte, specular: 0.05, shininess: 0.04},
     texture: {pattern: product, base: "#181818", secondary: "#c8e8f8", accent: "#3070e0", text: "MYTHS", seed: 300}}
  - {name: book2, id: 301, set: icwt, category: book, instance: 2, shape: book,
     size: [0.23, 0.186, 0.026], mass: 0.688, friction: 0.6, detail: "#f0ece0",
     params: {cover: 0.0027},
     material: {finish: glossy, specular: 0.53, shininess: 0.84},
     detail_material: {finish: matte, specular: 0.12, shininess: 0.05},
     texture: {pattern: product, base: "#20a0b0", secondary: "#e8d0f0", accent: "#181818", text: "OCEANS", seed: 301}}
  - {name: book3, id: 302, set: icwt, category: book, instance: 3, shape: book,
     size: [0.267, 0.199, 0.04], mass: 1.1, friction: 0.6, detail: "#f0e8d0",
     params: {cover: 0.0029},
     material: {finish: plastic, specular: 0.29, shininess: 0.32},
     detail_material: {finish: matte, specular: 0, shininess: 0.07},
     texture: {pattern: stripes, base: "#c0d030", secondary: "#e0e8f0", scale: 10, angle: 45, seed: 302}}
  - {name: book4, id: 303, set: icwt, category: book, instance: 4, shape: book,
     size: [0.203, 0.186, 0.03], mass: 0.751, friction: 0.6, detail: "#f8f8f0",
     params: {cover: 0.0029},
     material: {finish: matte, specular: 0.07, shininess: 0.03},
     detail_material: {finish: matte, specular: 0.02, shininess: 0.11},
     texture: {pattern: product, base: "#8040a0", secondary: "#d0f0c0", accent: "#181818", text: "ROBOTS", seed: 303}}
  - {name: book5, id: 304, set: icwt, category: book, instance: 5, shape: book,
     size: [0.197, 0.162, 0.02], mass: 0.446, friction: 0.6, detail: "#f0ece0",
     params: {cover: 0.0016},
     material: {finish: glossy, specular: 0.59, shininess: 0.72},
     detail_material: {finish: matte, specular: 0.01, shininess: 0.05},
     texture: {pattern: gradient, base: "#c82828", secondary: "#f4f4f4", seed: 304}}
  - {name: book6, id: 305, set: icwt, category: book, instance: 6, shape: book,
     size: [0.162, 0.138, 0.025], mass: 0.33, friction: 0.6, detail: "#fafaf4",
     params: {cover: 0.0028},
     material: {finish: plastic, specular: 0.37, shininess: 0.37},
     detail_material: {finish: matte, specular: 0, shininess: 0.11},
     texture: {pattern: product, base: "#20a040", secondary: "#c8e8f8", accent: "#3070e0", text: "RECIPES", seed: 305}}
  - {name: book7, id: 306, set: icwt, category: book, instance: 7, shape: book,
     size: [0.193, 0.164, 0.017], mass: 0.319, friction: 0.6, detail: "#f0ece0",
     params: {cover: 0.0016},
     material: {finish: matte, specular: 0.07, shininess: 0},
     detail_material: {finish: matte, specular: 0.08, shininess: 0.12},
     texture: {pattern: product, base: "#a06030", secondary: "#f8e0c0", accent: "#8040a0", text: "NOVEL", seed: 306}}
  - {name: book8, id: 307, set: icwt, category: book, instance: 8, shape: book,
     size: [0.248, 0.127, 0.021], mass: 0.462, friction: 0.6, detail: "#f0e8d0",
     params: {cover: 0.0018},
     material: {finish: glossy, specular: 0.65, shininess: 0.8},
     detail_material: {finish: matte, specular: 0, shininess: 0.11},
     texture: {pattern: stripes, base: "#2050c0", secondary: "#c8e8f8", scale: 10, angle: 0, seed: 307}}
  - {name: book9, id: 308, set: icwt, category: book, instance: 9, shape: book,
     size: [0.253, 0.147, 0.014], mass: 0.362, friction: 0.6, detail: "#f0e8d0",
     params: {cover: 0.0016},
     material: {finish: plastic, specular: 0.28, shininess: 0.23},
     detail_material: {finish: matte, specular: 0.01, shininess: 0.09},
     texture: {pattern: product, base: "#f0c020", secondary: "#f8e0c0", accent: "#3070e0", text: "POEMS", seed: 308}}
  - {name: book10, id: 309, set: icwt, category: book, instance: 10, shape: book,
     size: [0.152, 0.128, 0.016], mass: 0.185, friction: 0.6, detail: "#f0e8d0",
     params: {cover: 0.0015},
     material: {finish: matte, specular: 0, shininess: 0.1},
     detail_material: {finish: matte, specular: 0, shininess: 0.07},
     texture: {pattern: gradient, base: "#e05090", secondary: "#e8d0f0", seed: 309}}
  # --- part 1, cellphone: rounded slab, glass screen, speaker, camera
  - {name: cellphone1, id: 310, set: icwt, category: cellphone, instance: 1, shape: cellphone,
     size: [0.161, 0.07, 0.01], mass: 0.112, friction: 0.5, detail: "#e8e8ec",
     params: {corner: 0.15, bezel: 0.04},
     material: {finish: glossy, specular: 0.67, shininess: 0.81},
     texture: {pattern: product, base: "#2050c0", secondary: "#101010", accent: "#c0d030", text: "AXON", seed: 310}}
  - {name: cellphone2, id: 311, set: icwt, category: cellphone, instance: 2, shape: cellphone,
     size: [0.142, 0.06, 0.01], mass: 0.147, friction: 0.5, detail: "#d8b070",
     params: {corner: 0.18, bezel: 0.06},
     material: {finish: metal, specular: 1, shininess: 0.92},
     texture: {pattern: gradient, base: "#302018", secondary: "#202020", seed: 311}}
  - {name: cellphone3, id: 312, set: icwt, category: cellphone, instance: 3, shape: cellphone,
     size: [0.138, 0.065, 0.011], mass: 0.189, friction: 0.5, detail: "#d8b070",
     params: {corner: 0.17, bezel: 0.05},
     material: {finish: plastic, specular: 0.32, shininess: 0.27},
     texture: {pattern: product, base: "#e0d8c8", secondary: "#405070", accent: "#c0d030", text: "KITE", seed: 312}}
  - {name: cellphone4, id: 313, set: icwt, category: cellphone, instance: 4, shape: cellphone,
     size: [0.144, 0.066, 0.01], mass: 0.15, friction: 0.5, detail: "#e0d8c8",
     params: {corner: 0.15, bezel: 0.06},
     material: {finish: glossy, specular: 0.55, shininess: 0.79},
     texture: {pattern: solid, base: "#e05090", seed: 313}}
  - {name: cellphone5, id: 314, set: icwt, category: cellphone, instance: 5, shape: cellphone,
     size: [0.163, 0.072, 0.011], mass: 0.13, friction: 0.5, detail: "#e8e8ec",
     params: {corner: 0.12, bezel: 0.05},
     material: {finish: glossy, specular: 0.65, shininess: 0.79},
     texture: {pattern: noise, base: "#f0f0f0", secondary: "#303848", scale: 12, seed: 314}}
  - {name: cellphone6, id: 315, set: icwt, category: cellphone, instance: 6, shape: cellphone,
     size: [0.134, 0.068, 0.013], mass: 0.172, friction: 0.5, detail: "#c8c8cc",
     params: {corner: 0.19, bezel: 0.02},
     material: {finish: metal, specular: 1, shininess: 0.93},
     texture: {pattern: product, base: "#e8e8ec", secondary: "#a0a0a8", accent: "#181818", text: "ZENO", seed: 315}}
  - {name: cellphone7, id: 316, set: icwt, category: cellphone, instance: 7, shape: cellphone,
     size: [0.13, 0.066, 0.011], mass: 0.169, friction: 0.5, detail: "#302018",
     params: {corner: 0.14, bezel: 0.08},
     material: {finish: plastic, specular: 0.24, shininess: 0.22},
     texture: {pattern: gradient, base: "#181818", secondary: "#a0a0a8", seed: 316}}
  - {name: cellphone8, id: 317, set: icwt, category: cellphone, instance: 8, shape: cellphone,
     size: [0.146, 0.061, 0.012], mass: 0.113, friction: 0.5, detail: "#e8e8ec",
     params: {corner: 0.1, bezel: 0.04},
     material: {finish: glossy, specular: 0.59, shininess: 0.79},
     texture: {pattern: product, base: "#d8b070", secondary: "#a0a0a8", accent: "#181818", text: "FLUX", seed: 317}}
  - {name: cellphone9, id: 318, set: icwt, category: cellphone, instance: 9, shape: cellphone,
     size: [0.142, 0.069, 0.01], mass: 0.157, friction: 0.5, detail: "#181818",
     params: {corner: 0.13, bezel: 0.05},
     material: {finish: glossy, specular: 0.63, shininess: 0.79},
     texture: {pattern: solid, base: "#c0a080", seed: 318}}
  - {name: cellphone10, id: 319, set: icwt, category: cellphone, instance: 10, shape: cellphone,
     size: [0.153, 0.065, 0.011], mass: 0.126, friction: 0.5, detail: "#181818",
     params: {corner: 0.12, bezel: 0.03},
     material: {finish: metal, specular: 1, shininess: 0.97},
     texture: {pattern: noise, base: "#202830", secondary: "#303848", scale: 6, seed: 319}}
  # --- part 1, mouse: egg-shaped body, two buttons, a wheel
  - {name: mouse1, id: 320, set: icwt, category: mouse, instance: 1, shape: mouse,
     size: [0.119, 0.061, 0.035], mass: 0.095, friction: 0.7, detail: "#202830",
     params: {button_length: 0.34, wheel_radius: 0.19},
     material: {finish: plastic, specular: 0.34, shininess: 0.25},
     detail_material: {finish: plastic, specular: 0.36, shininess: 0.23},
     texture: {pattern: solid, base: "#2050c0", seed: 320}}
  - {name: mouse2, id: 321, set: icwt, category: mouse, instance: 2, shape: mouse,
     size: [0.115, 0.06, 0.039], mass: 0.063, friction: 0.7, detail: "#a0a0a8",
     params: {button_length: 0.45, wheel_radius: 0.21},
     material: {finish: glossy, specular: 0.54, shininess: 0.86},
     detail_material: {finish: glossy, specular: 0.66, shininess: 0.78},
     texture: {pattern: gradient, base: "#e8e8ec", secondary: "#a0a0a8", seed: 321}}
  - {name: mouse3, id: 322, set: icwt, category: mouse, instance: 3, shape: mouse,
     size: [0.116, 0.061, 0.037], mass: 0.092, friction: 0.7, detail: "#202830",
     params: {button_length: 0.33, wheel_radius: 0.18},
     material: {finish: matte, specular: 0, shininess: 0.06},
     detail_material: {finish: plastic, specular: 0.24, shininess: 0.33},
     texture: {pattern: noise, base: "#f0f0f0", secondary: "#a0a0a8", scale: 3, seed: 322}}
  - {name: mouse4, id: 323, set: icwt, category: mouse, instance: 4, shape: mouse,
     size: [0.103, 0.059, 0.033], mass: 0.122, friction: 0.7, detail: "#302018",
     params: {button_length: 0.43, wheel_radius: 0.23},
     material: {finish: plastic, specular: 0.33, shininess: 0.36},
     detail_material: {finish: plastic, specular: 0.28, shininess: 0.27},
     texture: {pattern: stripes, base: "#c8c8cc", secondary: "#c0c8d8", scale: 10, angle: 90, seed: 323}}
  - {name: mouse5, id: 324, set: icwt, category: mouse, instance: 5, shape: mouse,
     size: [0.103, 0.055, 0.041], mass: 0.067, friction: 0.7, detail: "#202830",
     params: {button_length: 0.4, wheel_radius: 0.18},
     material: {finish: glossy, specular: 0.61, shininess: 0.81},
     detail_material: {finish: glossy, specular: 0.66, shininess: 0.76},
     texture: {pattern: product, base: "#f07020", secondary: "#c0c8d8", accent: "#a06030", text: "TRAK", seed: 324}}
  - {name: mouse6, id: 325, set: icwt, category: mouse, instance: 6, shape: mouse,
     size: [0.095, 0.06, 0.036], mass: 0.127, friction: 0.7, detail: "#1c2c4c",
     params: {button_length: 0.46, wheel_radius: 0.17},
     material: {finish: matte, specular: 0.05, shininess: 0.11},
     detail_material: {finish: plastic, specular: 0.3, shininess: 0.27},
     texture: {pattern: solid, base: "#181818", seed: 325}}
  - {name: mouse7, id: 326, set: icwt, category: mouse, instance: 7, shape: mouse,
     size: [0.114, 0.063, 0.037], mass: 0.109, friction: 0.7, detail: "#181818",
     params: {button_length: 0.45, wheel_radius: 0.24},
     material: {finish: plastic, specular: 0.27, shininess: 0.26},
     detail_material: {finish: plastic, specular: 0.3, shininess: 0.3},
     texture: {pattern: gradient, base: "#8040a0", secondary: "#c0c8d8", seed: 326}}
  - {name: mouse8, id: 327, set: icwt, category: mouse, instance: 8, shape: mouse,
     size: [0.123, 0.059, 0.034], mass: 0.079, friction: 0.7, detail: "#1c2c4c",
     params: {button_length: 0.39, wheel_radius: 0.21},
     material: {finish: glossy, specular: 0.6, shininess: 0.87},
     detail_material: {finish: glossy, specular: 0.65, shininess: 0.88},
     texture: {pattern: noise, base: "#20a040", secondary: "#f0f0f0", scale: 8, seed: 327}}
  - {name: mouse9, id: 328, set: icwt, category: mouse, instance: 9, shape: mouse,
     size: [0.097, 0.056, 0.033], mass: 0.08, friction: 0.7, detail: "#1c2c4c",
     params: {button_length: 0.39, wheel_radius: 0.18},
     material: {finish: matte, specular: 0.02, shininess: 0.12},
     detail_material: {finish: glossy, specular: 0.54, shininess: 0.84},
     texture: {pattern: stripes, base: "#c82828", secondary: "#f0f0f0", scale: 3, angle: 90, seed: 328}}
  - {name: mouse10, id: 329, set: icwt, category: mouse, instance: 10, shape: mouse,
     size: [0.102, 0.056, 0.04], mass: 0.078, friction: 0.7, detail: "#181818",
     params: {button_length: 0.34, wheel_radius: 0.21},
     material: {finish: plastic, specular: 0.35, shininess: 0.28},
     detail_material: {finish: plastic, specular: 0.23, shininess: 0.36},
     texture: {pattern: product, base: "#202830", secondary: "#101010", accent: "#d04060", text: "ROLO", seed: 329}}
  # --- part 1, pencilcase: soft rounded case, zip and pull tab
  - {name: pencilcase1, id: 330, set: icwt, category: pencilcase, instance: 1, shape: pencilcase,
     size: [0.223, 0.099, 0.06], mass: 0.148, friction: 0.9,
     params: {roundness: 0.26, pull_at: 0.69},
     material: {finish: matte, specular: 0.07, shininess: 0.13},
     texture: {pattern: checks, base: "#3070e0", secondary: "#f8c8d0", scale: 8, seed: 330}}
  - {name: pencilcase2, id: 331, set: icwt, category: pencilcase, instance: 2, shape: pencilcase,
     size: [0.212, 0.072, 0.051], mass: 0.21, friction: 0.9,
     params: {roundness: 0.34, pull_at: 0.2},
     material: {finish: matte, specular: 0.09, shininess: 0.06},
     texture: {pattern: dots, base: "#8040a0", secondary: "#c0f0e8", accent: "#d04060", scale: 3, seed: 331}}
  - {name: pencilcase3, id: 332, set: icwt, category: pencilcase, instance: 3, shape: pencilcase,
     size: [0.196, 0.071, 0.06], mass: 0.059, friction: 0.9,
     params: {roundness: 0.37, pull_at: 0.24},
     material: {finish: plastic, specular: 0.29, shininess: 0.38},
     texture: {pattern: product, base: "#f0f0f0", secondary: "#e0e8f0", accent: "#e05090", text: "COLOR", seed: 332}}
  - {name: pencilcase4, id: 333, set: icwt, category: pencilcase, instance: 4, shape: pencilcase,
     size: [0.208, 0.079, 0.056], mass: 0.225, friction: 0.9,
     params: {roundness: 0.33, pull_at: 0.15},
     material: {finish: matte, specular: 0.03, shininess: 0},
     texture: {pattern: stripes, base: "#d04060", secondary: "#f0f0b0", scale: 3, angle: 45, seed: 333}}
  - {name: pencilcase5, id: 334, set: icwt, category: pencilcase, instance: 5, shape: pencilcase,
     size: [0.213, 0.067, 0.058], mass: 0.23, friction: 0.9,
     params: {roundness: 0.35, pull_at: 0.51},
     material: {finish: matte, specular: 0.02, shininess: 0},
     texture: {pattern: noise, base: "#181818", secondary: "#f4f4f4", scale: 8, seed: 334}}
  - {name: pencilcase6, id: 335, set: icwt, category: pencilcase, instance: 6, shape: pencilcase,
     size: [0.235, 0.08, 0.047], mass: 0.104, friction: 0.9,
     params: {roundness: 0.21, pull_at: 0.38},
     material: {finish: plastic, specular: 0.32, shininess: 0.29},
     texture: {pattern: checks, base: "#f07020", secondary: "#e0e8f0", scale: 4, seed: 335}}
  - {name: pencilcase7, id: 336, set: icwt, category: pencilcase, instance: 7, shape: pencilcase,
     size: [0.219, 0.081, 0.036], mass: 0.186, friction: 0.9,
     params: {roundness: 0.41, pull_at: 0.45},
     material: {finish: matte, specular: 0.06, shininess: 0.05},
     texture: {pattern: dots, base: "#e05090", secondary: "#e0e8f0", accent: "#8040a0", scale: 6, seed: 336}}
  - {name: pencilcase8, id: 337, set: icwt, category: pencilcase, instance: 8, shape: pencilcase,
     size: [0.208, 0.083, 0.063], mass: 0.105, friction: 0.9,
     params: {roundness: 0.37, pull_at: 0.5},
     material: {finish: matte, specular: 0.06, shininess: 0.11},
     texture: {pattern: product, base: "#c0d030", secondary: "#f8c8d0", accent: "#181818", text: "DOODLE", seed: 337}}
  - {name: pencilcase9, id: 338, set: icwt, category: pencilcase, instance: 9, shape: pencilcase,
     size: [0.221, 0.089, 0.062], mass: 0.112, friction: 0.9,
     params: {roundness: 0.3, pull_at: 0.48},
     material: {finish: plastic, specular: 0.3, shininess: 0.34},
     texture: {pattern: stripes, base: "#f0c020", secondary: "#d0f0c0", scale: 6, angle: 0, seed: 338}}
  - {name: pencilcase10, id: 339, set: icwt, category: pencilcase, instance: 10, shape: pencilcase,
     size: [0.221, 0.08, 0.06], mass: 0.209, friction: 0.9, params: {roundness: 0.2, pull_at: 0.45},
     material: {finish: matte, specular: 0.01, shininess: 0.01},
     texture: {pattern: noise, base: "#c82828", secondary: "#d0f0c0", scale: 6, seed: 339}}
  # --- part 1, ringbinder: covers, spine label, sheets, rings on a metal mechanism
  - {name: ringbinder1, id: 340, set: icwt, category: ringbinder, instance: 1, shape: ringbinder,
     size: [0.302, 0.273, 0.078], mass: 0.799, friction: 0.6, detail: "#f4f4f4",
     params: {cover: 0.0034, rings: 4, label_width: 0.62},
     material: {finish: glossy, specular: 0.68, shininess: 0.75},
     detail_material: {finish: matte, specular: 0, shininess: 0.05},
     texture: {pattern: solid, base: "#181818", seed: 340}}
  - {name: ringbinder2, id: 341, set: icwt, category: ringbinder, instance: 2, shape: ringbinder,
     size: [0.292, 0.257, 0.058], mass: 0.551, friction: 0.6, detail: "#f8f4e8",
     params: {cover: 0.0037, rings: 3, label_width: 0.83},
     material: {finish: plastic, specular: 0.33, shininess: 0.3},
     detail_material: {finish: matte, specular: 0, shininess: 0.03},
     texture: {pattern: product, base: "#20a040", secondary: "#c0f0e8", accent: "#181818", text: "INVOICES", seed: 341}}
  - {name: ringbinder3, id: 342, set: icwt, category: ringbinder, instance: 3, shape: ringbinder,
     size: [0.294, 0.255, 0.055], mass: 0.478, friction: 0.6, detail: "#f8f4e8",
     params: {cover: 0.0034, rings: 2, label_width: 0.9},
     material: {finish: matte, specular: 0.04, shininess: 0.07},
     detail_material: {finish: matte, specular: 0.01, shininess: 0.09},
     texture: {pattern: gradient, base: "#f07020", secondary: "#e8d0f0", seed: 342}}
  - {name: ringbinder4, id: 343, set: icwt, category: ringbinder, instance: 4, shape: ringbinder,
     size: [0.295, 0.283, 0.062], mass: 0.592, friction: 0.6, detail: "#fafaf4",
     params: {cover: 0.0033, rings: 2, label_width: 0.53},
     material: {finish: glossy, specular: 0.65, shininess: 0.8},
     detail_material: {finish: matte, specular: 0.1, shininess: 0.05},
     texture: {pattern: product, base: "#d04060", secondary: "#c0f0e8", accent: "#2050c0", text: "FILES", seed: 343}}
  - {name: ringbinder5, id: 344, set: icwt, category: ringbinder, instance: 5, shape: ringbinder,
     size: [0.297, 0.276, 0.071], mass: 0.645, friction: 0.6, detail: "#f8f4e8",
     params: {cover: 0.0038, rings: 3, label_width: 0.87},
     material: {finish: plastic, specular: 0.36, shininess: 0.34},
     detail_material: {finish: matte, specular: 0, shininess: 0.11},
     texture: {pattern: stripes, base: "#e05090", secondary: "#d0f0c0", scale: 12, angle: 45, seed: 344}}
  - {name: ringbinder6, id: 345, set: icwt, category: ringbinder, instance: 6, shape: ringbinder,
     size: [0.305, 0.259, 0.079], mass: 0.686, friction: 0.6, detail: "#fafaf4",
     params: {cover: 0.0039, rings: 2, label_width: 0.8},
     material: {finish: matte, specular: 0.03, shininess: 0.09},
     detail_material: {finish: matte, specular: 0.13, shininess: 0},
     texture: {pattern: solid, base: "#3070e0", seed: 345}}
  - {name: ringbinder7, id: 346, set: icwt, category: ringbinder, instance: 7, shape: ringbinder,
     size: [0.316, 0.277, 0.07], mass: 0.692, friction: 0.6, detail: "#fafaf4",
     params: {cover: 0.004, rings: 4, label_width: 0.68},
     material: {finish: glossy, specular: 0.67, shininess: 0.74},
     detail_material: {finish: matte, specular: 0, shininess: 0.04},
     texture: {pattern: product, base: "#c0d030", secondary: "#c8e8f8", accent: "#d04060", text: "NOTES", seed: 346}}
  - {name: ringbinder8, id: 347, set: icwt, category: ringbinder, instance: 8, shape: ringbinder,
     size: [0.311, 0.264, 0.069], mass: 0.689, friction: 0.6, detail: "#fafaf4",
     params: {cover: 0.0034, rings: 2, label_width: 0.75},
     material: {finish: plastic, specular: 0.35, shininess: 0.35},
     detail_material: {finish: matte, specular: 0.06, shininess: 0},
     texture: {pattern: gradient, base: "#f0c020", secondary: "#e8d0f0", seed: 347}}
  - {name: ringbinder9, id: 348, set: icwt, category: ringbinder, instance: 9, shape: ringbinder,
     size: [0.294, 0.278, 0.048], mass: 0.469, friction: 0.6, detail: "#f4f4f4",
     params: {cover: 0.0037, rings: 4, label_width: 0.61},
     material: {finish: matte, specular: 0.02, shininess: 0},
     detail_material: {finish: matte, specular: 0, shininess: 0},
     texture: {pattern: product, base: "#c82828", secondary: "#c8e8f8", accent: "#3070e0", text: "DRAFTS", seed: 348}}
  - {name: ringbinder10, id: 349, set: icwt, category: ringbinder, instance: 10, shape: ringbinder,
     size: [0.315, 0.286, 0.038], mass: 0.442, friction: 0.6, detail: "#fafaf4",
     params: {cover: 0.004, rings: 3, label_width: 0.81},
     material: {finish: glossy, specular: 0.67, shininess: 0.88},
     detail_material: {finish: matte, specular: 0.11, shininess: 0.11},
     texture: {pattern: stripes, base: "#20a0b0", secondary: "#e0e8f0", scale: 10, angle: 90, seed: 349}}
  # --- part 2, hairbrush: paddle head, cushion, bristles, handle
  - {name: hairbrush1, id: 350, set: icwt, category: hairbrush, instance: 1, shape: hairbrush,
     size: [0.222, 0.057, 0.031], mass: 0.123, friction: 0.8, detail: "#202830",
     params: {head_length: 0.48, handle_width: 0.4, bristle_rows: 8},
     material: {finish: glossy, specular: 0.6, shininess: 0.88},
     texture: {pattern: solid, base: "#e0d8c8", seed: 350}}
  - {name: hairbrush2, id: 351, set: icwt, category: hairbrush, instance: 2, shape: hairbrush,
     size: [0.243, 0.05, 0.039], mass: 0.09, friction: 0.8, detail: "#302018",
     params: {head_length: 0.4, handle_width: 0.48, bristle_rows: 5},
     material: {finish: plastic, specular: 0.29, shininess: 0.24},
     texture: {pattern: gradient, base: "#a06030", secondary: "#f4f4f4", seed: 351}}
  - {name: hairbrush3, id: 352, set: icwt, category: hairbrush, instance: 3, shape: hairbrush,
     size: [0.181, 0.063, 0.037], mass: 0.134, friction: 0.8, detail: "#181818",
     params: {head_length: 0.48, handle_width: 0.5, bristle_rows: 4},
     material: {finish: metal, specular: 0.98, shininess: 0.83},
     texture: {pattern: stripes, base: "#8040a0", secondary: "#f4f4f4", scale: 5, angle: 45, seed: 352}}
  - {name: hairbrush4, id: 353, set: icwt, category: hairbrush, instance: 4, shape: hairbrush,
     size: [0.21, 0.072, 0.032], mass: 0.056, friction: 0.8, detail: "#3a1a1a",
     params: {head_length: 0.44, handle_width: 0.54, bristle_rows: 6},
     material: {finish: glossy, specular: 0.63, shininess: 0.86},
     texture: {pattern: noise, base: "#181818", secondary: "#c0f0e8", scale: 5, seed: 353}}
  - {name: hairbrush5, id: 354, set: icwt, category: hairbrush, instance: 5, shape: hairbrush,
     size: [0.209, 0.068, 0.042], mass: 0.117, friction: 0.8, detail: "#1c2c4c",
     params: {head_length: 0.46, handle_width: 0.37, bristle_rows: 6},
     material: {finish: plastic, specular: 0.35, shininess: 0.37},
     texture: {pattern: product, base: "#2050c0", secondary: "#d0f0c0", accent: "#181818", text: "SHINE", seed: 354}}
  - {name: hairbrush6, id: 355, set: icwt, category: hairbrush, instance: 6, shape: hairbrush,
     size: [0.18, 0.076, 0.039], mass: 0.105, friction: 0.8, detail: "#101820",
     params: {head_length: 0.36, handle_width: 0.35, bristle_rows: 4},
     material: {finish: metal, specular: 1, shininess: 0.95},
     texture: {pattern: solid, base: "#d04060", seed: 355}}
  - {name: hairbrush7, id: 356, set: icwt, category: hairbrush, instance: 7, shape: hairbrush,
     size: [0.247, 0.069, 0.034], mass: 0.089, friction: 0.8, detail: "#f0f0f0",
     params: {head_length: 0.39, handle_width: 0.45, bristle_rows: 6},
     material: {finish: glossy, specular: 0.64, shininess: 0.82},
     texture: {pattern: gradient, base: "#20a040", secondary: "#e8d0f0", seed: 356}}
  - {name: hairbrush8, id: 357, set: icwt, category: hairbrush, instance: 8, shape: hairbrush,
     size: [0.23, 0.053, 0.038], mass: 0.053, friction: 0.8, detail: "#302018",
     params: {head_length: 0.48, handle_width: 0.35, bristle_rows: 4},
     material: {finish: plastic, specular: 0.25, shininess: 0.24},
     texture: {pattern: stripes, base: "#f07020", secondary: "#d0f0c0", scale: 12, angle: 0, seed: 357}}
  - {name: hairbrush9, id: 358, set: icwt, category: hairbrush, instance: 9, shape: hairbrush,
     size: [0.221, 0.07, 0.035], mass: 0.075, friction: 0.8, detail: "#1c2c4c",
     params: {head_length: 0.5, handle_width: 0.47, bristle_rows: 6},
     material: {finish: metal, specular: 0.93, shininess: 0.85},
     texture: {pattern: noise, base: "#c0d030", secondary: "#d0f0c0", scale: 12, seed: 358}}
  - {name: hairbrush10, id: 359, set: icwt, category: hairbrush, instance: 10, shape: hairbrush,
     size: [0.248, 0.068, 0.04], mass: 0.125, friction: 0.8, detail: "#f0f0f0",
     params: {head_length: 0.37, handle_width: 0.4, bristle_rows: 7},
     material: {finish: glossy, specular: 0.57, shininess: 0.76},
     texture: {pattern: product, base: "#f0c020", secondary: "#e0e8f0", accent: "#e05090", text: "SHINE", seed: 359}}
  # --- part 2, hairclip: claw clip: arched teeth of two jaws, bar and hinge
  - {name: hairclip1, id: 360, set: icwt, category: hairclip, instance: 1, shape: hairclip,
     size: [0.099, 0.039, 0.025], mass: 0.032, friction: 0.8, detail: "#f0f0f0",
     params: {teeth: 6, arch: 0.9},
     material: {finish: glossy, specular: 0.55, shininess: 0.87},
     texture: {pattern: solid, base: "#e05090", seed: 360}}
  - {name: hairclip2, id: 361, set: icwt, category: hairclip, instance: 2, shape: hairclip,
     size: [0.116, 0.046, 0.037], mass: 0.031, friction: 0.8, detail: "#f07020",
     params: {teeth: 7, arch: 0.89},
     material: {finish: plastic, specular: 0.29, shininess: 0.28},
     texture: {pattern: noise, base: "#8040a0", secondary: "#d0f0c0", scale: 5, seed: 361}}
  - {name: hairclip3, id: 362, set: icwt, category: hairclip, instance: 3, shape: hairclip,
     size: [0.085, 0.045, 0.037], mass: 0.033, friction: 0.8, detail: "#101820",
     params: {teeth: 7, arch: 0.86},
     material: {finish: glossy, specular: 0.53, shininess: 0.77},
     texture: {pattern: dots, base: "#a06030", secondary: "#f8c8d0", accent: "#8040a0", scale: 12, seed: 362}}
  - {name: hairclip4, id: 363, set: icwt, category: hairclip, instance: 4, shape: hairclip,
     size: [0.09, 0.043, 0.025], mass: 0.013, friction: 0.8, detail: "#d04060",
     params: {teeth: 7, arch: 0.77},
     material: {finish: plastic, specular: 0.22, shininess: 0.32},
     texture: {pattern: gradient, base: "#f0f0f0", secondary: "#f4f4f4", seed: 363}}
  - {name: hairclip5, id: 364, set: icwt, category: hairclip, instance: 5, shape: hairclip,
     size: [0.089, 0.042, 0.032], mass: 0.035, friction: 0.8, detail: "#c0d030",
     params: {teeth: 7, arch: 0.77},
     material: {finish: glossy, specular: 0.57, shininess: 0.72},
     texture: {pattern: solid, base: "#2050c0", seed: 364}}
  - {name: hairclip6, id: 365, set: icwt, category: hairclip, instance: 6, shape: hairclip,
     size: [0.106, 0.039, 0.036], mass: 0.012, friction: 0.8, detail: "#f07020",
     params: {teeth: 7, arch: 0.8},
     material: {finish: plastic, specular: 0.23, shininess: 0.25},
     texture: {pattern: solid, base: "#c82828", seed: 365}}
  - {name: hairclip7, id: 366, set: icwt, category: hairclip, instance: 7, shape: hairclip,
     size: [0.088, 0.035, 0.036], mass: 0.011, friction: 0.8, detail: "#20a040",
     params: {teeth: 4, arch: 0.9},
     material: {finish: glossy, specular: 0.53, shininess: 0.83},
     texture: {pattern: noise, base: "#f0c020", secondary: "#f8e0c0", scale: 5, seed: 366}}
  - {name: hairclip8, id: 367, set: icwt, category: hairclip, instance: 8, shape: hairclip,
     size: [0.098, 0.04, 0.035], mass: 0.026, friction: 0.8, detail: "#20a040",
     params: {teeth: 4, arch: 0.84},
     material: {finish: plastic, specular: 0.25, shininess: 0.34},
     texture: {pattern: dots, base: "#181818", secondary: "#203020", accent: "#f0c020", scale: 12, seed: 367}}
  - {name: hairclip9, id: 368, set: icwt, category: hairclip, instance: 9, shape: hairclip,
     size: [0.099, 0.04, 0.038], mass: 0.031, friction: 0.8, detail: "#f0f0f0",
     params: {teeth: 5, arch: 0.85},
     material: {finish: glossy, specular: 0.54, shininess: 0.72},
     texture: {pattern: gradient, base: "#d8b070", secondary: "#c0f0e8", seed: 368}}
  - {name: hairclip10, id: 369, set: icwt, category: hairclip, instance: 10, shape: hairclip,
     size: [0.09, 0.045, 0.028], mass: 0.028, friction: 0.8, detail: "#203020",
     params: {teeth: 7, arch: 0.64},
     material: {finish: plastic, specular: 0.36, shininess: 0.27},
     texture: {pattern: solid, base: "#20a0b0", seed: 369}}
  # --- part 2, perfume: flat glass flacon, metal collar, cap (cylinder, ball or cube)
  - {name: perfume1, id: 370, set: icwt, category: perfume, instance: 1, shape: perfume,
     size: [0.039, 0.073, 0.119], mass: 0.217, friction: 0.5, detail: "#c0a080",
     params: {cap_height: 0.22, cap_style: 1, corner: 0.09},
     material: {finish: glass, specular: 0.87, shininess: 0.93, alpha: 0.73},
     detail_material: {finish: glossy, specular: 0.54, shininess: 0.72},
     texture: {pattern: product, base: "#f0b0b0", secondary: "#c0a080", accent: "#181818", text: "NOIR", seed: 370}}
  - {name: perfume2, id: 371, set: icwt, category: perfume, instance: 2, shape: perfume,
     size: [0.037, 0.051, 0.108], mass: 0.13, friction: 0.5, detail: "#202830",
     params: {cap_height: 0.22, cap_style: 0, corner: 0.14},
     material: {finish: glass, specular: 0.96, shininess: 0.97, alpha: 0.77},
     detail_material: {finish: glossy, specular: 0.58, shininess: 0.87},
     texture: {pattern: gradient, base: "#d0e4ec", secondary: "#c0a080", seed: 371}}
  - {name: perfume3, id: 372, set: icwt, category: perfume, instance: 3, shape: perfume,
     size: [0.033, 0.055, 0.109], mass: 0.187, friction: 0.5, detail: "#e0d8c8",
     params: {cap_height: 0.28, cap_style: 1, corner: 0.15},
     material: {finish: glass, specular: 0.95, shininess: 1, alpha: 0.58},
     detail_material: {finish: glossy, specular: 0.56, shininess: 0.87},
     texture: {pattern: product, base: "#f8e0a0", secondary: "#e0a0c0", accent: "#c82828", text: "MUSC", seed: 372}}
  - {name: perfume4, id: 373, set: icwt, category: perfume, instance: 4, shape: perfume,
     size: [0.036, 0.061, 0.093], mass: 0.256, friction: 0.5, detail: "#181818",
     params: {cap_height: 0.28, cap_style: 1, corner: 0.29},
     material: {finish: glass, specular: 0.85, shininess: 0.92, alpha: 0.72},
     detail_material: {finish: metal, specular: 1, shininess: 0.85},
     texture: {pattern: solid, base: "#e4ecdf", seed: 373}}
  - {name: perfume5, id: 374, set: icwt, category: perfume, instance: 5, shape: perfume,
     size: [0.036, 0.051, 0.101], mass: 0.151, friction: 0.5, detail: "#c8c8cc",
     params: {cap_height: 0.26, cap_style: 2, corner: 0.21},
     material: {finish: glass, specular: 0.83, shininess: 0.95, alpha: 0.73},
     detail_material: {finish: glossy, specular: 0.62, shininess: 0.76},
     texture: {pattern: product, base: "#f0c8d8", secondary: "#f0f0f0", accent: "#8040a0", text: "EAU", seed: 374}}
  - {name: perfume6, id: 375, set: icwt, category: perfume, instance: 6, shape: perfume,
     size: [0.042, 0.053, 0.114], mass: 0.193, friction: 0.5, detail: "#101820",
     params: {cap_height: 0.24, cap_style: 0, corner: 0.25},
     material: {finish: glass, specular: 0.95, shininess: 0.92, alpha: 0.68},
     detail_material: {finish: glossy, specular: 0.59, shininess: 0.87},
     texture: {pattern: product, base: "#f0d0b0", secondary: "#c0a080", accent: "#181818", text: "IRIS", seed: 375}}
  - {name: perfume7, id: 376, set: icwt, category: perfume, instance: 7, shape: perfume,
     size: [0.044, 0.064, 0.14], mass: 0.167, friction: 0.5, detail: "#101820",
     params: {cap_height: 0.28, cap_style: 2, corner: 0.25},
     material: {finish: glass, specular: 0.87, shininess: 0.93, alpha: 0.61},
     detail_material: {finish: metal, specular: 1, shininess: 0.91},
     texture: {pattern: gradient, base: "#dfe9ee", secondary: "#c0a080", seed: 376}}
  - {name: perfume8, id: 377, set: icwt, category: perfume, instance: 8, shape: perfume,
     size: [0.038, 0.056, 0.105], mass: 0.126, friction: 0.5, detail: "#d8b070",
     params: {cap_height: 0.22, cap_style: 2, corner: 0.34},
     material: {finish: glass, specular: 0.97, shininess: 0.91, alpha: 0.78},
     detail_material: {finish: glossy, specular: 0.53, shininess: 0.8},
     texture: {pattern: product, base: "#e0c0f0", secondary: "#c0a080", accent: "#181818", text: "FLEUR", seed: 377}}
  - {name: perfume9, id: 378, set: icwt, category: perfume, instance: 9, shape: perfume,
     size: [0.036, 0.066, 0.094], mass: 0.194, friction: 0.5, detail: "#d8b070",
     params: {cap_height: 0.27, cap_style: 2, corner: 0.22},
     material: {finish: glass, specular: 0.92, shininess: 0.95, alpha: 0.57},
     detail_material: {finish: metal, specular: 0.96, shininess: 0.93},
     texture: {pattern: solid, base: "#e8f0f0", seed: 378}}
  - {name: perfume10, id: 379, set: icwt, category: perfume, instance: 10, shape: perfume,
     size: [0.034, 0.065, 0.105], mass: 0.173, friction: 0.5, detail: "#e8e8ec",
     params: {cap_height: 0.19, cap_style: 2, corner: 0.26},
     material: {finish: glass, specular: 0.95, shininess: 0.88, alpha: 0.57},
     detail_material: {finish: metal, specular: 1, shininess: 0.82},
     texture: {pattern: product, base: "#c0e0f0", secondary: "#d8b070", accent: "#181818", text: "VELOURS", seed: 379}}
  # --- part 2, sunglasses: folded: rims, tinted lenses, bridge, temples, hinges
  - {name: sunglasses1, id: 380, set: icwt, category: sunglasses, instance: 1, shape: sunglasses,
     size: [0.055, 0.15, 0.044], mass: 0.029, friction: 0.7,
     params: {bridge: 0.11, lens_round: 0.11},
     material: {finish: glossy, specular: 0.55, shininess: 0.82},
     texture: {pattern: gradient, base: "#2c2c2c", secondary: "#304060", seed: 380}}
  - {name: sunglasses2, id: 381, set: icwt, category: sunglasses, instance: 2, shape: sunglasses,
     size: [0.057, 0.142, 0.041], mass: 0.024, friction: 0.7,
     params: {bridge: 0.13, lens_round: 0.46},
     material: {finish: metal, specular: 1, shininess: 0.92},
     texture: {pattern: solid, base: "#3a1a1a", seed: 381}}
  - {name: sunglasses3, id: 382, set: icwt, category: sunglasses, instance: 3, shape: sunglasses,
     size: [0.045, 0.144, 0.046], mass: 0.027, friction: 0.7,
     params: {bridge: 0.15, lens_round: 0.55},
     material: {finish: plastic, specular: 0.29, shininess: 0.28},
     texture: {pattern: noise, base: "#a06030", secondary: "#505020", scale: 12, seed: 382}}
  - {name: sunglasses4, id: 383, set: icwt, category: sunglasses, instance: 4, shape: sunglasses,
     size: [0.055, 0.147, 0.047], mass: 0.032, friction: 0.7,
     params: {bridge: 0.16, lens_round: 0.87},
     material: {finish: glossy, specular: 0.53, shininess: 0.85},
     texture: {pattern: gradient, base: "#302018", secondary: "#603018", seed: 383}}
  - {name: sunglasses5, id: 384, set: icwt, category: sunglasses, instance: 5, shape: sunglasses,
     size: [0.052, 0.132, 0.043], mass: 0.041, friction: 0.7,
     params: {bridge: 0.11, lens_round: 0.69},
     material: {finish: metal, specular: 0.97, shininess: 0.89},
     texture: {pattern: solid, base: "#202830", seed: 384}}
  - {name: sunglasses6, id: 385, set: icwt, category: sunglasses, instance: 6, shape: sunglasses,
     size: [0.06, 0.142, 0.04], mass: 0.022, friction: 0.7,
     params: {bridge: 0.09, lens_round: 0.16},
     material: {finish: plastic, specular: 0.29, shininess: 0.26},
     texture: {pattern: gradient, base: "#101820", secondary: "#505020", seed: 385}}
  - {name: sunglasses7, id: 386, set: icwt, category: sunglasses, instance: 7, shape: sunglasses,
     size: [0.047, 0.133, 0.039], mass: 0.036, friction: 0.7,
     params: {bridge: 0.08, lens_round: 0.14},
     material: {finish: glossy, specular: 0.56, shininess: 0.79},
     texture: {pattern: solid, base: "#181818", seed: 386}}
  - {name: sunglasses8, id: 387, set: icwt, category: sunglasses, instance: 8, shape: sunglasses,
     size: [0.04, 0.146, 0.038], mass: 0.027, friction: 0.7,
     params: {bridge: 0.12, lens_round: 0.2},
     material: {finish: metal, specular: 0.97, shininess: 0.97},
     texture: {pattern: noise, base: "#203020", secondary: "#505020", scale: 8, seed: 387}}
  - {name: sunglasses9, id: 388, set: icwt, category: sunglasses, instance: 9, shape: sunglasses,
     size: [0.046, 0.137, 0.043], mass: 0.041, friction: 0.7,
     params: {bridge: 0.13, lens_round: 0.37},
     material: {finish: plastic, specular: 0.25, shininess: 0.37},
     texture: {pattern: gradient, base: "#1c2c4c", secondary: "#304060", seed: 388}}
  - {name: sunglasses10, id: 389, set: icwt, category: sunglasses, instance: 10, shape: sunglasses,
     size: [0.048, 0.149, 0.049], mass: 0.022, friction: 0.7,
     params: {bridge: 0.12, lens_round: 0.33},
     material: {finish: glossy, specular: 0.62, shininess: 0.76},
     texture: {pattern: solid, base: "#c82828", seed: 389}}
  # --- part 2, wallet: leather body, fold, flap and snap
  - {name: wallet1, id: 390, set: icwt, category: wallet, instance: 1, shape: wallet,
     size: [0.115, 0.095, 0.021], mass: 0.076, friction: 0.8, detail: "#201818",
     params: {flap: 0.1, corner: 0.05},
     material: {finish: matte, specular: 0, shininess: 0.01},
     detail_material: {finish: matte, specular: 0.1, shininess: 0.12},
     texture: {pattern: noise, base: "#303848", secondary: "#201810", scale: 5, seed: 390}}
  - {name: wallet2, id: 391, set: icwt, category: wallet, instance: 2, shape: wallet,
     size: [0.103, 0.099, 0.022], mass: 0.146, friction: 0.8, detail: "#c09060",
     params: {flap: 0.46, corner: 0.12},
     material: {finish: plastic, specular: 0.24, shininess: 0.32},
     detail_material: {finish: plastic, specular: 0.37, shininess: 0.3},
     texture: {pattern: solid, base: "#602040", seed: 391}}
  - {name: wallet3, id: 392, set: icwt, category: wallet, instance: 3, shape: wallet,
     size: [0.12, 0.092, 0.012], mass: 0.068, friction: 0.8, detail: "#284030",
     params: {flap: 0.47, corner: 0.05},
     material: {finish: matte, specular: 0.03, shininess: 0.06},
     detail_material: {finish: matte, specular: 0, shininess: 0.06},
     texture: {pattern: stripes, base: "#c09060", secondary: "#101010", scale: 16, angle: 45, seed: 392}}
  - {name: wallet4, id: 393, set: icwt, category: wallet, instance: 4, shape: wallet,
     size: [0.099, 0.084, 0.015], mass: 0.147, friction: 0.8, detail: "#201818",
     params: {flap: 0.04, corner: 0.17},
     material: {finish: plastic, specular: 0.35, shininess: 0.29},
     detail_material: {finish: matte, specular: 0, shininess: 0.1},
     texture: {pattern: noise, base: "#284030", secondary: "#804020", scale: 16, seed: 393}}
  - {name: wallet5, id: 394, set: icwt, category: wallet, instance: 5, shape: wallet,
     size: [0.105, 0.096, 0.02], mass: 0.089, friction: 0.8, detail: "#c09060",
     params: {flap: 0.34, corner: 0.04},
     material: {finish: matte, specular: 0, shininess: 0},
     detail_material: {finish: matte, specular: 0.03, shininess: 0.03},
     texture: {pattern: product, base: "#7a4a28", secondary: "#804020", accent: "#c0d030", text: "MILO", seed: 394}}
  - {name: wallet6, id: 395, set: icwt, category: wallet, instance: 6, shape: wallet,
     size: [0.115, 0.082, 0.018], mass: 0.103, friction: 0.8, detail: "#284030",
     params: {flap: 0.32, corner: 0.13},
     material: {finish: plastic, specular: 0.27, shininess: 0.37},
     detail_material: {finish: matte, specular: 0.12, shininess: 0.01},
     texture: {pattern: noise, base: "#3a2a20", secondary: "#e0c090", scale: 8, seed: 395}}
  - {name: wallet7, id: 396, set: icwt, category: wallet, instance: 7, shape: wallet,
     size: [0.115, 0.078, 0.013], mass: 0.143, friction: 0.8, detail: "#7a4a28",
     params: {flap: 0.15, corner: 0.07},
     material: {finish: matte, specular: 0.1, shininess: 0.03},
     detail_material: {finish: plastic, specular: 0.28, shininess: 0.24},
     texture: {pattern: solid, base: "#5a3018", seed: 396}}
  - {name: wallet8, id: 397, set: icwt, category: wallet, instance: 8, shape: wallet,
     size: [0.101, 0.089, 0.023], mass: 0.092, friction: 0.8, detail: "#c09060",
     params: {flap: 0.37, corner: 0.12},
     material: {finish: plastic, specular: 0.3, shininess: 0.22},
     detail_material: {finish: plastic, specular: 0.25, shininess: 0.32},
     texture: {pattern: stripes, base: "#a07050", secondary: "#e0c090", scale: 4, angle: 0, seed: 397}}
  - {name: wallet9, id: 398, set: icwt, category: wallet, instance: 9, shape: wallet,
     size: [0.101, 0.081, 0.022], mass: 0.1, friction: 0.8, detail: "#7a4a28",
     params: {flap: 0, corner: 0.18},
     material: {finish: matte, specular: 0.07, shininess: 0.09},
     detail_material: {finish: plastic, specular: 0.31, shininess: 0.33},
     texture: {pattern: noise, base: "#201818", secondary: "#804020", scale: 4, seed: 398}}
  - {name: wallet10, id: 399, set: icwt, category: wallet, instance: 10, shape: wallet,
     size: [0.1, 0.079, 0.022], mass: 0.119, friction: 0.8, detail: "#303848",
     params: {flap: 0.11, corner: 0.15},
     material: {finish: plastic, specular: 0.34, shininess: 0.33},
     detail_material: {finish: plastic, specular: 0.24, shininess: 0.33},
     texture: {pattern: product, base: "#8a2020", secondary: "#201810", accent: "#f0f0f0", text: "VERA", seed: 399}}
  # --- part 3, flower: lying stem with leaves, a bloom facing up: petals around a heart
  - {name: flower1, id: 400, set: icwt, category: flower, instance: 1, shape: flower,
     size: [0.151, 0.1, 0.04], mass: 0.058, friction: 1, detail: "#40802a",
     params: {petals: 10, heart: 0.36, leaves: 1},
     material: {finish: matte, specular: 0.01, shininess: 0.02},
     detail_material: {finish: matte, specular: 0.02, shininess: 0},
     texture: {pattern: noise, base: "#f07020", secondary: "#f0f0f0", scale: 16, seed: 400}}
  - {name: flower2, id: 401, set: icwt, category: flower, instance: 2, shape: flower,
     size: [0.182, 0.106, 0.043], mass: 0.027, friction: 1, detail: "#2c6a3c",
     params: {petals: 9, heart: 0.26, leaves: 2},
     material: {finish: plastic, specular: 0.25, shininess: 0.28},
     detail_material: {finish: matte, specular: 0.04, shininess: 0},
     texture: {pattern: gradient, base: "#e060a0", secondary: "#f0f0f0", seed: 401}}
  - {name: flower3, id: 402, set: icwt, category: flower, instance: 3, shape: flower,
     size: [0.206, 0.09, 0.032], mass: 0.041, friction: 1, detail: "#2c6a3c",
     params: {petals: 6, heart: 0.28, leaves: 1},
     material: {finish: matte, specular: 0.01, shininess: 0.03},
     detail_material: {finish: matte, specular: 0.12, shininess: 0.07},
     texture: {pattern: solid, base: "#8040c0", seed: 402}}
  - {name: flower4, id: 403, set: icwt, category: flower, instance: 4, shape: flower,
     size: [0.16, 0.096, 0.033], mass: 0.033, friction: 1, detail: "#509040",
     params: {petals: 8, heart: 0.36, leaves: 2},
     material: {finish: plastic, specular: 0.37, shininess: 0.31},
     detail_material: {finish: matte, specular: 0.02, shininess: 0.04},
     texture: {pattern: dots, base: "#4060e0", secondary: "#f8d0e0", accent: "#2050c0", scale: 12, seed: 403}}
  - {name: flower5, id: 404, set: icwt, category: flower, instance: 5, shape: flower,
     size: [0.165, 0.076, 0.029], mass: 0.03, friction: 1, detail: "#509040",
     params: {petals: 9, heart: 0.35, leaves: 2},
     material: {finish: matte, specular: 0, shininess: 0.01},
     detail_material: {finish: matte, specular: 0.11, shininess: 0.12},
     texture: {pattern: noise, base: "#e02040", secondary: "#f8d0e0", scale: 12, seed: 404}}
  - {name: flower6, id: 405, set: icwt, category: flower, instance: 6, shape: flower,
     size: [0.142, 0.085, 0.04], mass: 0.036, friction: 1, detail: "#509040",
     params: {petals: 6, heart: 0.25, leaves: 2},
     material: {finish: plastic, specular: 0.22, shininess: 0.31},
     detail_material: {finish: matte, specular: 0.12, shininess: 0.07},
     texture: {pattern: noise, base: "#f0d020", secondary: "#c01830", scale: 8, seed: 405}}
  - {name: flower7, id: 406, set: icwt, category: flower, instance: 7, shape: flower,
     size: [0.207, 0.082, 0.035], mass: 0.018, friction: 1, detail: "#285a28",
     params: {petals: 5, heart: 0.43, leaves: 1},
     material: {finish: matte, specular: 0.02, shininess: 0.05},
     detail_material: {finish: matte, specular: 0, shininess: 0},
     texture: {pattern: gradient, base: "#c01830", secondary: "#f0f0f0", seed: 406}}
  - {name: flower8, id: 407, set: icwt, category: flower, instance: 8, shape: flower,
     size: [0.185, 0.079, 0.027], mass: 0.022, friction: 1, detail: "#307030",
     params: {petals: 9, heart: 0.27, leaves: 1},
     material: {finish: plastic, specular: 0.31, shininess: 0.26},
     detail_material: {finish: matte, specular: 0.05, shininess: 0.08},
     texture: {pattern: solid, base: "#f8f8f8", seed: 407}}
  - {name: flower9, id: 408, set: icwt, category: flower, instance: 9, shape: flower,
     size: [0.154, 0.109, 0.039], mass: 0.055, friction: 1, detail: "#40802a",
     params: {petals: 8, heart: 0.29, leaves: 3},
     material: {finish: matte, specular: 0.09, shininess: 0.04},
     detail_material: {finish: matte, specular: 0.03, shininess: 0.13},
     texture: {pattern: dots, base: "#f0a0b0", secondary: "#f0f0f0", accent: "#f07020", scale: 10, seed: 408}}
  - {name: flower10, id: 409, set: icwt, category: flower, instance: 10, shape: flower,
     size: [0.185, 0.097, 0.04], mass: 0.019, friction: 1, detail: "#2c6a3c",
     params: {petals: 6, heart: 0.28, leaves: 2},
     material: {finish: plastic, specular: 0.37, shininess: 0.28},
     detail_material: {finish: matte, specular: 0.12, shininess: 0.12},
     texture: {pattern: noise, base: "#f8e070", secondary: "#c01830", scale: 5, seed: 409}}
  # --- part 3, glass: see-through hollow tapered cylinder with a thick base
  - {name: glass1, id: 410, set: icwt, category: glass, instance: 1, shape: glass,
     size: [0.065, 0.065, 0.109], mass: 0.184, friction: 0.5,
     params: {taper: 0.08, wall: 0.0024, base: 0.12},
     material: {finish: glass, specular: 0.85, shininess: 1, alpha: 0.41},
     texture: {pattern: gradient, base: "#d8e8e0", secondary: "#ffffff", seed: 410}}
  - {name: glass2, id: 411, set: icwt, category: glass, instance: 2, shape: glass,
     size: [0.078, 0.078, 0.146], mass: 0.266, friction: 0.5,
     params: {taper: 0.06, wall: 0.0026, base: 0.05},
     material: {finish: glass, specular: 0.85, shininess: 1, alpha: 0.3},
     texture: {pattern: gradient, base: "#d0e4ec", secondary: "#f8fcff", seed: 411}}
  - {name: glass3, id: 412, set: icwt, category: glass, instance: 3, shape: glass,
     size: [0.079, 0.079, 0.104], mass: 0.266, friction: 0.5,
     params: {taper: 0.02, wall: 0.0023, base: 0.08},
     material: {finish: glass, specular: 0.89, shininess: 0.99, alpha: 0.37},
     texture: {pattern: stripes, base: "#e8f0f0", secondary: "#ffffff", scale: 10, angle: 0, seed: 412}}
  - {name: glass4, id: 413, set: icwt, category: glass, instance: 4, shape: glass,
     size: [0.077, 0.077, 0.104], mass: 0.187, friction: 0.5,
     params: {taper: 0.18, wall: 0.0024, base: 0.07},
     material: {finish: glass, specular: 0.84, shininess: 1, alpha: 0.4},
     texture: {pattern: solid, base: "#e8e0ec", seed: 413}}
  - {name: glass5, id: 414, set: icwt, category: glass, instance: 5, shape: glass,
     size: [0.063, 0.063, 0.142], mass: 0.181, friction: 0.5,
     params: {taper: 0.22, wall: 0.0025, base: 0.12},
     material: {finish: glass, specular: 0.93, shininess: 0.89, alpha: 0.27},
     texture: {pattern: noise, base: "#f0f0e8", secondary: "#b8d0dc", scale: 4, seed: 414}}
  - {name: glass6, id: 415, set: icwt, category: glass, instance: 6, shape: glass,
     size: [0.066, 0.066, 0.132], mass: 0.304, friction: 0.5,
     params: {taper: 0.24, wall: 0.0029, base: 0.15},
     material: {finish: glass, specular: 0.83, shininess: 0.99, alpha: 0.26},
     texture: {pattern: gradient, base: "#e4ecdf", secondary: "#e8f4f0", seed: 415}}
  - {name: glass7, id: 416, set: icwt, category: glass, instance: 7, shape: glass,
     size: [0.064, 0.064, 0.101], mass: 0.24, friction: 0.5,
     params: {taper: 0.24, wall: 0.0039, base: 0.06},
     material: {finish: glass, specular: 0.85, shininess: 0.88, alpha: 0.27},
     texture: {pattern: gradient, base: "#eef2f6", secondary: "#c0d8e4", seed: 416}}
  - {name: glass8, id: 417, set: icwt, category: glass, instance: 8, shape: glass,
     size: [0.077, 0.077, 0.088], mass: 0.154, friction: 0.5,
     params: {taper: 0.07, wall: 0.0038, base: 0.1},
     material: {finish: glass, specular: 0.95, shininess: 0.97, alpha: 0.28},
     texture: {pattern: stripes, base: "#dfe9ee", secondary: "#b8d0dc", scale: 3, angle: 0, seed: 417}}
  - {name: glass9, id: 418, set: icwt, category: glass, instance: 9, shape: glass,
     size: [0.083, 0.083, 0.116], mass: 0.294, friction: 0.5,
     params: {taper: 0.09, wall: 0.002, base: 0.08},
     material: {finish: glass, specular: 0.9, shininess: 1, alpha: 0.33},
     texture: {pattern: solid, base: "#d4e0e8", seed: 418}}
  - {name: glass10, id: 419, set: icwt, category: glass, instance: 10, shape: glass,
     size: [0.076, 0.076, 0.104], mass: 0.203, friction: 0.5,
     params: {taper: 0.12, wall: 0.003, base: 0.11},
     material: {finish: glass, specular: 0.9, shininess: 0.92, alpha: 0.41},
     texture: {pattern: noise, base: "#dce8f4", secondary: "#b8d0dc", scale: 4, seed: 419}}
  # --- part 3, mug: tapered cup with a cavity and a handle
  - {name: mug1, id: 420, set: icwt, category: mug, instance: 1, shape: mug,
     size: [0.116, 0.088, 0.093], mass: 0.394, friction: 0.8, detail: "#181818",
     params: {wall: 0.0044, handle_radius: 0.0065, taper: 0.02},
     material: {finish: glossy, specular: 0.64, shininess: 0.78},
     detail_material: {finish: glossy, specular: 0.68, shininess: 0.82},
     texture: {pattern: solid, base: "#d04060", seed: 420}}
  - {name: mug2, id: 421, set: icwt, category: mug, instance: 2, shape: mug,
     size: [0.109, 0.083, 0.097], mass: 0.382, friction: 0.8, detail: "#c0d030",
     params: {wall: 0.0042, handle_radius: 0.0054, taper: 0.12},
     material: {finish: glossy, specular: 0.56, shininess: 0.85},
     detail_material: {finish: glossy, specular: 0.54, shininess: 0.81},
     texture: {pattern: product, base: "#2050c0", secondary: "#f0e0a0", accent: "#20a0b0", text: "MONDAY", seed: 421}}
  - {name: mug3, id: 422, set: icwt, category: mug, instance: 3, shape: mug,
     size: [0.118, 0.088, 0.098], mass: 0.305, friction: 0.8, detail: "#f0f0f0",
     params: {wall: 0.0043, handle_radius: 0.0059, taper: 0.02},
     material: {finish: matte, specular: 0.08, shininess: 0.02},
     detail_material: {finish: glossy, specular: 0.55, shininess: 0.83},
     texture: {pattern: dots, base: "#8040a0", secondary: "#f8e0c0", accent: "#20a0b0", scale: 10, seed: 422}}
  - {name: mug4, id: 423, set: icwt, category: mug, instance: 4, shape: mug,
     size: [0.113, 0.085, 0.094], mass: 0.409, friction: 0.8, detail: "#20a040",
     params: {wall: 0.0059, handle_radius: 0.0057, taper: 0.08},
     material: {finish: glossy, specular: 0.63, shininess: 0.85},
     detail_material: {finish: glossy, specular: 0.68, shininess: 0.82},
     texture: {pattern: stripes, base: "#f07020", secondary: "#f8e0c0", scale: 12, angle: 45, seed: 423}}
  - {name: mug5, id: 424, set: icwt, category: mug, instance: 5, shape: mug,
     size: [0.116, 0.085, 0.098], mass: 0.277, friction: 0.8, detail: "#f07020",
     params: {wall: 0.0053, handle_radius: 0.0066, taper: 0.01},
     material: {finish: glossy, specular: 0.61, shininess: 0.75},
     detail_material: {finish: glossy, specular: 0.62, shininess: 0.73},
     texture: {pattern: product, base: "#f0f0f0", secondary: "#c0f0e8", accent: "#3070e0", text: "CHAI", seed: 424}}
  - {name: mug6, id: 425, set: icwt, category: mug, instance: 6, shape: mug,
     size: [0.108, 0.081, 0.086], mass: 0.388, friction: 0.8, detail: "#20a040",
     params: {wall: 0.0051, handle_radius: 0.0059, taper: 0},
     material: {finish: matte, specular: 0.07, shininess: 0},
     detail_material: {finish: glossy, specular: 0.62, shininess: 0.73},
     texture: {pattern: solid, base: "#3070e0", seed: 425}}
  - {name: mug7, id: 426, set: icwt, category: mug, instance: 7, shape: mug,
     size: [0.121, 0.09, 0.099], mass: 0.294, friction: 0.8, detail: "#3070e0",
     params: {wall: 0.0045, handle_radius: 0.0056, taper: 0.09},
     material: {finish: glossy, specular: 0.57, shininess: 0.79},
     detail_material: {finish: glossy, specular: 0.53, shininess: 0.83},
     texture: {pattern: product, base: "#a06030", secondary: "#c8e8f8", accent: "#d04060", text: "ROAST", seed: 426}}
  - {name: mug8, id: 427, set: icwt, category: mug, instance: 8, shape: mug,
     size: [0.1, 0.075, 0.103], mass: 0.255, friction: 0.8, detail: "#181818",
     params: {wall: 0.0057, handle_radius: 0.0066, taper: 0.13},
     material: {finish: glossy, specular: 0.54, shininess: 0.77},
     detail_material: {finish: glossy, specular: 0.65, shininess: 0.81},
     texture: {pattern: dots, base: "#f0c020", secondary: "#e8d0f0", accent: "#2050c0", scale: 8, seed: 427}}
  - {name: mug9, id: 428, set: icwt, category: mug, instance: 9, shape: mug,
     size: [0.122, 0.089, 0.096], mass: 0.366, friction: 0.8, detail: "#c82828",
     params: {wall: 0.005, handle_radius: 0.0057, taper: 0.01},
     material: {finish: matte, specular: 0, shininess: 0.05},
     detail_material: {finish: glossy, specular: 0.66, shininess: 0.79},
     texture: {pattern: stripes, base: "#20a040", secondary: "#e8d0f0", scale: 16, angle: 45, seed: 428}}
  - {name: mug10, id: 429, set: icwt, category: mug, instance: 10, shape: mug,
     size: [0.113, 0.087, 0.106], mass: 0.374, friction: 0.8, detail: "#2050c0",
     params: {wall: 0.0045, handle_radius: 0.0056, taper: 0.15},
     material: {finish: glossy, specular: 0.57, shininess: 0.86},
     detail_material: {finish: glossy, specular: 0.63, shininess: 0.78},
     texture: {pattern: product, base: "#20a0b0", secondary: "#f4f4f4", accent: "#a06030", text: "LATTE", seed: 429}}
  # --- part 3, remote: rounded slab, navigation pad, power key, key grid
  - {name: remote1, id: 430, set: icwt, category: remote, instance: 1, shape: remote,
     size: [0.18, 0.046, 0.024], mass: 0.092, friction: 0.7, detail: "#20a040",
     params: {button_rows: 7, button_columns: 3, corner: 0.26},
     material: {finish: plastic, specular: 0.35, shininess: 0.23},
     texture: {pattern: product, base: "#203020", secondary: "#c82828", accent: "#c0d030", text: "HDMI", seed: 430}}
  - {name: remote2, id: 431, set: icwt, category: remote, instance: 2, shape: remote,
     size: [0.159, 0.045, 0.023], mass: 0.083, friction: 0.7, detail: "#2050c0",
     params: {button_rows: 7, button_columns: 2, corner: 0.41},
     material: {finish: matte, specular: 0, shininess: 0.03},
     texture: {pattern: gradient, base: "#3a1a1a", secondary: "#c82828", seed: 431}}
  - {name: remote3, id: 432, set: icwt, category: remote, instance: 3, shape: remote,
     size: [0.141, 0.051, 0.02], mass: 0.135, friction: 0.7, detail: "#20a040",
     params: {button_rows: 3, button_columns: 3, corner: 0.37},
     material: {finish: glossy, specular: 0.54, shininess: 0.73},
     texture: {pattern: solid, base: "#f0f0f0", seed: 432}}
  - {name: remote4, id: 433, set: icwt, category: remote, instance: 4, shape: remote,
     size: [0.178, 0.053, 0.022], mass: 0.11, friction: 0.7, detail: "#c8c8cc",
     params: {button_rows: 5, button_columns: 2, corner: 0.43},
     material: {finish: plastic, specular: 0.26, shininess: 0.24},
     texture: {pattern: solid, base: "#302018", seed: 433}}
  - {name: remote5, id: 434, set: icwt, category: remote, instance: 5, shape: remote,
     size: [0.148, 0.054, 0.023], mass: 0.104, friction: 0.7, detail: "#f0c020",
     params: {button_rows: 6, button_columns: 3, corner: 0.16},
     material: {finish: matte, specular: 0.11, shininess: 0.12},
     texture: {pattern: product, base: "#1c2c4c", secondary: "#20a040", accent: "#f0f0f0", text: "BOX", seed: 434}}
  - {name: remote6, id: 435, set: icwt, category: remote, instance: 6, shape: remote,
     size: [0.193, 0.05, 0.025], mass: 0.092, friction: 0.7, detail: "#20a040",
     params: {button_rows: 3, button_columns: 2, corner: 0.39},
     material: {finish: glossy, specular: 0.56, shininess: 0.82},
     texture: {pattern: product, base: "#2c2c2c", secondary: "#606060", accent: "#f0f0f0", text: "DVD", seed: 435}}
  - {name: remote7, id: 436, set: icwt, category: remote, instance: 7, shape: remote,
     size: [0.156, 0.051, 0.021], mass: 0.108, friction: 0.7, detail: "#c82828",
     params: {button_rows: 7, button_columns: 3, corner: 0.15},
     material: {finish: plastic, specular: 0.36, shininess: 0.32},
     texture: {pattern: gradient, base: "#202830", secondary: "#606060", seed: 436}}
  - {name: remote8, id: 437, set: icwt, category: remote, instance: 8, shape: remote,
     size: [0.181, 0.048, 0.022], mass: 0.156, friction: 0.7, detail: "#20a040",
     params: {button_rows: 5, button_columns: 2, corner: 0.3},
     material: {finish: matte, specular: 0.01, shininess: 0.08},
     texture: {pattern: solid, base: "#101820", seed: 437}}
  - {name: remote9, id: 438, set: icwt, category: remote, instance: 9, shape: remote,
     size: [0.211, 0.054, 0.026], mass: 0.099, friction: 0.7, detail: "#c82828",
     params: {button_rows: 5, button_columns: 2, corner: 0.44},
     material: {finish: glossy, specular: 0.56, shininess: 0.85},
     texture: {pattern: solid, base: "#c8c8cc", seed: 438}}
  - {name: remote10, id: 439, set: icwt, category: remote, instance: 10, shape: remote,
     size: [0.174, 0.042, 0.026], mass: 0.127, friction: 0.7, detail: "#20a040",
     params: {button_rows: 4, button_columns: 3, corner: 0.42},
     material: {finish: plastic, specular: 0.33, shininess: 0.29},
     texture: {pattern: product, base: "#181818", secondary: "#606060", accent: "#f0c020", text: "TV", seed: 439}}
  # --- part 3, soapdispenser: round bottle, pump with a spout
  - {name: soapdispenser1, id: 440, set: icwt, category: soapdispenser, instance: 1, shape: soapdispenser,
     size: [0.11, 0.072, 0.18], mass: 0.303, friction: 0.6, detail: "#20a040",
     params: {neck_radius: 0.34, shoulder: 0.79, pump: 0.11},
     material: {finish: glossy, specular: 0.53, shininess: 0.83},
     detail_material: {finish: glossy, specular: 0.57, shininess: 0.75},
     texture: {pattern: product, base: "#dfe9ee", secondary: "#20a040", accent: "#f0f0f0", text: "SOAP", seed: 440}}
  - {name: soapdispenser2, id: 441, set: icwt, category: soapdispenser, instance: 2, shape: soapdispenser,
     size: [0.099, 0.071, 0.175], mass: 0.43, friction: 0.6, detail: "#181818",
     params: {neck_radius: 0.32, shoulder: 0.85, pump: 0.1},
     material: {finish: plastic, specular: 0.26, shininess: 0.37},
     detail_material: {finish: glossy, specular: 0.59, shininess: 0.79},
     texture: {pattern: gradient, base: "#d0f0c0", secondary: "#f0c020", seed: 441}}
  - {name: soapdispenser3, id: 442, set: icwt, category: soapdispenser, instance: 3, shape: soapdispenser,
     size: [0.101, 0.071, 0.191], mass: 0.317, friction: 0.6, detail: "#20a040",
     params: {neck_radius: 0.34, shoulder: 0.79, pump: 0.14},
     material: {finish: glass, specular: 0.96, shininess: 0.96, alpha: 0.68},
     detail_material: {finish: glossy, specular: 0.55, shininess: 0.72},
     texture: {pattern: product, base: "#e8d0f0", secondary: "#20a0b0", accent: "#181818", text: "HANDS", seed: 442}}
  - {name: soapdispenser4, id: 443, set: icwt, category: soapdispenser, instance: 4, shape: soapdispenser,
     size: [0.098, 0.072, 0.164], mass: 0.389, friction: 0.6, detail: "#c8c8cc",
     params: {neck_radius: 0.26, shoulder: 0.82, pump: 0.12},
     material: {finish: glossy, specular: 0.61, shininess: 0.84},
     detail_material: {finish: glossy, specular: 0.62, shininess: 0.77},
     texture: {pattern: solid, base: "#e8f0f0", seed: 443}}
  - {name: soapdispenser5, id: 444, set: icwt, category: soapdispenser, instance: 5, shape: soapdispenser,
     size: [0.114, 0.076, 0.196], mass: 0.232, friction: 0.6, detail: "#20a040",
     params: {neck_radius: 0.33, shoulder: 0.78, pump: 0.11},
     material: {finish: plastic, specular: 0.3, shininess: 0.31},
     detail_material: {finish: metal, specular: 1, shininess: 0.97},
     texture: {pattern: product, base: "#f8e0c0", secondary: "#f0c020", accent: "#181818", text: "MILD", seed: 444}}
  - {name: soapdispenser6, id: 445, set: icwt, category: soapdispenser, instance: 6, shape: soapdispenser,
     size: [0.098, 0.076, 0.153], mass: 0.229, friction: 0.6, detail: "#20a040",
     params: {neck_radius: 0.33, shoulder: 0.72, pump: 0.09},
     material: {finish: glass, specular: 0.84, shininess: 0.92, alpha: 0.64},
     detail_material: {finish: glossy, specular: 0.58, shininess: 0.78},
     texture: {pattern: product, base: "#f0e0a0", secondary: "#2050c0", accent: "#c0d030", text: "FRESH", seed: 445}}
  - {name: soapdispenser7, id: 446, set: icwt, category: soapdispenser, instance: 7, shape: soapdispenser,
     size: [0.11, 0.077, 0.187], mass: 0.311, friction: 0.6, detail: "#f0f0f0",
     params: {neck_radius: 0.32, shoulder: 0.71, pump: 0.1},
     material: {finish: glossy, specular: 0.56, shininess: 0.87},
     detail_material: {finish: metal, specular: 1, shininess: 0.91},
     texture: {pattern: gradient, base: "#f4f4f4", secondary: "#2050c0", seed: 446}}
  - {name: soapdispenser8, id: 447, set: icwt, category: soapdispenser, instance: 8, shape: soapdispenser,
     size: [0.09, 0.065, 0.187], mass: 0.443, friction: 0.6, detail: "#20a040",
     params: {neck_radius: 0.27, shoulder: 0.76, pump: 0.09},
     material: {finish: plastic, specular: 0.35, shininess: 0.27},
     detail_material: {finish: metal, specular: 1, shininess: 0.96},
     texture: {pattern: product, base: "#f8c8d0", secondary: "#c82828", accent: "#c0d030", text: "CLEAN", seed: 447}}
  - {name: soapdispenser9, id: 448, set: icwt, category: soapdispenser, instance: 9, shape: soapdispenser,
     size: [0.095, 0.071, 0.197], mass: 0.494, friction: 0.6, detail: "#181818",
     params: {neck_radius: 0.33, shoulder: 0.73, pump: 0.12},
     material: {finish: glass, specular: 0.85, shininess: 0.97, alpha: 0.78},
     detail_material: {finish: glossy, specular: 0.67, shininess: 0.73},
     texture: {pattern: solid, base: "#c8e8f8", seed: 448}}
  - {name: soapdispenser10, id: 449, set: icwt, category: soapdispenser, instance: 10, shape: soapdispenser,
     size: [0.095, 0.067, 0.16], mass: 0.319, friction: 0.6, detail: "#c8c8cc",
     params: {neck_radius: 0.26, shoulder: 0.78, pump: 0.1},
     material: {finish: glossy, specular: 0.67, shininess: 0.79},
     detail_material: {finish: metal, specular: 1, shininess: 0.87},
     texture: {pattern: product, base: "#e0e8f0", secondary: "#2050c0", accent: "#ffffff", text: "ALOE", seed: 449}}
  # --- part 4, bodylotion: flat oval bottle on a flip-top cap
  - {name: bodylotion1, id: 450, set: icwt, category: bodylotion, instance: 1, shape: bodylotion,
     size: [0.042, 0.062, 0.211], mass: 0.313, friction: 0.6, detail: "#181818",
     params: {neck_radius: 0.44, shoulder: 0.72, cap_height: 0.1},
     material: {finish: glossy, specular: 0.59, shininess: 0.77},
     detail_material: {finish: glossy, specular: 0.58, shininess: 0.84},
     texture: {pattern: product, base: "#d0f0c0", secondary: "#20a040", accent: "#f0f0f0", text: "SOFT", seed: 450}}
  - {name: bodylotion2, id: 451, set: icwt, category: bodylotion, instance: 2, shape: bodylotion,
     size: [0.041, 0.083, 0.213], mass: 0.412, friction: 0.6, detail: "#181818",
     params: {neck_radius: 0.4, shoulder: 0.85, cap_height: 0.12},
     material: {finish: plastic, specular: 0.32, shininess: 0.34},
     detail_material: {finish: plastic, specular: 0.31, shininess: 0.26},
     texture: {pattern: gradient, base: "#f0e0a0", secondary: "#a06030", seed: 451}}
  - {name: bodylotion3, id: 452, set: icwt, category: bodylotion, instance: 3, shape: bodylotion,
     size: [0.044, 0.061, 0.194], mass: 0.325, friction: 0.6, detail: "#2050c0",
     params: {neck_radius: 0.39, shoulder: 0.72, cap_height: 0.1},
     material: {finish: matte, specular: 0.11, shininess: 0},
     detail_material: {finish: glossy, specular: 0.63, shininess: 0.8},
     texture: {pattern: product, base: "#c8e8f8", secondary: "#f07020", accent: "#ffffff", text: "CALM", seed: 452}}
  - {name: bodylotion4, id: 453, set: icwt, category: bodylotion, instance: 4, shape: bodylotion,
     size: [0.039, 0.063, 0.216], mass: 0.358, friction: 0.6, detail: "#181818",
     params: {neck_radius: 0.49, shoulder: 0.72, cap_height: 0.07},
     material: {finish: glossy, specular: 0.59, shininess: 0.73},
     detail_material: {finish: glossy, specular: 0.57, shininess: 0.8},
     texture: {pattern: solid, base: "#e0e8f0", seed: 453}}
  - {name: bodylotion5, id: 454, set: icwt, category: bodylotion, instance: 5, shape: bodylotion,
     size: [0.049, 0.085, 0.166], mass: 0.411, friction: 0.6, detail: "#c8c8cc",
     params: {neck_radius: 0.4, shoulder: 0.76, cap_height: 0.08},
     material: {finish: plastic, specular: 0.32, shininess: 0.35},
     detail_material: {finish: plastic, specular: 0.25, shininess: 0.28},
     texture: {pattern: product, base: "#e8d0f0", secondary: "#20a0b0", accent: "#181818", text: "SHEA", seed: 454}}
  - {name: bodylotion6, id: 455, set: icwt, category: bodylotion, instance: 6, shape: bodylotion,
     size: [0.042, 0.06, 0.198], mass: 0.446, friction: 0.6, detail: "#f0c020",
     params: {neck_radius: 0.45, shoulder: 0.8, cap_height: 0.12},
     material: {finish: matte, specular: 0.01, shininess: 0.12},
     detail_material: {finish: glossy, specular: 0.57, shininess: 0.87},
     texture: {pattern: product, base: "#c0f0e8", secondary: "#f0c020", accent: "#181818", text: "CREMA", seed: 455}}
  - {name: bodylotion7, id: 456, set: icwt, category: bodylotion, instance: 7, shape: bodylotion,
     size: [0.043, 0.063, 0.18], mass: 0.203, friction: 0.6, detail: "#c8c8cc",
     params: {neck_radius: 0.45, shoulder: 0.8, cap_height: 0.11},
     material: {finish: glossy, specular: 0.57, shininess: 0.78},
     detail_material: {finish: plastic, specular: 0.24, shininess: 0.32},
     texture: {pattern: gradient, base: "#f8c8d0", secondary: "#20a040", seed: 456}}
  - {name: bodylotion8, id: 457, set: icwt, category: bodylotion, instance: 8, shape: bodylotion,
     size: [0.049, 0.068, 0.164], mass: 0.326, friction: 0.6, detail: "#f0c020",
     params: {neck_radius: 0.44, shoulder: 0.79, cap_height: 0.11},
     material: {finish: plastic, specular: 0.29, shininess: 0.38},
     detail_material: {finish: glossy, specular: 0.52, shininess: 0.85},
     texture: {pattern: product, base: "#f0f0b0", secondary: "#a06030", accent: "#ffffff", text: "DERMA", seed: 457}}
  - {name: bodylotion9, id: 458, set: icwt, category: bodylotion, instance: 9, shape: bodylotion,
     size: [0.042, 0.064, 0.202], mass: 0.414, friction: 0.6, detail: "#c8c8cc",
     params: {neck_radius: 0.49, shoulder: 0.81, cap_height: 0.13},
     material: {finish: matte, specular: 0.05, shininess: 0},
     detail_material: {finish: plastic, specular: 0.36, shininess: 0.25},
     texture: {pattern: solid, base: "#f4f4f4", seed: 458}}
  - {name: bodylotion10, id: 459, set: icwt, category: bodylotion, instance: 10, shape: bodylotion,
     size: [0.035, 0.08, 0.185], mass: 0.377, friction: 0.6, detail: "#181818",
     params: {neck_radius: 0.35, shoulder: 0.71, cap_height: 0.11},
     material: {finish: glossy, specular: 0.62, shininess: 0.82},
     detail_material: {finish: glossy, specular: 0.56, shininess: 0.79},
     texture: {pattern: product, base: "#f8e0c0", secondary: "#8040a0", accent: "#f0c020", text: "COCO", seed: 459}}
  # --- part 4, ovenglove: mitten with a thumb, cuff and hanging loop
  - {name: ovenglove1, id: 460, set: icwt, category: ovenglove, instance: 1, shape: ovenglove,
     size: [0.261, 0.175, 0.04], mass: 0.076, friction: 1.2, detail: "#f0f0f0",
     params: {cuff: 0.12, thumb_length: 0.44, thumb_angle: 0.73},
     material: {finish: matte, specular: 0, shininess: 0.02},
     detail_material: {finish: matte, specular: 0, shininess: 0.06},
     texture: {pattern: checks, base: "#f0e0a0", secondary: "#f0f0b0", scale: 8, seed: 460}}
  - {name: ovenglove2, id: 461, set: icwt, category: ovenglove, instance: 2, shape: ovenglove,
     size: [0.282, 0.195, 0.043], mass: 0.075, friction: 1.2, detail: "#8040a0",
     params: {cuff: 0.22, thumb_length: 0.49, thumb_angle: 0.52},
     material: {finish: matte, specular: 0.08, shininess: 0.02},
     detail_material: {finish: matte, specular: 0.04, shininess: 0.06},
     texture: {pattern: stripes, base: "#e05090", secondary: "#c0f0e8", scale: 5, angle: 45, seed: 461}}
  - {name: ovenglove3, id: 462, set: icwt, category: ovenglove, instance: 3, shape: ovenglove,
     size: [0.316, 0.164, 0.042], mass: 0.153, friction: 1.2, detail: "#d04060",
     params: {cuff: 0.18, thumb_length: 0.45, thumb_angle: 0.62},
     material: {finish: matte, specular: 0.07, shininess: 0.04},
     detail_material: {finish: matte, specular: 0.11, shininess: 0.1},
     texture: {pattern: dots, base: "#2050c0", secondary: "#e0e8f0", accent: "#d04060", scale: 4, seed: 462}}
  - {name: ovenglove4, id: 463, set: icwt, category: ovenglove, instance: 4, shape: ovenglove,
     size: [0.279, 0.165, 0.033], mass: 0.138, friction: 1.2, detail: "#c82828",
     params: {cuff: 0.15, thumb_length: 0.37, thumb_angle: 0.53},
     material: {finish: matte, specular: 0.1, shininess: 0.01},
     detail_material: {finish: matte, specular: 0.12, shininess: 0.02},
     texture: {pattern: noise, base: "#f07020", secondary: "#f8e0c0", scale: 6, seed: 463}}
  - {name: ovenglove5, id: 464, set: icwt, category: ovenglove, instance: 5, shape: ovenglove,
     size: [0.25, 0.176, 0.036], mass: 0.094, friction: 1.2, detail: "#c0d030",
     params: {cuff: 0.22, thumb_length: 0.37, thumb_angle: 0.7},
     material: {finish: matte, specular: 0.07, shininess: 0},
     detail_material: {finish: matte, specular: 0.05, shininess: 0.07},
     texture: {pattern: checks, base: "#f0c020", secondary: "#c0f0e8", scale: 16, seed: 464}}
  - {name: ovenglove6, id: 465, set: icwt, category: ovenglove, instance: 6, shape: ovenglove,
     size: [0.314, 0.187, 0.027], mass: 0.069, friction: 1.2, detail: "#3070e0",
     params: {cuff: 0.2, thumb_length: 0.52, thumb_angle: 0.79},
     material: {finish: matte, specular: 0.08, shininess: 0},
     detail_material: {finish: matte, specular: 0.1, shininess: 0.04},
     texture: {pattern: checks, base: "#c82828", secondary: "#f8c8d0", scale: 10, seed: 465}}
  - {name: ovenglove7, id: 466, set: icwt, category: ovenglove, instance: 7, shape: ovenglove,
     size: [0.242, 0.177, 0.039], mass: 0.083, friction: 1.2, detail: "#20a0b0",
     params: {cuff: 0.28, thumb_length: 0.5, thumb_angle: 0.44},
     material: {finish: matte, specular: 0.01, shininess: 0.07},
     detail_material: {finish: matte, specular: 0, shininess: 0.04},
     texture: {pattern: stripes, base: "#20a040", secondary: "#f8e0c0", scale: 4, angle: 0, seed: 466}}
  - {name: ovenglove8, id: 467, set: icwt, category: ovenglove, instance: 8, shape: ovenglove,
     size: [0.263, 0.181, 0.042], mass: 0.16, friction: 1.2, detail: "#20a040",
     params: {cuff: 0.24, thumb_length: 0.53, thumb_angle: 0.45},
     material: {finish: matte, specular: 0.1, shininess: 0.07},
     detail_material: {finish: matte, specular: 0.03, shininess: 0.12},
     texture: {pattern: dots, base: "#20a0b0", secondary: "#d0f0c0", accent: "#3070e0", scale: 3, seed: 467}}
  - {name: ovenglove9, id: 468, set: icwt, category: ovenglove, instance: 9, shape: ovenglove,
     size: [0.308, 0.181, 0.036], mass: 0.065, friction: 1.2, detail: "#2050c0",
     params: {cuff: 0.18, thumb_length: 0.44, thumb_angle: 0.74},
     material: {finish: matte, specular: 0, shininess: 0.06},
     detail_material: {finish: matte, specular: 0.1, shininess: 0.11},
     texture: {pattern: noise, base: "#a06030", secondary: "#f0e0a0", scale: 5, seed: 468}}
  - {name: ovenglove10, id: 469, set: icwt, category: ovenglove, instance: 10, shape: ovenglove,
     size: [0.297, 0.174, 0.042], mass: 0.158, friction: 1.2, detail: "#e05090",
     params: {cuff: 0.18, thumb_length: 0.53, thumb_angle: 0.62},
     material: {finish: matte, specular: 0.08, shininess: 0.06},
     detail_material: {finish: matte, specular: 0, shininess: 0.04},
     texture: {pattern: checks, base: "#8040a0", secondary: "#d0f0c0", scale: 16, seed: 469}}
  # --- part 4, sodabottle: see-through ribbed PET bottle, wrap label, screw cap
  - {name: sodabottle1, id: 470, set: icwt, category: sodabottle, instance: 1, shape: sodabottle,
     size: [0.086, 0.086, 0.249], mass: 0.542, friction: 0.7, detail: "#2050c0",
     params: {cap_height: 0.04, shoulder: 0.58, ribs: 2, waist: 0.03, label_height: 0.33},
     material: {finish: glossy, specular: 0.61, shininess: 0.86},
     detail_material: {finish: glossy, specular: 0.63, shininess: 0.86},
     texture: {pattern: product, base: "#8040a0", secondary: "#f8f8f8", accent: "#20a0b0", text: "COLA", seed: 470}}
  - {name: sodabottle2, id: 471, set: icwt, category: sodabottle, instance: 2, shape: sodabottle,
     size: [0.065, 0.065, 0.257], mass: 0.333, friction: 0.7, detail: "#2050c0",
     params: {cap_height: 0.04, shoulder: 0.72, ribs: 1, waist: 0.01, label_height: 0.32},
     material: {finish: plastic, specular: 0.32, shininess: 0.32},
     detail_material: {finish: plastic, specular: 0.3, shininess: 0.26},
     texture: {pattern: product, base: "#f0f0f0", secondary: "#d01818", accent: "#f0f0f0", text: "TONIC", seed: 471}}
  - {name: sodabottle3, id: 472, set: icwt, category: sodabottle, instance: 3, shape: sodabottle,
     size: [0.068, 0.068, 0.23], mass: 0.269, friction: 0.7, detail: "#20a040",
     params: {cap_height: 0.05, shoulder: 0.65, ribs: 3, waist: 0.02, label_height: 0.39},
     material: {finish: glossy, specular: 0.6, shininess: 0.84},
     detail_material: {finish: plastic, specular: 0.29, shininess: 0.25},
     texture: {pattern: stripes, base: "#f0c020", secondary: "#f8f8f8", scale: 12, angle: 0, seed: 472}}
  - {name: sodabottle4, id: 473, set: icwt, category: sodabottle, instance: 4, shape: sodabottle,
     size: [0.082, 0.082, 0.287], mass: 0.059, friction: 0.7, detail: "#d01818",
     params: {cap_height: 0.05, shoulder: 0.63, ribs: 2, waist: 0.04, label_height: 0.3},
     material: {finish: plastic, specular: 0.32, shininess: 0.38},
     detail_material: {finish: plastic, specular: 0.36, shininess: 0.35},
     texture: {pattern: product, base: "#c0d030", secondary: "#d01818", accent: "#f0c020", text: "POP", seed: 473}}
  - {name: sodabottle5, id: 474, set: icwt, category: sodabottle, instance: 5, shape: sodabottle,
     size: [0.085, 0.085, 0.259], mass: 0.349, friction: 0.7, detail: "#f0c020",
     params: {cap_height: 0.04, shoulder: 0.63, ribs: 0, waist: 0.05, label_height: 0.33},
     material: {finish: glossy, specular: 0.6, shininess: 0.84},
     detail_material: {finish: glossy, specular: 0.58, shininess: 0.87},
     texture: {pattern: product, base: "#2050c0", secondary: "#f8f8f8", accent: "#e05090", text: "LIMO", seed: 474}}
  - {name: sodabottle6, id: 475, set: icwt, category: sodabottle, instance: 6, shape: sodabottle,
     size: [0.075, 0.075, 0.276], mass: 0.433, friction: 0.7, detail: "#20a040",
     params: {cap_height: 0.05, shoulder: 0.7, ribs: 5, waist: 0.02, label_height: 0.28},
     material: {finish: plastic, specular: 0.27, shininess: 0.28},
     detail_material: {finish: plastic, specular: 0.29, shininess: 0.23},
     texture: {pattern: product, base: "#d01818", secondary: "#f0c020", accent: "#8040a0", text: "FIZZ", seed: 475}}
  - {name: sodabottle7, id: 476, set: icwt, category: sodabottle, instance: 7, shape: sodabottle,
     size: [0.074, 0.074, 0.211], mass: 0.217, friction: 0.7, detail: "#f0c020",
     params: {cap_height: 0.04, shoulder: 0.58, ribs: 5, waist: 0.02, label_height: 0.32},
     material: {finish: glossy, specular: 0.62, shininess: 0.83},
     detail_material: {finish: plastic, specular: 0.32, shininess: 0.29},
     texture: {pattern: product, base: "#20a040", secondary: "#f0c020", accent: "#2050c0", text: "ZEST", seed: 476}}
  - {name: sodabottle8, id: 477, set: icwt, category: sodabottle, instance: 8, shape: sodabottle,
     size: [0.079, 0.079, 0.253], mass: 0.135, friction: 0.7, detail: "#d01818",
     params: {cap_height: 0.05, shoulder: 0.64, ribs: 2, waist: 0.06, label_height: 0.26},
     material: {finish: plastic, specular: 0.26, shininess: 0.35},
     detail_material: {finish: glossy, specular: 0.55, shininess: 0.83},
     texture: {pattern: stripes, base: "#f07020", secondary: "#a0d8a0", scale: 6, angle: 0, seed: 477}}
  - {name: sodabottle9, id: 478, set: icwt, category: sodabottle, instance: 9, shape: sodabottle,
     size: [0.08, 0.08, 0.318], mass: 0.232, friction: 0.7, detail: "#d01818",
     params: {cap_height: 0.04, shoulder: 0.63, ribs: 5, waist: 0.01, label_height: 0.27},
     material: {finish: glossy, specular: 0.56, shininess: 0.86},
     detail_material: {finish: plastic, specular: 0.27, shininess: 0.37},
     texture: {pattern: product, base: "#e0f0ff", secondary: "#d01818", accent: "#c0d030", text: "GINGER", seed: 478}}
  - {name: sodabottle10, id: 479, set: icwt, category: sodabottle, instance: 10, shape: sodabottle,
     size: [0.08, 0.08, 0.244], mass: 0.411, friction: 0.7, detail: "#d01818",
     params: {cap_height: 0.05, shoulder: 0.62, ribs: 1, waist: 0.06, label_height: 0.41},
     material: {finish: plastic, specular: 0.32, shininess: 0.28},
     detail_material: {finish: plastic, specular: 0.22, shininess: 0.23},
     texture: {pattern: product, base: "#181818", secondary: "#a0d8a0", accent: "#8040a0", text: "SPRITZ", seed: 479}}
  # --- part 4, sprayer: bottle, trigger head with nozzle, trigger
  - {name: sprayer1, id: 480, set: icwt, category: sprayer, instance: 1, shape: sprayer,
     size: [0.124, 0.089, 0.276], mass: 0.206, friction: 0.7, detail: "#20a040",
     params: {neck_radius: 0.35, shoulder: 0.64, head: 0.23, trigger: 0.66},
     material: {finish: plastic, specular: 0.32, shininess: 0.35},
     detail_material: {finish: glossy, specular: 0.62, shininess: 0.83},
     texture: {pattern: product, base: "#d04060", secondary: "#f8f8f8", accent: "#a06030", text: "BRILL", seed: 480}}
  - {name: sprayer2, id: 481, set: icwt, category: sprayer, instance: 2, shape: sprayer,
     size: [0.137, 0.089, 0.225], mass: 0.219, friction: 0.7, detail: "#181818",
     params: {neck_radius: 0.29, shoulder: 0.7, head: 0.22, trigger: 0.64},
     material: {finish: glossy, specular: 0.67, shininess: 0.78},
     detail_material: {finish: glossy, specular: 0.52, shininess: 0.83},
     texture: {pattern: gradient, base: "#20a040", secondary: "#f0c020", seed: 481}}
  - {name: sprayer3, id: 482, set: icwt, category: sprayer, instance: 3, shape: sprayer,
     size: [0.126, 0.077, 0.229], mass: 0.236, friction: 0.7, detail: "#2050c0",
     params: {neck_radius: 0.31, shoulder: 0.64, head: 0.18, trigger: 0.53},
     material: {finish: glass, specular: 0.94, shininess: 0.91, alpha: 0.64},
     detail_material: {finish: glossy, specular: 0.57, shininess: 0.76},
     texture: {pattern: product, base: "#f0c020", secondary: "#c82828", accent: "#c0d030", text: "CLEAN", seed: 482}}
  - {name: sprayer4, id: 483, set: icwt, category: sprayer, instance: 4, shape: sprayer,
     size: [0.138, 0.083, 0.296], mass: 0.161, friction: 0.7, detail: "#c82828",
     params: {neck_radius: 0.35, shoulder: 0.61, head: 0.21, trigger: 0.57},
     material: {finish: plastic, specular: 0.25, shininess: 0.28},
     detail_material: {finish: plastic, specular: 0.24, shininess: 0.32},
     texture: {pattern: solid, base: "#e05090", seed: 483}}
  - {name: sprayer5, id: 484, set: icwt, category: sprayer, instance: 5, shape: sprayer,
     size: [0.148, 0.088, 0.291], mass: 0.569, friction: 0.7, detail: "#f0f0f0",
     params: {neck_radius: 0.36, shoulder: 0.63, head: 0.25, trigger: 0.41},
     material: {finish: glossy, specular: 0.58, shininess: 0.73},
     detail_material: {finish: plastic, specular: 0.36, shininess: 0.27},
     texture: {pattern: product, base: "#3070e0", secondary: "#f8f8f8", accent: "#c82828", text: "SPARK", seed: 484}}
  - {name: sprayer6, id: 485, set: icwt, category: sprayer, instance: 6, shape: sprayer,
     size: [0.136, 0.093, 0.227], mass: 0.454, friction: 0.7, detail: "#2050c0",
     params: {neck_radius: 0.31, shoulder: 0.69, head: 0.22, trigger: 0.52},
     material: {finish: glass, specular: 0.9, shininess: 0.89, alpha: 0.78},
     detail_material: {finish: glossy, specular: 0.54, shininess: 0.77},
     texture: {pattern: product, base: "#c0d030", secondary: "#f8f8f8", accent: "#f07020", text: "KLAR", seed: 485}}
  - {name: sprayer7, id: 486, set: icwt, category: sprayer, instance: 7, shape: sprayer,
     size: [0.111, 0.077, 0.282], mass: 0.204, friction: 0.7, detail: "#f0c020",
     params: {neck_radius: 0.34, shoulder: 0.68, head: 0.23, trigger: 0.61},
     material: {finish: plastic, specular: 0.23, shininess: 0.35},
     detail_material: {finish: plastic, specular: 0.26, shininess: 0.25},
     texture: {pattern: gradient, base: "#20a0b0", secondary: "#f8f8f8", seed: 486}}
  - {name: sprayer8, id: 487, set: icwt, category: sprayer, instance: 8, shape: sprayer,
     size: [0.141, 0.082, 0.263], mass: 0.306, friction: 0.7, detail: "#20a040",
     params: {neck_radius: 0.33, shoulder: 0.67, head: 0.24, trigger: 0.56},
     material: {finish: glossy, specular: 0.58, shininess: 0.76},
     detail_material: {finish: glossy, specular: 0.66, shininess: 0.74},
     texture: {pattern: product, base: "#f07020", secondary: "#f8f8f8", accent: "#f07020", text: "FRESH", seed: 487}}
  - {name: sprayer9, id: 488, set: icwt, category: sprayer, instance: 9, shape: sprayer,
     size: [0.132, 0.08, 0.248], mass: 0.295, friction: 0.7, detail: "#f0f0f0",
     params: {neck_radius: 0.27, shoulder: 0.68, head: 0.21, trigger: 0.49},
     material: {finish: glass, specular: 0.83, shininess: 0.89, alpha: 0.6},
     detail_material: {finish: glossy, specular: 0.53, shininess: 0.86},
     texture: {pattern: solid, base: "#c8e8f8", seed: 488}}
  - {name: sprayer10, id: 489, set: icwt, category: sprayer, instance: 10, shape: sprayer,
     size: [0.111, 0.077, 0.266], mass: 0.266, friction: 0.7, detail: "#2050c0",
     params: {neck_radius: 0.32, shoulder: 0.56, head: 0.21, trigger: 0.46},
     material: {finish: plastic, specular: 0.23, shininess: 0.37},
     detail_material: {finish: glossy, specular: 0.64, shininess: 0.74},
     texture: {pattern: product, base: "#f0f0f0", secondary: "#2050c0", accent: "#c0d030", text: "WIPE", seed: 489}}
  # --- part 4, squeezer: dish with a spout and tab, ribbed reamer cone
  - {name: squeezer1, id: 490, set: icwt, category: squeezer, instance: 1, shape: squeezer,
     size: [0.142, 0.111, 0.096], mass: 0.296, friction: 0.8, detail: "#20a040",
     params: {dish: 0.36, ribs: 7},
     material: {finish: glass, specular: 0.87, shininess: 0.95, alpha: 0.5},
     detail_material: {finish: glossy, specular: 0.53, shininess: 0.88},
     texture: {pattern: solid, base: "#f0f0f0", seed: 490}}
  - {name: squeezer2, id: 491, set: icwt, category: squeezer, instance: 2, shape: squeezer,
     size: [0.137, 0.124, 0.091], mass: 0.295, friction: 0.8, detail: "#f0f0f0",
     params: {dish: 0.38, ribs: 13},
     material: {finish: plastic, specular: 0.32, shininess: 0.25},
     detail_material: {finish: glossy, specular: 0.6, shininess: 0.76},
     texture: {pattern: gradient, base: "#e8f0f0", secondary: "#a0d0a0", seed: 491}}
  - {name: squeezer3, id: 492, set: icwt, category: squeezer, instance: 3, shape: squeezer,
     size: [0.167, 0.137, 0.093], mass: 0.255, friction: 0.8, detail: "#f0f0f0",
     params: {dish: 0.42, ribs: 14},
     material: {finish: glossy, specular: 0.53, shininess: 0.84},
     detail_material: {finish: plastic, specular: 0.25, shininess: 0.26},
     texture: {pattern: solid, base: "#f0c020", seed: 492}}
  - {name: squeezer4, id: 493, set: icwt, category: squeezer, instance: 4, shape: squeezer,
     size: [0.161, 0.15, 0.098], mass: 0.242, friction: 0.8, detail: "#f0f0f0",
     params: {dish: 0.41, ribs: 12},
     material: {finish: glass, specular: 0.94, shininess: 0.93, alpha: 0.66},
     detail_material: {finish: glossy, specular: 0.66, shininess: 0.82},
     texture: {pattern: noise, base: "#dfe9ee", secondary: "#c0c0c0", scale: 10, seed: 493}}
  - {name: squeezer5, id: 494, set: icwt, category: squeezer, instance: 5, shape: squeezer,
     size: [0.132, 0.112, 0.101], mass: 0.43, friction: 0.8, detail: "#f0c020",
     params: {dish: 0.35, ribs: 6},
     material: {finish: plastic, specular: 0.37, shininess: 0.33},
     detail_material: {finish: plastic, specular: 0.27, shininess: 0.22},
     texture: {pattern: gradient, base: "#e05090", secondary: "#e0e0e0", seed: 494}}
  - {name: squeezer6, id: 495, set: icwt, category: squeezer, instance: 6, shape: squeezer,
     size: [0.145, 0.116, 0.071], mass: 0.313, friction: 0.8, detail: "#f0f0f0",
     params: {dish: 0.42, ribs: 14},
     material: {finish: glossy, specular: 0.56, shininess: 0.86},
     detail_material: {finish: plastic, specular: 0.22, shininess: 0.38},
     texture: {pattern: solid, base: "#20a040", seed: 495}}
  - {name: squeezer7, id: 496, set: icwt, category: squeezer, instance: 7, shape: squeezer,
     size: [0.16, 0.141, 0.092], mass: 0.288, friction: 0.8, detail: "#c8c8cc",
     params: {dish: 0.49, ribs: 8},
     material: {finish: glass, specular: 0.88, shininess: 0.91, alpha: 0.52},
     detail_material: {finish: glossy, specular: 0.52, shininess: 0.78},
     texture: {pattern: gradient, base: "#f07020", secondary: "#e0e0e0", seed: 496}}
  - {name: squeezer8, id: 497, set: icwt, category: squeezer, instance: 8, shape: squeezer,
     size: [0.145, 0.12, 0.075], mass: 0.336, friction: 0.8, detail: "#f0c020",
     params: {dish: 0.5, ribs: 8},
     material: {finish: plastic, specular: 0.26, shininess: 0.29},
     detail_material: {finish: glossy, specular: 0.55, shininess: 0.74},
     texture: {pattern: solid, base: "#d0e4ec", seed: 497}}
  - {name: squeezer9, id: 498, set: icwt, category: squeezer, instance: 9, shape: squeezer,
     size: [0.152, 0.139, 0.082], mass: 0.308, friction: 0.8, detail: "#f0c020",
     params: {dish: 0.42, ribs: 12},
     material: {finish: glossy, specular: 0.56, shininess: 0.82},
     detail_material: {finish: plastic, specular: 0.25, shininess: 0.26},
     texture: {pattern: noise, base: "#3070e0", secondary: "#f8f8f8", scale: 16, seed: 498}}
  - {name: squeezer10, id: 499, set: icwt, category: squeezer, instance: 10, shape: squeezer,
     size: [0.159, 0.139, 0.083], mass: 0.093, friction: 0.8, detail: "#f0f0f0",
     params: {dish: 0.44, ribs: 7},
     material: {finish: glass, specular: 0.87, shininess: 1, alpha: 0.6},
     detail_material: {finish: plastic, specular: 0.29, shininess: 0.32},
     texture: {pattern: gradient, base: "#c8c8cc", secondary: "#c0c0c0", seed: 499}}
  # <<< icwt: END generated section
  # --- scenery: the lab's own things, for the table's clutter and the shelves. They belong to no
  # recognition set, so the looks of the sets' objects never change the scenes' backgrounds.
  - {name: desk_phone, id: 500, set: scenery, category: phone, instance: 1, shape: cellphone,
     size: [0.147, 0.072, 0.011], mass: 0.16, friction: 0.5, detail: "#303034",
     params: {corner: 0.12, bezel: 0.05},
     material: {finish: glossy, specular: 0.7, shininess: 0.85},
     texture: {pattern: gradient, base: "#101418", secondary: "#304058", seed: 500}}
  - {name: desk_mouse, id: 501, set: scenery, category: computer_mouse, instance: 1, shape: mouse,
     size: [0.112, 0.064, 0.038], mass: 0.09, friction: 0.7, detail: "#181818",
     params: {button_length: 0.38, wheel_radius: 0.17},
     material: {finish: plastic, specular: 0.3, shininess: 0.3},
     texture: {pattern: solid, base: "#b8b8bc", seed: 501}}
  - {name: tv_remote, id: 502, set: scenery, category: remote_control, instance: 1, shape: remote,
     size: [0.2, 0.05, 0.025], mass: 0.11, friction: 0.7, detail: "#d0d0d0",
     params: {button_rows: 8, button_columns: 3, corner: 0.2},
     material: {finish: matte, specular: 0.1, shininess: 0.1},
     texture: {pattern: solid, base: "#282828", seed: 502}}
  - {name: pen_case, id: 503, set: scenery, category: pen_case, instance: 1, shape: pencilcase,
     size: [0.21, 0.08, 0.055], mass: 0.12, friction: 0.9,
     params: {roundness: 0.4, pull_at: 0.6},
     material: {finish: matte, specular: 0.05, shininess: 0.1},
     texture: {pattern: noise, base: "#283858", secondary: "#182440", scale: 10, seed: 503}}
  - {name: binder, id: 504, set: scenery, category: binder, instance: 1, shape: ringbinder,
     size: [0.25, 0.22, 0.05], mass: 0.6, friction: 0.6, detail: "#f4f4f4",
     params: {cover: 0.003, rings: 2, label_width: 0.5},
     material: {finish: plastic, specular: 0.3, shininess: 0.4},
     texture: {pattern: solid, base: "#b02020", seed: 504}}
  - {name: card_wallet, id: 505, set: scenery, category: card_wallet, instance: 1, shape: wallet,
     size: [0.11, 0.09, 0.02], mass: 0.08, friction: 0.8, detail: "#2a1a10",
     params: {flap: 0.12, corner: 0.06},
     material: {finish: matte, specular: 0.05, shininess: 0.05},
     texture: {pattern: noise, base: "#6a4028", secondary: "#4a2c18", scale: 6, seed: 505}}
  - {name: reading_glasses, id: 506, set: scenery, category: glasses, instance: 1,
     shape: sunglasses, size: [0.05, 0.14, 0.04], mass: 0.03, friction: 0.7,
     params: {bridge: 0.12, lens_round: 0.2},
     material: {finish: glossy, specular: 0.5, shininess: 0.8},
     texture: {pattern: gradient, base: "#5a3a20", secondary: "#8a6040", seed: 506}}
  - {name: oven_mitt, id: 507, set: scenery, category: oven_mitt, instance: 1, shape: ovenglove,
     size: [0.25, 0.16, 0.04], mass: 0.08, friction: 1.2, detail: "#e8e0d0",
     params: {cuff: 0.15, thumb_length: 0.42, thumb_angle: 0.7},
     material: {finish: matte, specular: 0, shininess: 0.02},
     texture: {pattern: checks, base: "#c03828", secondary: "#f0e8e0", scale: 6, seed: 507}}
  - {name: hand_soap, id: 508, set: scenery, category: soap, instance: 1, shape: soapdispenser,
     size: [0.08, 0.06, 0.19], mass: 0.3, friction: 0.6, detail: "#f0f0f0",
     params: {neck_radius: 0.3, shoulder: 0.8, pump: 0.12},
     material: {finish: glossy, specular: 0.5, shininess: 0.8},
     texture: {pattern: product, base: "#f0f4e8", secondary: "#60a030", accent: "#205010", text: "ALOE", seed: 508}}
  - {name: pot_plant, id: 509, set: scenery, category: plant, instance: 1, shape: flower,
     size: [0.14, 0.1, 0.04], mass: 0.06, friction: 1, detail: "#306a22",
     params: {petals: 8, heart: 0.3, leaves: 2},
     material: {finish: matte, specular: 0.02, shininess: 0.02},
     texture: {pattern: noise, base: "#e8e0f0", secondary: "#c0b0e0", scale: 14, seed: 509}}
