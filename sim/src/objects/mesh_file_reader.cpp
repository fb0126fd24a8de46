#include "sim/objects/mesh_file_reader.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <unordered_map>
#include <vector>

#include "common/error.hpp"

namespace icub::sim {
namespace {

// Coordinates beyond this are refused: no object comes near it, and sums stay finite.
constexpr double kLargestCoordinate = 1e6;

[[noreturn]] void fail_at(const std::string& source, int line, const std::string& field,
                          const std::string& message) {
  Error e(message);
  e.file(source).field(field);
  if (line > 0) e.line(line);
  throw e;
}

std::vector<std::string_view> split_words(std::string_view line) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    if (i > start) words.push_back(line.substr(start, i - start));
  }
  return words;
}

// A finite number within ±kLargestCoordinate, or an error naming the line and the field.
double number(std::string_view word, const std::string& source, int line,
              const std::string& field) {
  std::string_view digits = word;
  if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
  double value = 0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (error != std::errc() || end != digits.data() + digits.size() || digits.empty())
    fail_at(source, line, field, "expected a number, got '" + std::string(word) + "'");
  if (!std::isfinite(value) || std::abs(value) > kLargestCoordinate)
    fail_at(source, line, field,
            "expected a finite number within ±1e6, got '" + std::string(word) + "'");
  return value;
}

// A triangle that repeats a vertex covers no area: dropped.
bool degenerate(const std::array<int, 3>& t) {
  return t[0] == t[1] || t[1] == t[2] || t[0] == t[2];
}

// One corner of an OBJ face: 0-based position and uv indices (uv −1: none), resolved later.
struct Corner {
  long long position = 0;
  long long uv = -1;
};

class ObjReader {
 public:
  ObjReader(const std::string& source, const MeshFileLimits& limits)
      : source_(source), limits_(limits) {}

  Mesh read(std::string_view text) {
    int line_number = 0;
    for (std::size_t start = 0; start < text.size();) {
      const std::size_t end = std::min(text.find('\n', start), text.size());
      ++line_number;
      line(text.substr(start, end - start), line_number);
      start = end + 1;
    }
    if (triangles_.empty()) fail_at(source_, 0, "f", "the file has no faces");
    return build();
  }

 private:
  void line(std::string_view text, int n) {
    if (const std::size_t hash = text.find('#'); hash != std::string_view::npos)
      text = text.substr(0, hash);
    const std::vector<std::string_view> words = split_words(text);
    if (words.empty()) return;
    const std::string_view kind = words[0];
    if (kind == "v") {
      if (words.size() < 4 || words.size() > 7)  // x y z, optional w or vertex colour r g b
        fail_at(source_, n, "v", "expected 'v x y z'");
      if (positions_.size() >= limits_.max_vertices)
        fail_at(source_, n, "v", "more than " + std::to_string(limits_.max_vertices) + " vertices");
      Eigen::Vector3d p;
      for (int k = 0; k < 3; ++k) p[k] = number(words[std::size_t(k) + 1], source_, n, "v");
      for (std::size_t k = 4; k < words.size(); ++k) number(words[k], source_, n, "v");
      positions_.push_back(p);
    } else if (kind == "vt") {
      if (words.size() < 2 || words.size() > 4) fail_at(source_, n, "vt", "expected 'vt u v'");
      if (uvs_.size() >= limits_.max_vertices)
        fail_at(source_, n, "vt",
                "more than " + std::to_string(limits_.max_vertices) + " texture coordinates");
      Eigen::Vector2d uv(number(words[1], source_, n, "vt"),
                         words.size() > 2 ? number(words[2], source_, n, "vt") : 0.0);
      if (words.size() > 3) number(words[3], source_, n, "vt");
      uvs_.push_back(uv);
    } else if (kind == "vn") {
      if (words.size() != 4) fail_at(source_, n, "vn", "expected 'vn x y z'");
      for (std::size_t k = 1; k < 4; ++k) number(words[k], source_, n, "vn");
      if (normals_ >= limits_.max_vertices)
        fail_at(source_, n, "vn", "more than " + std::to_string(limits_.max_vertices) + " normals");
      ++normals_;
    } else if (kind == "f") {
      face(words, n);
    }
    // o, g, s, usemtl, mtllib, l, p and unknown statements carry nothing a collision mesh needs.
  }

