#!/usr/bin/python3
"""Writes the `icwt` section of models/objects/catalogue.yaml: the 20 object categories of
iCubWorld Transformations, 10 instances each (200 objects), each category with its own product
shape builder (sim/include/sim/objects/object_shapes.hpp).

Each category has a range of realistic product sizes (metres, bounding box x, y, z of the object
upright with x forward), masses, friction and shape parameters; each instance draws its size,
shape parameters, texture (pattern, colours, brand word; the `product` label pattern prints a
glyph, the word, small print and a barcode from the instance's seed), detail colour and the
finish of its materials from a generator seeded per category, so the output is the same on
every run.

    /usr/bin/python3 tools/catalogue/make_icwt_objects.py           # rewrite the section
    /usr/bin/python3 tools/catalogue/make_icwt_objects.py --check   # exit 1 if it is stale

The section sits at the end of the catalogue between the BEGIN/END marker comments below; a
re-run replaces it (and appends it when the markers are missing). Standard library only.
"""

import argparse
import os
import random
import sys

BEGIN = "  # >>> icwt: BEGIN generated section"
END = "  # <<< icwt: END generated section"

# Ids: 300 + 10 * k + (N - 1) for category k (0..19, in the part order below), instance N.
FIRST_ID = 300

# The four parts of iCWT, five categories each, in the order that gives the ids.
PARTS = [
    ["book", "cellphone", "mouse", "pencilcase", "ringbinder"],
    ["hairbrush", "hairclip", "perfume", "sunglasses", "wallet"],
    ["flower", "glass", "mug", "remote", "soapdispenser"],
    ["bodylotion", "ovenglove", "sodabottle", "sprayer", "squeezer"],
]

# Colour pools (linear RGB as "#rrggbb"). Bases avoid the grey-blue of the contact sheet's floor
# so every object stands out from it.
VIVID = ["#c82828", "#2050c0", "#20a040", "#f0c020", "#f07020", "#8040a0", "#e05090", "#20a0b0",
         "#a06030", "#f0f0f0", "#181818", "#3070e0", "#c0d030", "#d04060"]
DARK = ["#181818", "#202830", "#302018", "#1c2c4c", "#3a1a1a", "#203020", "#2c2c2c", "#101820"]
METAL = ["#c8c8cc", "#e0d8c8", "#d8b070", "#b0b8c0", "#e8e8ec", "#c0a080"]
PASTEL = ["#f0e0a0", "#f8c8d0", "#c8e8f8", "#d0f0c0", "#e8d0f0", "#f8e0c0", "#f4f4f4", "#c0f0e8",
          "#f0f0b0", "#e0e8f0"]
LEATHER = ["#5a3018", "#7a4a28", "#201818", "#8a2020", "#303848", "#a07050", "#3a2a20",
           "#c09060", "#602040", "#284030"]
PAGES = ["#f4f0e0", "#f8f8f0", "#f0ece0", "#f0e8d0", "#fafaf4"]
GLASS = ["#dfe9ee", "#e8f0f0", "#d0e4ec", "#e4ecdf", "#eef2f6", "#d8e8e0", "#e8e0ec", "#dce8f4",
         "#f0f0e8", "#d4e0e8"]
FLOWER = ["#e02040", "#f0d020", "#f8f8f8", "#e060a0", "#8040c0", "#f07020", "#f0a0b0", "#c01830",
          "#4060e0", "#f8e070"]

# The contact sheet's floor (sim/src/objects/catalogue_sheet.cpp), which every object must stand
# out from.
FLOOR = "#4d525c"

