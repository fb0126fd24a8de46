// Object shapes — the geometry builders of the catalogue: an ObjectSpec (shape, bounding-box
// size, shape parameters) becomes a list of parts, each a closed procedural mesh in the object
// frame (upright, x forward, origin at the centre of the bounding box's bottom face) with a
// surface: the spec's texture, its detail colour, or a dark colour (wheels, eyes).
//
// Shapes and their parameters (fractions of the size unless noted; defaults in shape_defaults):
//   bottle   body of revolution + cap        neck_radius, shoulder, neck, cap_height
//   mug      cup with a cavity + handle      wall (m), handle_radius (m)
//   box      carton                          —
//   can      cylinder with rims              —
//   ball     sphere / ellipsoid              —
//   toy_car  extruded body + 4 wheels        wheel_radius, body_width
//   banana   tapered bent tube               —
//   book     cover (3 slabs) + pages block   cover (m)
//   duck     ellipsoid body, head, beak, eyes
//   hammer   handle + head                   handle_radius
//   bananas  a bunch of 3 bent tubes + stem  —
//   octopus  head + 8 curled tentacles       —
//   pig      body, head, snout, ears, legs   —
//   sponge   soft block + scourer layer      scourer (fraction of height)
//   turtle   domed shell, head, legs         —
// The iCWT products (desk_products.cpp, bottle_products.cpp, personal_products.cpp; counts are
// rounded, docs/objects.md shows them):
//   cellphone   rounded slab, screen, speaker, camera          corner, bezel
//   mouse       egg body, two buttons, wheel                   button_length, wheel_radius
//   pencilcase  soft case, zip, pull                           roundness, pull_at
//   ringbinder  covers, spine label, sheets, rings, mechanism  cover (m), rings, label_width
//   remote      slab, pad, power key, key grid                 button_rows, button_columns, corner
//   wallet      body, fold, flap, snap                         flap, corner
//   perfume     glass flacon, collar, cap                      cap_height, cap_style (0..2), corner
//   glass       see-through hollow cylinder, rim               taper, wall (m), base
//   soapdispenser  bottle, pump, spout (+x)                    neck_radius, shoulder, pump
//   bodylotion  flat bottle on a flip cap                      neck_radius, shoulder, cap_height
//   sodabottle  clear ribbed body, label, neck ring, cap       cap_height, shoulder, ribs, waist,
//                                                              label_height
//   sprayer     bottle, collar, trigger head, nozzle, trigger  neck_radius, shoulder, head, trigger
//   squeezer    dish, spout, tab, ribbed reamer                dish, ribs
//   hairbrush   paddle head, cushion, bristles, handle         head_length, handle_width,
//                                                              bristle_rows
//   hairclip    arched teeth of two jaws, bar, hinge           teeth, arch (of π)
//   sunglasses  rims, clear lenses, bridge, folded temples     bridge, lens_round
//   flower      stem, leaves, petals, heart, centre            petals, heart, leaves
//   ovenglove   mitten, thumb, cuff, loop                      cuff, thumb_length, thumb_angle
// The mug also takes `taper` (the foot's radius is (1 − taper) of the rim's; default 0).
//
//   std::vector<ObjectPart> parts = build_parts(spec, 32);
#pragma once

#include <map>
#include <string>
#include <vector>

#include "sim/objects/object_catalogue.hpp"
#include "sim/objects/procedural_mesh.hpp"

namespace icub::sim {

// textured: the spec's texture and `material`; detail: the detail colour and `detail_material`;
// dark: glossy black (wheels, screens); clear: see-through glass or plastic tinted by the texture's
// secondary colour (lenses, bottles); metal: polished steel (rings, hinges, snaps).
enum class PartSurface { textured, detail, dark, clear, metal };

struct ObjectPart {
  std::string name;  // unique within the object: "body", "cap", "wheel_fl", ...
  Mesh mesh;         // closed, in the object frame
  PartSurface surface = PartSurface::textured;
};

// The shapes known to build_parts, in a stable order.
const std::vector<std::string>& shape_names();
// Default parameters of a shape; throws icub::Error (field "shape") for an unknown shape.
const std::map<std::string, double>& shape_defaults(const std::string& shape);

// The parts of an object; `segments` around revolution axes (≥ 8).
std::vector<ObjectPart> build_parts(const ObjectSpec& spec, int segments);

}  // namespace icub::sim