  // Resolves an OBJ index (1-based, or negative from the end) against `count` entries.
  long long index(std::string_view word, std::size_t count, int n, const char* what) const {
    long long value = 0;
    const auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), value);
    if (error != std::errc() || end != word.data() + word.size() || word.empty())
      fail_at(source_, n, "f",
              std::string("expected a ") + what + " index, got '" + std::string(word) + "'");
    const long long size = static_cast<long long>(count);
    const long long resolved = value > 0 ? value - 1 : size + value;
    if (value == 0 || resolved < 0 || resolved >= size)
      fail_at(source_, n, "f",
              std::string(what) + " index " + std::string(word) + " is out of range (" +
                  std::to_string(size) + " so far)");
    return resolved;
  }

  void face(const std::vector<std::string_view>& words, int n) {
    if (words.size() < 4) fail_at(source_, n, "f", "a face needs at least 3 corners");
    std::vector<Corner> corners;
    for (std::size_t k = 1; k < words.size(); ++k) {
      const std::string_view w = words[k];
      const std::size_t slash = w.find('/');
      Corner c;
      c.position = index(w.substr(0, slash), positions_.size(), n, "vertex");
      if (slash != std::string_view::npos) {
        const std::string_view rest = w.substr(slash + 1);
        const std::size_t second = rest.find('/');
        const std::string_view uv = rest.substr(0, second);
        if (!uv.empty()) c.uv = index(uv, uvs_.size(), n, "texture coordinate");
        if (second != std::string_view::npos) {
          const std::string_view normal = rest.substr(second + 1);
          if (normal.find('/') != std::string_view::npos)
            fail_at(source_, n, "f", "a corner has at most v/vt/vn");
          if (!normal.empty()) index(normal, normals_, n, "normal");
        }
      }
      corners.push_back(c);
    }
    for (std::size_t k = 1; k + 1 < corners.size(); ++k) {
      if (triangles_.size() >= limits_.max_triangles)
        fail_at(source_, n, "f",
                "more than " + std::to_string(limits_.max_triangles) + " triangles");
      triangles_.push_back({corners[0], corners[k], corners[k + 1]});
      lines_.push_back(n);
    }
  }

  Mesh build() const {
    Mesh mesh;
    std::unordered_map<long long, int> vertex_of;  // key: position × (uv count + 1) + uv + 1
    const long long stride = static_cast<long long>(uvs_.size()) + 1;
    for (std::size_t t = 0; t < triangles_.size(); ++t) {
      std::array<int, 3> triangle{};
      for (int k = 0; k < 3; ++k) {
        const Corner& c = triangles_[t][std::size_t(k)];
        const long long key = c.position * stride + c.uv + 1;
        auto [it, added] = vertex_of.emplace(key, static_cast<int>(mesh.positions.size()));
        if (added) {
          if (mesh.positions.size() >= limits_.max_vertices)
            fail_at(source_, lines_[t], "f",
                    "more than " + std::to_string(limits_.max_vertices) +
                        " distinct (vertex, texture coordinate) pairs");
          mesh.positions.push_back(positions_[std::size_t(c.position)]);
          mesh.uvs.push_back(c.uv >= 0 ? uvs_[std::size_t(c.uv)] : Eigen::Vector2d::Zero());
        }
        triangle[std::size_t(k)] = it->second;
      }
      if (!degenerate(triangle)) mesh.triangles.push_back(triangle);
    }
    if (mesh.triangles.empty()) fail_at(source_, 0, "f", "every face is degenerate");
    return mesh;
  }

  const std::string& source_;
  const MeshFileLimits& limits_;
  std::vector<Eigen::Vector3d> positions_;
  std::vector<Eigen::Vector2d> uvs_;
  std::size_t normals_ = 0;
  std::vector<std::array<Corner, 3>> triangles_;
  std::vector<int> lines_;  // the line of each triangle's face, for late errors
};