# Per category: shape, size ranges [(lo, hi)] * 3 (m), mass range (kg; `density`: from the volume,
# kg/m^3, within the range), friction, shape parameter ranges (or functions of the size giving
# one; integer counts are rounded by the builders), texture patterns to cycle through, colour
# pools, printed words, the finishes of the textured and the detail parts to cycle through, and
# how the sizes relate (`square`: x = y for round shapes; `handle`: size x is y plus the reach of
# a handle, spout or trigger head).
CATEGORIES = {
    "book": dict(
        shape="book", size=[(0.15, 0.27), (0.11, 0.20), (0.012, 0.045)], mass=(0.15, 1.1),
        friction=0.6, params={"cover": lambda x, y, z: (0.0012, 0.002) if z < 0.025 else
                              (0.002, 0.003)},  # paperbacks and hardcovers
        patterns=["product", "product", "stripes", "product", "gradient"], base=VIVID,
        secondary=PASTEL, detail=PAGES, density=650, finishes=["matte", "glossy", "plastic"],
        detail_finishes=["matte"],
        words=["ATLAS", "POEMS", "NOVEL", "TALES", "CHESS", "ROBOTS", "MYTHS", "GARDEN", "OCEANS",
               "RECIPES"]),
    "cellphone": dict(
        shape="cellphone", size=[(0.125, 0.165), (0.060, 0.080), (0.010, 0.013)],
        mass=(0.11, 0.21), friction=0.5, params={"corner": (0.06, 0.2), "bezel": (0.02, 0.08)},
        patterns=["product", "gradient", "product", "solid", "noise"],
        base=DARK[:3] + METAL + ["#c82828", "#2050c0", "#20a040", "#f0c020", "#e05090",
                                 "#f0f0f0"],
        secondary=["#303848", "#101010", "#405070", "#a0a0a8", "#202020"],
        detail=METAL + DARK, finishes=["glossy", "metal", "plastic", "glossy"],
        words=["NOVA", "PIXO", "ORBI", "LUMA", "VOLT", "KITE", "AXON", "ZENO", "FLUX", "MOTI"]),
    "mouse": dict(
        shape="mouse", size=[(0.095, 0.125), (0.055, 0.070), (0.032, 0.042)], mass=(0.06, 0.13),
        friction=0.7, params={"button_length": (0.32, 0.46), "wheel_radius": (0.14, 0.26)},
        patterns=["solid", "gradient", "noise", "stripes", "product"],
        base=["#181818", "#f0f0f0", "#c8c8cc", "#c82828", "#2050c0", "#202830", "#e8e8ec",
              "#20a040", "#8040a0", "#f07020"],
        secondary=["#303030", "#a0a0a8", "#f0f0f0", "#101010", "#c0c8d8"],
        detail=DARK[:4] + ["#c8c8cc", "#f0f0f0", "#a0a0a8"],  # buttons: black, grey or white
        finishes=["plastic", "glossy", "matte"], detail_finishes=["glossy", "plastic"],
        words=["CLIK", "GLIDE", "TRAK", "ROLO", "SWIFT", "POINT", "MIKO", "DOT", "ZOOM", "TAP"]),
    "pencilcase": dict(
        shape="pencilcase", size=[(0.19, 0.24), (0.06, 0.10), (0.035, 0.07)], mass=(0.05, 0.25),
        friction=0.9, params={"roundness": (0.2, 0.5), "pull_at": (0.1, 0.9)},
        patterns=["checks", "dots", "product", "stripes", "noise"], base=VIVID,
        secondary=PASTEL + ["#181818"], finishes=["matte", "matte", "plastic"],
        words=["ART", "DOODLE", "PENS", "SKETCH", "CLASS", "COLOR", "SCRIBE", "INKY", "MEMO",
               "DRAW"]),
    "ringbinder": dict(
        shape="ringbinder", size=[(0.29, 0.32), (0.25, 0.29), (0.035, 0.08)], mass=(0.35, 0.95),
        friction=0.6, params={"cover": (0.003, 0.004), "rings": (2, 4), "label_width": (0.5, 0.9)},
        patterns=["solid", "product", "gradient", "product", "stripes"],
        base=[c for c in VIVID if c != "#f0f0f0"],  # the white spine label shows on the colour
        secondary=PASTEL, detail=["#fafaf4", "#f4f4f4", "#f8f4e8"], density=120,
        finishes=["glossy", "plastic", "matte"], detail_finishes=["matte"],
        words=["FILES", "NOTES", "LAB", "ARCHIVE", "2016", "INVOICES", "THESIS", "MINUTES",
               "REPORTS", "DRAFTS"]),
    "hairbrush": dict(
        shape="hairbrush", size=[(0.18, 0.25), (0.05, 0.08), (0.03, 0.045)], mass=(0.05, 0.14),
        friction=0.8, params={"head_length": (0.36, 0.5), "handle_width": (0.32, 0.55),
                              "bristle_rows": (4, 8)},
        patterns=["solid", "gradient", "stripes", "noise", "product"], base=VIVID + METAL,
        secondary=PASTEL + DARK, detail=DARK + ["#f0f0f0", "#c8c8cc"],
        finishes=["glossy", "plastic", "metal"],
        words=["SILK", "GLOSS", "CURL", "WAVE", "SHINE"]),
    "hairclip": dict(
        shape="hairclip", size=[(0.08, 0.12), (0.035, 0.05), (0.025, 0.04)], mass=(0.01, 0.035),
        friction=0.8, params={"teeth": (4, 8), "arch": (0.6, 0.95)},
        patterns=["solid", "noise", "dots", "gradient", "solid"],
        base=["#181818", "#a06030", "#e05090", "#f0c020", "#2050c0", "#c82828", "#8040a0",
              "#f0f0f0", "#20a0b0", "#d8b070"],
        secondary=PASTEL + DARK, detail=VIVID + DARK, finishes=["glossy", "plastic"], words=[]),
    "perfume": dict(
        shape="perfume", size=[(0.03, 0.045), (0.05, 0.075), (0.09, 0.14)], mass=(0.10, 0.28),
        friction=0.5, params={"cap_height": (0.16, 0.3), "cap_style": (0, 2),
                              "corner": (0.05, 0.35)},
        patterns=["product", "gradient", "product", "solid", "product"],
        base=GLASS[:4] + ["#f0c8d8", "#f8e0a0", "#e0c0f0", "#f0d0b0", "#c0e0f0", "#f0b0b0"],
        secondary=["#d8b070", "#c0a080", "#f0f0f0", "#e0a0c0", "#a0c0e0"], detail=METAL + DARK,
        finishes=["glass"], glass_alpha=(0.55, 0.8), detail_finishes=["metal", "glossy"],
        words=["EAU", "AMBRE", "FLEUR", "NOIR", "MUSC", "AZUR", "IRIS", "SOLEIL", "VELOURS",
               "BRISE"]),
    "sunglasses": dict(
        shape="sunglasses", size=[(0.04, 0.06), (0.13, 0.15), (0.035, 0.05)], mass=(0.022, 0.045),
        friction=0.7, params={"bridge": (0.08, 0.16), "lens_round": (0.0, 1.0)},
        patterns=["gradient", "solid", "noise", "gradient", "solid"],
        base=DARK + ["#a06030", "#c82828"],
        secondary=["#404040", "#603018", "#304060", "#101010", "#505020"],
        finishes=["glossy", "metal", "plastic"], words=[]),
    "wallet": dict(
        shape="wallet", size=[(0.09, 0.12), (0.075, 0.10), (0.012, 0.025)], mass=(0.05, 0.16),
        friction=0.8, params={"flap": lambda x, y, z: (0.0, 0.6), "corner": (0.04, 0.2)},
        patterns=["noise", "solid", "stripes", "noise", "product"], base=LEATHER,
        secondary=["#201810", "#c09060", "#804020", "#101010", "#e0c090"], detail=LEATHER,
        finishes=["matte", "plastic"], detail_finishes=["matte", "plastic"],
        words=["CUIR", "NAPA", "VERA", "MILO", "OXEN", "TAN", "BRAVO", "NOMAD", "ROSSO", "SOHO"]),
    "flower": dict(
        shape="flower", size=[(0.14, 0.22), (0.07, 0.11), (0.025, 0.045)], mass=(0.015, 0.06),
        friction=1.0, params={"petals": (5, 10), "heart": (0.25, 0.45), "leaves": (1, 3)},
        patterns=["noise", "gradient", "solid", "dots", "noise"], base=FLOWER,
        secondary=["#f8f0a0", "#c01830", "#f0f0f0", "#f8d0e0", "#e0a020"],
        detail=["#307030", "#40802a", "#285a28", "#509040", "#2c6a3c"],
        finishes=["matte", "plastic"], detail_finishes=["matte"], words=[]),
    "glass": dict(
        shape="glass", size=[(0.06, 0.085), None, (0.085, 0.15)], square=True, mass=(0.15, 0.38),
        friction=0.5, params={"taper": (0.0, 0.25), "wall": (0.002, 0.004), "base": (0.05, 0.15)},
        patterns=["gradient", "gradient", "stripes", "solid", "noise"], base=GLASS,
        secondary=["#f8fcff", "#c0d8e4", "#e8f4f0", "#b8d0dc", "#ffffff"],
        finishes=["glass"], glass_alpha=(0.25, 0.45), words=[]),
    "mug": dict(
        shape="mug", size=[(0.025, 0.035), (0.075, 0.09), (0.085, 0.11)], handle=True,
        mass=(0.25, 0.42), friction=0.8, params={"wall": (0.004, 0.006),
                                                 "handle_radius": (0.005, 0.007),
                                                 "taper": (0.0, 0.15)},
        patterns=["solid", "product", "dots", "stripes", "product"], base=VIVID, secondary=PASTEL,
        detail=VIVID, finishes=["glossy", "glossy", "matte"], detail_finishes=["glossy"],
        words=["CAFE", "TEA", "MOKA", "JAVA", "CHAI", "ROAST", "LATTE", "BREW", "CUPPA",
               "MONDAY"]),
    "remote": dict(
        shape="remote", size=[(0.14, 0.22), (0.04, 0.055), (0.018, 0.028)], mass=(0.08, 0.17),
        friction=0.7, params={"button_rows": (3, 7), "button_columns": (2, 3),
                              "corner": (0.1, 0.45)},
        patterns=["product", "gradient", "solid", "solid", "product"],
        base=DARK + ["#c8c8cc", "#f0f0f0"],
        secondary=["#c82828", "#606060", "#c0c0c0", "#2050c0", "#20a040"],
        detail=["#c82828", "#2050c0", "#20a040", "#c8c8cc", "#f0c020"],
        finishes=["plastic", "matte", "glossy"],
        words=["TV", "HIFI", "AUX", "SAT", "BOX", "DVD", "AMP", "HDMI", "MENU", "EPG"]),
    "soapdispenser": dict(
        shape="soapdispenser", size=[(0.02, 0.04), (0.06, 0.08), (0.15, 0.20)], handle=True,
        mass=(0.22, 0.50), friction=0.6,
        params={"neck_radius": (0.25, 0.35), "shoulder": (0.7, 0.85), "pump": (0.09, 0.14)},
        patterns=["product", "gradient", "product", "solid", "product"], base=PASTEL + GLASS[:2],
        secondary=VIVID[:8], detail=["#f0f0f0", "#181818", "#c8c8cc", "#20a040", "#2050c0"],
        finishes=["glossy", "plastic", "glass"], glass_alpha=(0.6, 0.8),
        detail_finishes=["glossy", "metal"],
        words=["SOAP", "ALOE", "MILD", "PURE", "HANDS", "LIME", "OLIVA", "CLEAN", "FRESH",
               "MINT"]),
    "bodylotion": dict(
        shape="bodylotion", size=[(0.035, 0.05), (0.06, 0.085), (0.16, 0.22)], mass=(0.20, 0.45),
        friction=0.6, params={"neck_radius": (0.35, 0.5), "shoulder": (0.7, 0.85),
                              "cap_height": (0.07, 0.13)},
        patterns=["product", "gradient", "product", "solid", "product"], base=PASTEL,
        secondary=VIVID[:9], detail=["#f0f0f0", "#2050c0", "#c8c8cc", "#f0c020", "#181818"],
        finishes=["glossy", "plastic", "matte"], detail_finishes=["glossy", "plastic"],
        words=["SOFT", "CREMA", "SILKY", "SHEA", "NIVO", "DERMA", "VELVET", "CALM", "BODY",
               "COCO"]),
    "ovenglove": dict(
        shape="ovenglove", size=[(0.24, 0.32), (0.15, 0.2), (0.025, 0.045)], mass=(0.06, 0.16),
        friction=1.2, params={"cuff": (0.12, 0.28), "thumb_length": (0.35, 0.55),
                              "thumb_angle": (0.35, 0.8)},
        patterns=["checks", "stripes", "dots", "noise", "checks"], base=VIVID[:9] + ["#f0e0a0"],
        secondary=PASTEL + ["#181818"], detail=VIVID, distinct_detail=True,
        finishes=["matte"], detail_finishes=["matte"], words=[]),
    "sodabottle": dict(
        shape="sodabottle", size=[(0.065, 0.09), None, (0.20, 0.32)], square=True,
        mass=(0.04, 0.55), friction=0.7,
        params={"cap_height": (0.035, 0.055), "shoulder": (0.55, 0.72), "ribs": (0, 5),
                "waist": (0.0, 0.08), "label_height": (0.25, 0.45)},
        patterns=["product", "product", "stripes", "product", "product"],
        base=["#d01818", "#20a040", "#f07020", "#f0f0f0", "#2050c0", "#e0f0ff", "#f0c020",
              "#181818", "#c0d030", "#8040a0"],
        secondary=["#f8f8f8", "#181818", "#f0c020", "#d01818", "#2050c0", "#a0d8a0",
                   "#c08040"],
        detail=["#d01818", "#f0f0f0", "#20a040", "#2050c0", "#181818", "#f0c020"],
        finishes=["glossy", "plastic"], detail_finishes=["plastic", "glossy"],
        words=["COLA", "FIZZ", "LIMO", "ORANJ", "TONIC", "SPRITZ", "GINGER", "BUBL", "ZEST",
               "POP"]),
    "sprayer": dict(
        shape="sprayer", size=[(0.03, 0.06), (0.075, 0.10), (0.22, 0.30)], handle=True,
        mass=(0.12, 0.60), friction=0.7,
        params={"neck_radius": (0.26, 0.36), "shoulder": (0.55, 0.7), "head": (0.17, 0.25),
                "trigger": (0.4, 0.7)},
        patterns=["product", "gradient", "product", "solid", "product"],
        base=["#20a0b0", "#f0f0f0", "#c0d030", "#3070e0", "#f07020", "#e05090", "#20a040",
              "#f0c020", "#c8e8f8", "#d04060"],
        secondary=["#f8f8f8", "#2050c0", "#c82828", "#181818", "#f0c020"],
        detail=["#f0f0f0", "#181818", "#c82828", "#2050c0", "#f0c020", "#20a040"],
        finishes=["plastic", "glossy", "glass"], glass_alpha=(0.6, 0.8),
        detail_finishes=["plastic", "glossy"],
        words=["CLEAN", "GLASS", "SHINE", "BRILL", "KLAR", "SPARK", "WIPE", "FRESH", "OXI",
               "MAGIC"]),
    "squeezer": dict(
        shape="squeezer", size=[(0.01, 0.035), (0.11, 0.15), (0.07, 0.11)], handle=True,
        mass=(0.07, 0.45), friction=0.8, params={"dish": (0.3, 0.5), "ribs": (6, 14)},
        patterns=["solid", "gradient", "solid", "noise", "gradient"],
        base=GLASS[:3] + ["#f0c020", "#20a040", "#f07020", "#f0f0f0", "#c8c8cc", "#e05090",
                          "#3070e0"],
        secondary=["#f8f8f8", "#e0e0e0", "#c0c0c0", "#f0e080", "#a0d0a0"],
        detail=["#f0f0f0", "#c8c8cc", "#f0c020", "#20a040", "#e0e8f0"],
        finishes=["glass", "plastic", "glossy"], glass_alpha=(0.45, 0.7),
        detail_finishes=["glossy", "plastic"], words=[]),
}

