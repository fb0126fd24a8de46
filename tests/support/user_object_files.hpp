// Files of user objects that tests write themselves (no binary fixtures): a textured OBJ box
// with quads and negative indices, binary and ASCII STL boxes, solid-colour PNG textures and
// the objects' YAML files.
#pragma once

#include <array>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace icub::testing {

inline void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// Box corners (low + bits · extent): corner i has x from bit 0, y from bit 1, z from bit 2.
inline std::array<std::array<double, 3>, 8> box_corners(const std::array<double, 3>& low,
                                                        const std::array<double, 3>& extent) {
  std::array<std::array<double, 3>, 8> corners{};
  for (int i = 0; i < 8; ++i)
    for (int k = 0; k < 3; ++k) corners[i][k] = low[k] + ((i >> k) & 1) * extent[k];
  return corners;
}

// The six faces as outward counter-clockwise quads of box_corners indices.
inline const std::array<std::array<int, 4>, 6>& box_quads() {
  static const std::array<std::array<int, 4>, 6> quads{
      {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}}};
  return quads;
}

// An OBJ box: quads with v/vt/vn corners, the first three faces with positive indices, the
// others with negative ones; every face maps the whole texture.
inline std::string box_obj(const std::array<double, 3>& low, const std::array<double, 3>& extent) {
  std::ostringstream out;
  out << "# a box written by the test\no box\n";
  for (const auto& c : box_corners(low, extent))
    out << "v " << c[0] << ' ' << c[1] << ' ' << c[2] << '\n';
  out << "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\n";
  for (std::size_t f = 0; f < 6; ++f) {
    out << 'f';
    for (int k = 0; k < 4; ++k) {
      const int v = box_quads()[f][std::size_t(k)];
      if (f < 3)
        out << ' ' << v + 1 << '/' << k + 1 << "/1";
      else
        out << ' ' << v - 8 << '/' << k - 4 << "/-1";
    }
    out << '\n';
  }
  return out.str();
}

using Triangle = std::array<std::array<double, 3>, 3>;

inline std::vector<Triangle> box_triangles(const std::array<double, 3>& low,
                                           const std::array<double, 3>& extent,
                                           bool clockwise = false) {
  const auto corners = box_corners(low, extent);
  std::vector<Triangle> triangles;
  for (const auto& q : box_quads()) {
    for (const std::array<int, 3>& t :
         {std::array<int, 3>{q[0], q[1], q[2]}, std::array<int, 3>{q[0], q[2], q[3]}}) {
      Triangle triangle{corners[t[0]], corners[t[1]], corners[t[2]]};
      if (clockwise) std::swap(triangle[1], triangle[2]);
      triangles.push_back(triangle);
    }
  }
  return triangles;
}

inline std::string binary_stl(const std::vector<Triangle>& triangles) {
  std::string bytes(80, ' ');
  bytes.replace(0, 14, "binary by test");
  const auto put = [&](const void* data, std::size_t n) {
    bytes.append(static_cast<const char*>(data), n);
  };
  const std::uint32_t count = static_cast<std::uint32_t>(triangles.size());
  put(&count, 4);
  for (const Triangle& t : triangles) {
    const float normal[3] = {0, 0, 0};
    put(normal, 12);
    for (const auto& corner : t) {
      for (double c : corner) {
        const float value = static_cast<float>(c);
        put(&value, 4);
      }
    }
    const std::uint16_t attributes = 0;
    put(&attributes, 2);
  }
  return bytes;
}

inline std::string ascii_stl(const std::vector<Triangle>& triangles) {
  std::ostringstream out;
  out << "solid test\n";
  for (const Triangle& t : triangles) {
    out << "  facet normal 0 0 0\n    outer loop\n";
    for (const auto& c : t) out << "      vertex " << c[0] << ' ' << c[1] << ' ' << c[2] << '\n';
    out << "    endloop\n  endfacet\n";
  }
  out << "endsolid test\n";
  return out.str();
}

// A solid-colour PNG (BGR order, as OpenCV's).
inline void write_png(const std::filesystem::path& path, const cv::Scalar& bgr, int side = 64) {
  cv::imwrite(path.string(), cv::Mat(side, side, CV_8UC3, bgr));
}

}  // namespace icub::testing