// STL triangles share no indices: identical positions become one vertex.
class WeldedMesh {
 public:
  WeldedMesh(const std::string& source, const MeshFileLimits& limits)
      : source_(source), limits_(limits) {}

  void add(const std::array<Eigen::Vector3d, 3>& corners, int line, const std::string& field) {
    if (mesh_.triangles.size() >= limits_.max_triangles)
      fail_at(source_, line, field,
              "more than " + std::to_string(limits_.max_triangles) + " triangles");
    std::array<int, 3> triangle{};
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d& p = corners[std::size_t(k)];
      auto [it, added] = index_.emplace(std::array<double, 3>{p.x(), p.y(), p.z()},
                                        static_cast<int>(mesh_.positions.size()));
      if (added) {
        if (mesh_.positions.size() >= limits_.max_vertices)
          fail_at(source_, line, field,
                  "more than " + std::to_string(limits_.max_vertices) + " vertices");
        mesh_.positions.push_back(p);
        mesh_.uvs.emplace_back(0, 0);
      }
      triangle[std::size_t(k)] = it->second;
    }
    if (!degenerate(triangle)) mesh_.triangles.push_back(triangle);
  }
  Mesh take() {
    if (mesh_.triangles.empty())
      fail_at(source_, 0, "facet", "the file has no triangles (or only degenerate ones)");
    return std::move(mesh_);
  }

 private:
  const std::string& source_;
  const MeshFileLimits& limits_;
  std::map<std::array<double, 3>, int> index_;
  Mesh mesh_;
};

Mesh parse_binary_stl(std::string_view bytes, const std::string& source,
                      const MeshFileLimits& limits) {
  if (bytes.size() < 84)
    fail_at(source, 0, "header",
            "truncated binary STL: " + std::to_string(bytes.size()) +
                " bytes, the header alone takes 84");
  std::uint32_t count = 0;
  std::memcpy(&count, bytes.data() + 80, 4);  // little-endian, as every supported machine
  if (count > limits.max_triangles)
    fail_at(source, 0, "triangle count",
            "the header announces " + std::to_string(count) + " triangles, more than " +
                std::to_string(limits.max_triangles));
  const std::uint64_t needed = 84 + 50ull * count;
  if (bytes.size() != needed)
    fail_at(source, 0, "triangle count",
            std::string(bytes.size() < needed ? "truncated" : "oversized") +
                " binary STL: the header announces " + std::to_string(count) + " triangles (" +
                std::to_string(needed) + " bytes), the file has " + std::to_string(bytes.size()));
  WeldedMesh mesh(source, limits);
  for (std::uint32_t t = 0; t < count; ++t) {
    const char* record = bytes.data() + 84 + 50ull * t;
    std::array<Eigen::Vector3d, 3> corners;
    for (int k = 0; k < 3; ++k) {
      for (int axis = 0; axis < 3; ++axis) {
        float value = 0;
        std::memcpy(&value, record + 12 + 12 * k + 4 * axis, 4);
        if (!std::isfinite(value) || std::abs(value) > kLargestCoordinate)
          fail_at(source, 0, "triangle " + std::to_string(t),
                  "non-finite or huge coordinate at byte " +
                      std::to_string(84 + 50ull * t + 12 + 12 * k + 4 * axis));
        corners[std::size_t(k)][axis] = value;
      }
    }
    mesh.add(corners, 0, "triangle " + std::to_string(t));
  }
  return mesh.take();
}