# What each category is built as, for the section comments.
DESCRIPTIONS = {
    "book": "covers, spine and a block of pages",
    "cellphone": "rounded slab, glass screen, speaker, camera",
    "mouse": "egg-shaped body, two buttons, a wheel",
    "pencilcase": "soft rounded case, zip and pull tab",
    "ringbinder": "covers, spine label, sheets, rings on a metal mechanism",
    "hairbrush": "paddle head, cushion, bristles, handle",
    "hairclip": "claw clip: arched teeth of two jaws, bar and hinge",
    "perfume": "flat glass flacon, metal collar, cap (cylinder, ball or cube)",
    "sunglasses": "folded: rims, tinted lenses, bridge, temples, hinges",
    "wallet": "leather body, fold, flap and snap",
    "flower": "lying stem with leaves, a bloom facing up: petals around a heart",
    "glass": "see-through hollow tapered cylinder with a thick base",
    "mug": "tapered cup with a cavity and a handle",
    "remote": "rounded slab, navigation pad, power key, key grid",
    "soapdispenser": "round bottle, pump with a spout",
    "bodylotion": "flat oval bottle on a flip-top cap",
    "ovenglove": "mitten with a thumb, cuff and hanging loop",
    "sodabottle": "see-through ribbed PET bottle, wrap label, screw cap",
    "sprayer": "bottle, trigger head with nozzle, trigger",
    "squeezer": "dish with a spout and tab, ribbed reamer cone",
}

