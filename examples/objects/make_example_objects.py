#!/usr/bin/python3
"""Writes a folder of two user objects for `--objects DIR` (docs/objects.md#your-own-objects):

  vase.obj + vase.png + vase.yaml   a textured surface of revolution, modelled y-up in
                                    millimetres (so its YAML sets scale and up_axis)
  hex_block.stl + hex_block.yaml    a hexagonal prism, ASCII STL, z-up in metres, one colour

Standard library only; the same bytes on every run.  Usage: make_example_objects.py OUT_DIR
"""
import math
import os
import struct
import sys
import zlib


def png(width, height, pixel):
    """PNG bytes of an RGB image; pixel(x, y) -> (r, g, b), y = 0 the top row."""
    rows = b"".join(b"\0" + bytes(c for x in range(width) for c in pixel(x, y))
                    for y in range(height))

    def chunk(kind, data):
        return (struct.pack(">I", len(data)) + kind + data +
                struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))
    header = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) +
            chunk(b"IDAT", zlib.compress(rows, 9)) + chunk(b"IEND", b""))


def vase_texture(x, y):
    """Terracotta with cream bands and a blue zig-zag (u = x across, v = up the profile)."""
    v = 1.0 - y / 128.0
    zigzag = 0.55 + 0.05 * abs(((x / 16.0) % 2.0) - 1.0) * 2.0 - 0.05
    if abs(v - zigzag) < 0.035:
        return (40, 70, 170)
    if int(v * 10) % 3 == 0:
        return (235, 220, 180)
    return (190, 90, 50)


def vase_obj(segments=48):
    """Profile (radius, height) in mm revolved about +y; u around, v along the profile."""
    profile = [(0, 0), (34, 0), (42, 25), (46, 60), (38, 100), (24, 130), (21, 148), (27, 160),
               (0, 160)]
    lengths = [0.0]
    for (r0, h0), (r1, h1) in zip(profile, profile[1:]):
        lengths.append(lengths[-1] + math.hypot(r1 - r0, h1 - h0))
    lines = ["# vase: y-up, millimetres (make_example_objects.py)"]
    for r, h in profile:
        for j in range(segments + 1):  # the seam repeats the first column with u = 1
            a = 2 * math.pi * j / segments
            lines.append(f"v {r * math.cos(a):.4f} {h:.4f} {-r * math.sin(a):.4f}")
    for i in range(len(profile)):
        for j in range(segments + 1):
            lines.append(f"vt {j / segments:.5f} {lengths[i] / lengths[-1]:.5f}")
    row = segments + 1
    for i in range(len(profile) - 1):
        for j in range(segments):
            a, b = i * row + j + 1, i * row + j + 2          # this ring (1-based)
            c, d = a + row, b + row                          # the next ring up
            if i == 0:                                       # bottom pole: one triangle
                lines.append(f"f {a}/{a} {d}/{d} {c}/{c}")
            elif i == len(profile) - 2:                      # top pole
                lines.append(f"f {a}/{a} {b}/{b} {c}/{c}")
            else:                                            # a quad, split by the reader
                lines.append(f"f {a}/{a} {b}/{b} {d}/{d} {c}/{c}")
    return "\n".join(lines) + "\n"


def hex_block_stl(radius=0.04, height=0.05):
    corners = [(radius * math.cos(math.pi * k / 3), radius * math.sin(math.pi * k / 3))
               for k in range(6)]
    triangles = []
    for k in range(6):
        (x0, y0), (x1, y1) = corners[k], corners[(k + 1) % 6]
        triangles += [((0, 0, 0), (x1, y1, 0), (x0, y0, 0)),               # bottom, facing down
                      ((0, 0, height), (x0, y0, height), (x1, y1, height)),  # top, facing up
                      ((x0, y0, 0), (x1, y1, 0), (x1, y1, height)),          # side
                      ((x0, y0, 0), (x1, y1, height), (x0, y0, height))]
    out = ["solid hex_block"]
    for t in triangles:
        out += ["  facet normal 0 0 0", "    outer loop"]
        out += [f"      vertex {x:.5f} {y:.5f} {z:.5f}" for x, y, z in t]
        out += ["    endloop", "  endfacet"]
    return "\n".join(out + ["endsolid hex_block"]) + "\n"


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    out = sys.argv[1]
    os.makedirs(out, exist_ok=True)
    files = {
        "vase.obj": vase_obj(),
        "vase.yaml": ("mesh: vase.obj\ntexture: vase.png\ncategory: vase\nmass: 0.35\n"
                      "scale: 0.001          # millimetres to metres\n"
                      "up_axis: +y           # modelled y-up\n"),
        "hex_block.stl": hex_block_stl(),
        "hex_block.yaml": ("mesh: hex_block.stl\ncategory: block\nmass: 0.15\nfriction: 0.6\n"
                           "colour: \"#3a7bd5\"\nid: 1100\n"),
    }
    for name, text in files.items():
        with open(os.path.join(out, name), "w") as f:
            f.write(text)
    with open(os.path.join(out, "vase.png"), "wb") as f:
        f.write(png(256, 128, vase_texture))
    print(f"wrote {len(files) + 1} files to {out}")


if __name__ == "__main__":
    main()