Mesh parse_ascii_stl(std::string_view text, const std::string& source,
                     const MeshFileLimits& limits) {
  WeldedMesh mesh(source, limits);
  std::array<Eigen::Vector3d, 3> corners;
  int in_loop = -1;  // corners read in the current loop; −1 outside a loop
  bool ended = false;
  int line_number = 0;
  for (std::size_t start = 0; start < text.size();) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    ++line_number;
    const std::vector<std::string_view> words = split_words(text.substr(start, end - start));
    start = end + 1;
    if (words.empty()) continue;
    const std::string_view kind = words[0];
    if (kind == "vertex") {
      if (in_loop < 0) fail_at(source, line_number, "vertex", "a vertex outside 'outer loop'");
      if (in_loop >= 3) fail_at(source, line_number, "vertex", "a loop has exactly 3 vertices");
      if (words.size() != 4) fail_at(source, line_number, "vertex", "expected 'vertex x y z'");
      for (int k = 0; k < 3; ++k)
        corners[std::size_t(in_loop)][k] =
            number(words[std::size_t(k) + 1], source, line_number, "vertex");
      ++in_loop;
    } else if (kind == "outer") {
      if (in_loop >= 0) fail_at(source, line_number, "outer loop", "a loop inside a loop");
      in_loop = 0;
    } else if (kind == "endloop") {
      if (in_loop != 3) fail_at(source, line_number, "endloop", "a loop has exactly 3 vertices");
      mesh.add(corners, line_number, "facet");
      in_loop = -1;
    } else if (kind == "facet") {
      if (words.size() != 5 || words[1] != "normal")
        fail_at(source, line_number, "facet", "expected 'facet normal nx ny nz'");
      for (std::size_t k = 2; k < 5; ++k) number(words[k], source, line_number, "facet normal");
    } else if (kind == "endsolid") {
      ended = true;
      break;
    } else if (kind != "solid" && kind != "endfacet") {
      fail_at(source, line_number, std::string(kind.substr(0, 32)), "unknown ASCII STL statement");
    }
  }
  if (in_loop >= 0 || !ended)
    fail_at(source, line_number, "endsolid", "truncated ASCII STL: no 'endsolid'");
  return mesh.take();
}

std::string lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

}  // namespace

Mesh parse_obj(std::string_view text, const std::string& source, const MeshFileLimits& limits) {
  if (text.size() > limits.max_file_bytes)
    fail_at(source, 0, "size", "larger than " + std::to_string(limits.max_file_bytes) + " bytes");
  return ObjReader(source, limits).read(text);
}

Mesh parse_stl(std::string_view bytes, const std::string& source, const MeshFileLimits& limits) {
  if (bytes.size() > limits.max_file_bytes)
    fail_at(source, 0, "size", "larger than " + std::to_string(limits.max_file_bytes) + " bytes");
  if (bytes.size() >= 84) {
    std::uint32_t count = 0;
    std::memcpy(&count, bytes.data() + 80, 4);
    if (bytes.size() == 84 + 50ull * count) return parse_binary_stl(bytes, source, limits);
  }
  // Binary headers may start with "solid" too: ASCII only when a facet follows.
  const bool ascii = bytes.substr(0, 5) == "solid" &&
                     bytes.substr(0, 1024).find("facet") != std::string_view::npos;
  return ascii ? parse_ascii_stl(bytes, source, limits) : parse_binary_stl(bytes, source, limits);
}

Mesh read_mesh_file(const std::string& path, const MeshFileLimits& limits) {
  const std::string extension = lower(std::filesystem::path(path).extension().string());
  if (extension != ".obj" && extension != ".stl")
    fail_at(path, 0, "mesh", "a mesh file must be .obj or .stl");
  std::error_code error;
  const std::uintmax_t size = std::filesystem::file_size(path, error);
  if (error) fail_at(path, 0, "mesh", "cannot read the mesh file: " + error.message());
  if (size > limits.max_file_bytes)
    fail_at(path, 0, "mesh",
            "the mesh file has " + std::to_string(size) + " bytes, more than " +
                std::to_string(limits.max_file_bytes));
  std::ifstream in(path, std::ios::binary);
  std::string bytes(static_cast<std::size_t>(size), '\0');
  if (!in.read(bytes.data(), static_cast<std::streamsize>(size)))
    fail_at(path, 0, "mesh", "cannot read the mesh file");
  return extension == ".obj" ? parse_obj(bytes, path, limits) : parse_stl(bytes, path, limits);
}

}  // namespace icub::sim