# Finishes (MuJoCo material presets of the catalogue) and how far an instance's specular and
# shininess may stray from the preset.
PRESETS = {"matte": (0.05, 0.05), "plastic": (0.3, 0.3), "glossy": (0.6, 0.8),
           "metal": (1.0, 0.9), "glass": (0.9, 0.95)}
JITTER = 0.08


def number(value, digits=3):
    """A short decimal text: 0.065, 0.2, 0.0025."""
    text = f"{round(value, digits):.{digits}f}".rstrip("0").rstrip(".")
    return text if text else "0"


def rgb(colour):
    return [int(colour[i:i + 2], 16) / 255 for i in (1, 3, 5)]


def luma(colour):
    r, g, b = rgb(colour)
    return 0.299 * r + 0.587 * g + 0.114 * b


def distance(a, b):
    """Mean absolute channel difference of two colours, 0..1."""
    return sum(abs(x - y) for x, y in zip(rgb(a), rgb(b))) / 3


def mix(a, b):
    """The colour halfway between a and b."""
    return "#" + "".join(f"{round((x + y) / 2 * 255):02x}" for x, y in zip(rgb(a), rgb(b)))


def uniform(rng, bounds, digits=3):
    lo, hi = bounds
    return round(rng.uniform(lo, hi), digits)


