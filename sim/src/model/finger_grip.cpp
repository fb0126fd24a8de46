// Finger grip (model/finger_grip.hpp): bisection of each joint's bend against ray contacts.
#include "model/finger_grip.hpp"

#include <cmath>

namespace icub::sim::detail {
namespace {

constexpr int kBisections = 8;  // a bend to 1.75 / 2⁸ rad: under 0.5 mm at a 6 cm lever

Eigen::Vector3d direction(const FingerChain& f, double angle) {
  return std::cos(angle) * f.open + std::sin(angle) * f.closing;
}

// The first phalanx from `first` on that touches the surface, or -1. A phalanx touches when its
// inner side (towards where it closes) or its axis to the tip's cap meets the surface.
int touching(const FingerChain& f, const std::array<double, 3>& angles, int first,
             const SurfaceRay& ray) {
  Eigen::Vector3d p = f.knuckle;
  double cumulative = 0.0;
  for (int i = 0; i < 3; ++i) {
    cumulative += angles[static_cast<size_t>(i)];
    const Eigen::Vector3d d = direction(f, cumulative);
    const double length = f.length[static_cast<size_t>(i)];
    if (i >= first) {
      const double r = f.radius[static_cast<size_t>(i)];
      const Eigen::Vector3d inner =
          -std::sin(cumulative) * f.open + std::cos(cumulative) * f.closing;
      const double side = ray(p + r * inner, d);
      const double axis = ray(p, d);
      if ((side >= 0.0 && side <= length) || (axis >= 0.0 && axis <= length + r)) return i;
    }
    p += length * d;
  }
  return -1;
}

}  // namespace

std::array<double, 3> close_finger(const FingerChain& finger, const SurfaceRay& ray, double rest,
                                   double most) {
  std::array<double, 3> angles{rest, rest, rest};
  int joint = 0;
  while (joint < 3) {
    const size_t j = static_cast<size_t>(joint);
    angles[j] = rest;
    int contact = touching(finger, angles, joint, ray);
    if (contact >= 0) {  // touching already at rest: this joint stays open
      joint = contact + 1;
      continue;
    }
    angles[j] = most;
    contact = touching(finger, angles, joint, ray);
    if (contact < 0) {  // closes fully without touching anything
      ++joint;
      continue;
    }
    double lo = rest, hi = most;
    for (int k = 0; k < kBisections; ++k) {
      angles[j] = 0.5 * (lo + hi);
      const int c = touching(finger, angles, joint, ray);
      if (c >= 0) {
        hi = angles[j];
        contact = c;
      } else {
        lo = angles[j];
      }
    }
    angles[j] = hi;  // the first bend found touching: the surface is within the bisection step
    joint = contact + 1;
  }
  return angles;
}

std::array<Eigen::Vector3d, 4> finger_points(const FingerChain& finger,
                                             const std::array<double, 3>& angles) {
  std::array<Eigen::Vector3d, 4> points;
  points[0] = finger.knuckle;
  double cumulative = 0.0;
  for (size_t i = 0; i < 3; ++i) {
    cumulative += angles[i];
    points[i + 1] = points[i] + finger.length[i] * direction(finger, cumulative);
  }
  return points;
}

}  // namespace icub::sim::detail
