// Mesh file reader — Wavefront OBJ and STL (binary and ASCII) files of user objects read into a
// Mesh (procedural_mesh.hpp): triangles with one uv per vertex, in the file's own units and axes.
//
// OBJ: `v x y z [w]`, `vt u [v [w]]`, `vn x y z` and `f` with `v`, `v/vt`, `v//vn` or `v/vt/vn`
// corners, 1-based or negative (relative to the end so far) indices; polygons become triangle
// fans; other statements (o, g, s, usemtl, mtllib, l, p) are ignored. Each distinct (v, vt) pair
// becomes one vertex. Normals are checked but not kept (MuJoCo computes its own).
// STL: binary when the size is exactly 84 + 50 × the header's triangle count, or when the file
// does not start with "solid" followed by a facet; ASCII otherwise. Identical positions are
// welded; STL has no uv (all 0). Triangles that repeat a vertex are dropped.
// Bounded: the file size is checked before reading, vertex and triangle counts while parsing;
// non-finite numbers, bad or out-of-range indices, files without faces and truncated files are
// icub::Error naming the file and the line (OBJ, ASCII STL) or the byte offset (binary STL).
//
//   Mesh m = read_mesh_file("objects/cup.obj");          // by extension: .obj or .stl
//   Mesh s = parse_stl(bytes, "cup.stl", MeshFileLimits{});
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "sim/objects/procedural_mesh.hpp"

namespace icub::sim {

struct MeshFileLimits {
  std::uintmax_t max_file_bytes = 64u << 20;  // 64 MiB
  std::size_t max_vertices = 200'000;         // read positions, and vertices after (v, vt) pairing
  std::size_t max_triangles = 400'000;        // after polygons are split
};

// Reads `path` (".obj" or ".stl", any case); throws icub::Error naming the file.
Mesh read_mesh_file(const std::string& path, const MeshFileLimits& limits = {});

// Parsers of a file's contents; `source` names the file in errors.
Mesh parse_obj(std::string_view text, const std::string& source, const MeshFileLimits& limits);
Mesh parse_stl(std::string_view bytes, const std::string& source, const MeshFileLimits& limits);

}  // namespace icub::sim