def material(rng, finish, glass_alpha):
    """A material flow map: the finish, its specular and shininess jittered, a glass's alpha."""
    specular, shininess = PRESETS[finish]
    clamp = lambda v: min(max(v, 0.0), 1.0)  # noqa: E731
    items = [("finish", finish),
             ("specular", number(clamp(specular + rng.uniform(-JITTER, JITTER)), 2)),
             ("shininess", number(clamp(shininess + rng.uniform(-JITTER, JITTER)), 2))]
    if finish == "glass":
        items.append(("alpha", number(rng.uniform(*(glass_alpha or (0.3, 0.4))), 2)))
    return "{" + ", ".join(f"{key}: {v}" for key, v in items) + "}"


def instances(category, k):
    """The 10 instances of category k as ordered dicts of YAML field -> text."""
    spec = CATEGORIES[category]
    rng = random.Random(20240 + k)
    patterns = list(spec["patterns"])
    bases = rng.sample(spec["base"], 10)
    details = rng.sample(spec["detail"], 10) if spec.get("distinct_detail") else None
    words = rng.sample(spec["words"], len(spec["words"])) if spec["words"] else []
    out = []
    for n in range(1, 11):
        oid = FIRST_ID + 10 * k + (n - 1)
        sx, sy, sz = spec["size"]
        if spec.get("handle"):
            y = uniform(rng, sy)
            x = round(y + uniform(rng, sx), 3)
        else:
            x = uniform(rng, sx)
            y = x if spec.get("square") else uniform(rng, sy)
        z = uniform(rng, sz)
        # Lengths in metres (book cover, mug wall) keep 0.1 mm; fractions of the size 0.01.
        params = {}
        for key, bounds in spec.get("params", {}).items():
            if callable(bounds):  # a range that depends on the size
                bounds = bounds(x, y, z)
            if all(isinstance(v, int) for v in bounds):  # a count: teeth, rings, petals
                params[key] = rng.randint(*bounds)
            else:
                params[key] = uniform(rng, bounds, 4 if bounds[1] < 0.05 else 2)
        if "density" in spec:  # paper: mass follows the volume
            mass = spec["density"] * x * y * z * rng.uniform(0.9, 1.1)
            mass = min(max(mass, spec["mass"][0]), spec["mass"][1])
        else:
            mass = rng.uniform(*spec["mass"])
        mass = round(mass, 3)
        pattern = patterns[(n - 1) % len(patterns)]
        base = bases[n - 1]
        # Stripes, dots and bands that show, printed words that can be read, and an object that
        # does not average out to the floor's grey.
        secondary = rng.choice([c for c in spec["secondary"] if distance(c, base) > 0.25 and
                                distance(mix(c, base), FLOOR) > 0.25] or spec["secondary"])
        accent = rng.choice([c for c in VIVID + ["#ffffff", "#181818"]
                             if abs(luma(c) - luma(secondary)) > 0.35])
        texture = [("pattern", pattern), ("base", f'"{base}"')]
        if pattern != "solid":
            texture.append(("secondary", f'"{secondary}"'))
        if pattern in ("label", "dots", "product"):
            texture.append(("accent", f'"{accent}"'))
        if pattern in ("stripes", "checks", "dots", "noise"):
            texture.append(("scale", str(rng.choice([3, 4, 5, 6, 8, 10, 12, 16]))))
        if pattern == "stripes":
            texture.append(("angle", str(rng.choice([0, 45, 90]))))
        if pattern in ("label", "product") and words:
            texture.append(("text", f'"{words[(n - 1) % len(words)]}"'))
        texture.append(("seed", str(oid)))
        fields = {
            "name": f"{category}{n}", "id": str(oid), "set": "icwt", "category": category,
            "instance": str(n), "shape": spec["shape"],
            "size": f"[{number(x)}, {number(y)}, {number(z)}]", "mass": number(mass),
            "friction": number(spec["friction"], 2),
        }
        if details:
            fields["detail"] = f'"{details[n - 1]}"'
        elif "detail" in spec:
            fields["detail"] = f'"{rng.choice([c for c in spec["detail"] if c != base])}"'
        if params:
            fields["params"] = "{" + ", ".join(f"{key}: {number(v, 4)}"
                                               for key, v in params.items()) + "}"
        fields["texture"] = "{" + ", ".join(f"{key}: {v}" for key, v in texture) + "}"
        fields["material"] = material(rng, spec["finishes"][(n - 1) % len(spec["finishes"])],
                                      spec.get("glass_alpha"))
        if "detail_finishes" in spec:
            fields["detail_material"] = material(rng, rng.choice(spec["detail_finishes"]), None)
        out.append(fields)
    return out


