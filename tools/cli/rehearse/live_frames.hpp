// The live view's pictures of a rehearsal: both eyes with the candidates labelled and the free
// camera orbiting the table, JPEG-encoded (what `rehearse --serve` sends and `bench rehearse`
// times).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "cli/rehearse/live_view_server.hpp"
#include "scenarios/rehearsal.hpp"

namespace icub::cli {

// The free camera orbiting the table centre (degrees, metres).
struct Orbit {
  double azimuth = 200, elevation = 35, distance = 1.6;
  Eigen::Vector3d target{0.45, 0.0, 0.6};

  sim::LookAtCamera camera() const;
};

// The orbit around the table of a scene file ("" : the default scene).
Orbit orbit_of(const std::string& scene_path);

struct LiveFrame {
  std::vector<LivePicture> pictures;  // 'L', 'R' and, when asked for, 'F'
  double time = 0;                    // simulated seconds
};
LiveFrame live_frame(scenarios::Rehearsal& rehearsal, const Orbit& orbit, bool free_camera);

// The free camera is refreshed every kFreeCameraEvery-th live frame: it sees the whole scene
// (nothing to cull), so it costs as much as both eyes together.
inline constexpr int kFreeCameraEvery = 2;

}  // namespace icub::cli
