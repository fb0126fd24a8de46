// Geometry helpers of the lab props (private to libsim): a prop's frame on the floor or a wall,
// and a writer of its geoms, textured panels and lights in that frame.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <opencv2/core.hpp>
#include <random>
#include <sstream>
#include <string>

#include "sim/lab/lab_spec.hpp"
#include "sim/model/mjcf_fragment.hpp"

namespace icub::sim::detail {

// Seeded numbers for a prop's look (std::mt19937_64; the same on every standard library).
class LookRandom {
 public:
  explicit LookRandom(std::uint64_t seed) : engine_(seed * 0xd1342543de82ef95ull + 0x7ab) {}
  double uniform(double low, double high) {
    const double unit = static_cast<double>(engine_() >> 11) / 9007199254740992.0;  // [0, 1)
    return low + (high - low) * unit;
  }
  int integer(int low, int high) {  // [low, high]
    return low + static_cast<int>(engine_() % static_cast<std::uint64_t>(high - low + 1));
  }
  Eigen::Vector3d tint(const Eigen::Vector3d& colour, double amplitude) {
    Eigen::Vector3d c = colour;
    const double shade = uniform(-amplitude, amplitude);
    for (int i = 0; i < 3; ++i) c[i] = std::clamp(c[i] + shade + uniform(-0.02, 0.02), 0.0, 1.0);
    return c;
  }

 private:
  std::mt19937_64 engine_;
};

// Writes one prop: geoms "lab_<name>_<k>" in the prop frame (x its front, z up, origin on the
// floor or the wall), visual only.
class PropWriter {
 public:
  PropWriter(MjcfFragment& fragment, const std::string& name, const Eigen::Vector3d& origin,
             double yaw);
  const std::string& prefix() const { return prefix_; }
  Eigen::Vector3d world(const Eigen::Vector3d& local) const;

  // A box centred at `centre` with half extents `half`, coloured `rgb`.
  void box(const Eigen::Vector3d& centre, const Eigen::Vector3d& half, const Eigen::Vector3d& rgb,
           const std::string& extra = "");
  // A vertical cylinder.
  void cylinder(const Eigen::Vector3d& centre, double radius, double half_height,
                const Eigen::Vector3d& rgb);
  // A box whose front (+x) face shows `image` upright; `emission` in [0, 1] (lit screens).
  void panel(const Eigen::Vector3d& centre, const Eigen::Vector3d& size, const cv::Mat& image,
             double emission);
  // Another fragment (a catalogue object), appended as is.
  void append(const MjcfFragment& other) { fragment_.append(other); }
  // A light at a local point shining along a world direction.
  void light(const Eigen::Vector3d& local, const Eigen::Vector3d& direction,
             const Eigen::Vector3d& diffuse, bool directional);

 private:
  MjcfFragment& fragment_;
  std::string prefix_;
  Eigen::Vector3d origin_;
  double yaw_;
  int count_ = 0;
  std::ostringstream body_;

 public:
  ~PropWriter();  // appends the geoms to the fragment's worldbody
};

// The floor props (lab_furniture.cpp). `shelf_objects`: bodies of catalogue objects placed.
void write_desk(const LabProp& prop, PropWriter& writer);
void write_monitor(const LabProp& prop, PropWriter& writer);
void write_chair(const LabProp& prop, PropWriter& writer);
void write_cabinet(const LabProp& prop, PropWriter& writer);
void write_shelf(const LabProp& prop, PropWriter& writer, const std::string& field,
                 int object_mesh_segments, std::vector<std::string>& shelf_objects);

}  // namespace icub::sim::detail