def object_lines(fields):
    """One object as three flow-mapping lines in the catalogue's style."""
    first = ", ".join(f"{key}: {fields[key]}" for key in
                      ("name", "id", "set", "category", "instance", "shape"))
    second = ", ".join(f"{key}: {fields[key]}" for key in
                       ("size", "mass", "friction", "detail", "params") if key in fields)
    lines = [f"  - {{{first},", f"     {second},"]
    if len(lines[-1]) > 100 and "params" in fields:  # the parameters get a line of their own
        lines[-1] = lines[-1][:lines[-1].index(", params: ")] + ","
        lines.append(f"     params: {fields['params']},")
    finish = [f"     material: {fields['material']},"]
    if "detail_material" in fields:
        detail = f"detail_material: {fields['detail_material']},"
        if len(finish[0]) + 1 + len(detail) <= 100:
            finish[0] += " " + detail
        else:
            finish.append("     " + detail)
    return lines + finish + [f"     texture: {fields['texture']}}}"]


def section():
    lines = [
        BEGIN,
        "  # Written by tools/catalogue/make_icwt_objects.py; do not edit by hand. Re-run it with",
        "  #   /usr/bin/python3 tools/catalogue/make_icwt_objects.py",
        "  # (--check tells whether this section is up to date). iCubWorld Transformations:",
        "  # 20 categories x 10 instances named <category><N>, ids 300 + 10 k + (N - 1), each",
        "  # category with its own product shape (docs/objects.md).",
    ]
    k = 0
    for part, categories in enumerate(PARTS, start=1):
        for category in categories:
            lines.append(f"  # --- part {part}, {category}: {DESCRIPTIONS[category]}")
            for fields in instances(category, k):
                lines.extend(object_lines(fields))
            k += 1
    lines.append(END)
    return "\n".join(lines) + "\n"


