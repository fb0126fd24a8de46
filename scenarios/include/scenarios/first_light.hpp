// First light: the shortest end-to-end path through the twin — compile a table-top scene in
// MuJoCo, let an object fall onto the table, render the camera view off-screen, and hand the frame
// to the recognition side's image preparation. `icub-twin demo` runs it until the on-the-fly
// scenario lands.
#pragma once

#include <opencv2/core.hpp>
#include <string>

namespace icub::scenarios {

struct FirstLightResult {
  cv::Mat rgb;                   // the rendered frame, 8-bit BGR, top row first
  double simulated_seconds = 0;  // physics time simulated before rendering
  double object_height_m = 0;    // height of the dropped object's centre when rendered
  double mean_intensity = 0;     // mean grey level of the frame in [0,1]
  std::string gl_renderer;       // the GL renderer that drew it
};

FirstLightResult run_first_light(int width, int height);

}  // namespace icub::scenarios
