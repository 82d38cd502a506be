#pragma once
// Synthetic trajectories with closed-form metrics.
#include <cmath>

#include "lion/io/tum.h"

namespace lion::testing {

/// Straight line along x at speed `v` [m/s], `n` poses every `dt` [s], identity attitude.
inline Trajectory straightLine(std::size_t n, double dt, double v, double t0 = 100.0) {
  Trajectory tr;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = t0 + static_cast<double>(i) * dt;
    tr.push_back({t, makePose(Mat3::Identity(), Vec3(v * (t - t0), 0.0, 0.0))});
  }
  return tr;
}

/// Circle of radius r in the x-y plane at angular rate w, heading tangent, with a
/// sinusoidal height so the trajectory is not planar.
inline Trajectory circle(std::size_t n, double dt, double r, double w, double t0 = 50.0) {
  Trajectory tr;
  for (std::size_t i = 0; i < n; ++i) {
    const double s = static_cast<double>(i) * dt;
    const Vec3 p(r * std::sin(w * s), r * (1.0 - std::cos(w * s)), 0.5 * std::sin(0.3 * s));
    tr.push_back({t0 + s, makePose(expSO3(Vec3(0.0, 0.0, w * s)), p)});
  }
  return tr;
}

}  // namespace lion::testing
