#include "model/scene_surfaces.hpp"

#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "common/error.hpp"

namespace icub::sim::detail {
namespace {

constexpr int kTextureSize = 256;

cv::Vec3b to_bgr(const Eigen::Vector3d& colour) {
  auto channel = [](double c) {
    return static_cast<uchar>(std::lround(255.0 * std::clamp(c, 0.0, 1.0)));
  };
  return {channel(colour.z()), channel(colour.y()), channel(colour.x())};
}

// Wood: the base colour darkened along wavy grain lines running in x, with fine noise.
cv::Mat wood_texture(const Eigen::Vector3d& colour, unsigned seed) {
  cv::RNG rng(seed * 2654435761u + 17u);
  cv::Mat noise(kTextureSize, kTextureSize, CV_32F);
  rng.fill(noise, cv::RNG::NORMAL, 0.0, 1.0);
  cv::Mat smooth;
  cv::GaussianBlur(noise, smooth, cv::Size(0, 0), 9.0, 2.0);
  cv::normalize(smooth, smooth, -1.0, 1.0, cv::NORM_MINMAX);
  cv::Mat image(kTextureSize, kTextureSize, CV_8UC3);
  const double phase = rng.uniform(0.0, 2.0 * CV_PI);
  for (int y = 0; y < kTextureSize; ++y) {
    for (int x = 0; x < kTextureSize; ++x) {
      // Grain: rings around a far-away centre, warped by smooth noise.
      const double t = 0.18 * y + 6.0 * smooth.at<float>(y, x) + 0.6 * std::sin(0.03 * x + phase);
      const double grain = 0.5 + 0.5 * std::sin(t);
      const double shade = 0.78 + 0.22 * std::pow(grain, 3.0) + 0.04 * noise.at<float>(y, x);
      image.at<cv::Vec3b>(y, x) = to_bgr(colour * std::clamp(shade, 0.0, 1.2));
    }
  }
  return image;
}

// Noise: the base colour with blurred speckle of ±15 %.
cv::Mat noise_texture(const Eigen::Vector3d& colour, unsigned seed) {
  cv::RNG rng(seed * 2246822519u + 3u);
  cv::Mat noise(kTextureSize, kTextureSize, CV_32F);
  rng.fill(noise, cv::RNG::NORMAL, 0.0, 1.0);
  cv::GaussianBlur(noise, noise, cv::Size(0, 0), 1.5);
  cv::normalize(noise, noise, -1.0, 1.0, cv::NORM_MINMAX);
  cv::Mat image(kTextureSize, kTextureSize, CV_8UC3);
  for (int y = 0; y < kTextureSize; ++y) {
    for (int x = 0; x < kTextureSize; ++x) {
      image.at<cv::Vec3b>(y, x) = to_bgr(colour * (1.0 + 0.15 * noise.at<float>(y, x)));
    }
  }
  return image;
}

std::string png_bytes(const cv::Mat& image, const std::string& name) {
  std::vector<uchar> bytes;
  if (!cv::imencode(".png", image, bytes)) throw Error("cannot encode texture " + name);
  return {bytes.begin(), bytes.end()};
}

}  // namespace

std::string mjcf_numbers(std::initializer_list<double> values) {
  std::ostringstream out;
  out.precision(9);
  bool first = true;
  for (double v : values) {
    out << (first ? "" : " ") << v;
    first = false;
  }
  return out.str();
}

MjcfFragment surface_material(const std::string& name, const SurfaceSpec& surface, unsigned seed,
                              double reflectance) {
  MjcfFragment fragment;
  const Eigen::Vector3d& c = surface.colour;
  const double repeat = 1.0 / surface.texture_scale;
  std::ostringstream assets;
  if (surface.texture == "plain") {
    assets << "<material name=\"" << name << "\" rgba=\""
           << mjcf_numbers({c.x(), c.y(), c.z(), 1.0}) << "\" reflectance=\"" << reflectance
           << "\"/>\n";
  } else {
    if (surface.texture == "checker") {
      const Eigen::Vector3d dark = 0.7 * c;
      assets << "<texture name=\"" << name << "_texture\" type=\"2d\" builtin=\"checker\" rgb1=\""
             << mjcf_numbers({c.x(), c.y(), c.z()}) << "\" rgb2=\""
             << mjcf_numbers({dark.x(), dark.y(), dark.z()})
             << "\" width=\"64\" height=\"64\" mark=\"none\"/>\n";
    } else {
      const cv::Mat image =
          surface.texture == "wood" ? wood_texture(c, seed) : noise_texture(c, seed);
      const std::string file = name + ".png";
      fragment.files.emplace_back(file, png_bytes(image, file));
      assets << "<texture name=\"" << name << "_texture\" type=\"2d\" file=\"" << file << "\"/>\n";
    }
    // texuniform: texrepeat counts repetitions per metre (the checker holds 2×2 squares).
    const double per_metre = surface.texture == "checker" ? repeat / 2.0 : repeat;
    assets << "<material name=\"" << name << "\" texture=\"" << name
           << "_texture\" texuniform=\"true\" texrepeat=\"" << mjcf_numbers({per_metre, per_metre})
           << "\" reflectance=\"" << reflectance << "\"/>\n";
  }
  fragment.assets = assets.str();
  return fragment;
}

MjcfFragment room_fragment(const RoomSpec& room, unsigned seed) {
  MjcfFragment fragment = surface_material("room_floor", room.floor, seed + 1, 0.1);
  fragment.append(surface_material("room_walls", room.walls, seed + 2, 0.0));
  const double e = room.half_extent;
  const double h = room.wall_height / 2.0;
  const double t = 0.02;  // wall half-thickness
  std::ostringstream body;
  body << "<geom name=\"room_floor\" type=\"plane\" size=\"" << mjcf_numbers({e, e, 0.1})
       << "\" material=\"room_floor\"/>\n";
  // Walls: visual only (nothing in the scene reaches them), so they cost no collision checks.
  // MuJoCo maps a 2D texture onto a box from its local x and y, so each wall is turned to have
  // its face in the room in its local x–y plane (local z along the wall's normal); upright, a
  // textured wall showed the texture's one row stretched into vertical streaks.
  const struct {
    const char* name;
    double x, y;
    const char* quat;
  } walls[] = {{"room_wall_front", e + t, 0, "0.5 0.5 0.5 0.5"},  // local x, y, z → world y, z, x
               {"room_wall_back", -e - t, 0, "0.5 0.5 0.5 0.5"},
               {"room_wall_left", 0, e + t, "0.70710678 0.70710678 0 0"},  // → world x, z, −y
               {"room_wall_right", 0, -e - t, "0.70710678 0.70710678 0 0"}};
  for (const auto& wall : walls) {
    body << "<geom name=\"" << wall.name << "\" type=\"box\" pos=\""
         << mjcf_numbers({wall.x, wall.y, h}) << "\" quat=\"" << wall.quat << "\" size=\""
         << mjcf_numbers({e, h, t})
         << "\" material=\"room_walls\" contype=\"0\" conaffinity=\"0\"/>\n";
  }
  fragment.worldbody = body.str();
  return fragment;
}

MjcfFragment table_fragment(const TableSpec& table, unsigned seed) {
  MjcfFragment fragment = surface_material("table_surface", table.surface, seed + 3, 0.05);
  const double sx = table.size.x() / 2.0;
  const double sy = table.size.y() / 2.0;
  const double st = table.thickness / 2.0;
  const double leg_length = table.height - table.thickness;
  const double leg = 0.025;  // leg half-width
  std::ostringstream body;
  body << "<body name=\"table\" pos=\""
       << mjcf_numbers({table.position.x(), table.position.y(), table.height - st}) << "\">\n"
       << "  <geom name=\"table_top\" type=\"box\" size=\"" << mjcf_numbers({sx, sy, st})
       << "\" material=\"table_surface\" friction=\"0.8 0.005 0.0001\"/>\n";
  int index = 0;
  for (double x : {-1.0, 1.0}) {
    for (double y : {-1.0, 1.0}) {
      body << "  <geom name=\"table_leg_" << index++ << "\" type=\"box\" pos=\""
           << mjcf_numbers({x * (sx - 2 * leg), y * (sy - 2 * leg), -st - leg_length / 2.0})
           << "\" size=\"" << mjcf_numbers({leg, leg, leg_length / 2.0})
           << "\" rgba=\"0.25 0.22 0.2 1\" contype=\"0\" conaffinity=\"0\"/>\n";
    }
  }
  body << "</body>\n";
  fragment.worldbody = body.str();
  return fragment;
}

MjcfFragment lights_fragment(const std::vector<LightSpec>& lights) {
  MjcfFragment fragment;
  std::ostringstream body;
  for (size_t i = 0; i < lights.size(); ++i) {
    const LightSpec& light = lights[i];
    const Eigen::Vector3d diffuse = light.intensity * light.colour;
    const Eigen::Vector3d specular = 0.3 * light.intensity * light.colour;
    const Eigen::Vector3d d = light.direction.normalized();
    body << "<light name=\"light_" << i << "\" pos=\""
         << mjcf_numbers({light.position.x(), light.position.y(), light.position.z()})
         << "\" dir=\"" << mjcf_numbers({d.x(), d.y(), d.z()}) << "\" diffuse=\""
         << mjcf_numbers({diffuse.x(), diffuse.y(), diffuse.z()}) << "\" specular=\""
         << mjcf_numbers({specular.x(), specular.y(), specular.z()}) << "\" castshadow=\""
         << (light.cast_shadow ? "true" : "false") << "\"/>\n";
  }
  fragment.worldbody = body.str();
  return fragment;
}

}  // namespace icub::sim::detail