def with_section(text):
    """The catalogue text with the generated section replaced (or appended)."""
    lines = text.splitlines(keepends=True)
    starts = [i for i, line in enumerate(lines) if line.rstrip("\n") == BEGIN]
    ends = [i for i, line in enumerate(lines) if line.rstrip("\n") == END]
    if not starts and not ends:
        if text and not text.endswith("\n"):
            text += "\n"
        return text + section()
    if len(starts) != 1 or len(ends) != 1 or ends[0] < starts[0]:
        raise SystemExit("make_icwt_objects: the catalogue's icwt markers are broken "
                         "(expected one BEGIN line before one END line)")
    return "".join(lines[:starts[0]]) + section() + "".join(lines[ends[0] + 1:])


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    default = os.path.normpath(os.path.join(here, "..", "..", "models", "objects",
                                            "catalogue.yaml"))
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--catalogue", default=default,
                        help="catalogue file (default: %(default)s)")
    parser.add_argument("--check", action="store_true",
                        help="do not write; exit 1 if the file's section differs from the output")
    args = parser.parse_args()
    with open(args.catalogue, encoding="utf-8") as f:
        text = f.read()
    updated = with_section(text)
    if args.check:
        if updated != text:
            print(f"{args.catalogue}: the icwt section is out of date; re-run "
                  "/usr/bin/python3 tools/catalogue/make_icwt_objects.py", file=sys.stderr)
            return 1
        print(f"{args.catalogue}: the icwt section is up to date")
        return 0
    if updated != text:
        tmp = args.catalogue + ".tmp"
        with open(tmp, "w", encoding="utf-8") as f:
            f.write(updated)
        os.replace(tmp, args.catalogue)
        print(f"wrote the icwt section of {args.catalogue}")
    else:
        print(f"{args.catalogue}: the icwt section is already up to date")
    return 0


if __name__ == "__main__":
    sys.exit(main())
