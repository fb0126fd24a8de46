// Minimum-jerk profile — the smooth point-to-point motion of the iCub's gaze and Cartesian
// controllers (Flash & Hogan): s(τ) = 10τ³ − 15τ⁴ + 6τ⁵ for τ = elapsed / duration in [0, 1],
// zero velocity and acceleration at both ends.
//
//   double q = start + (goal - start) * minimum_jerk(t - t0, duration);
#pragma once

#include <algorithm>

namespace icub::sim {

inline double minimum_jerk(double elapsed, double duration) {
  if (!(duration > 0.0)) return 1.0;
  const double tau = std::clamp(elapsed / duration, 0.0, 1.0);
  return tau * tau * tau * (10.0 + tau * (-15.0 + 6.0 * tau));
}

}  // namespace icub::sim
