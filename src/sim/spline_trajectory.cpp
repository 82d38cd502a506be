#include "lion/sim/spline_trajectory.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace lion::sim {

SplineTrajectory::SplineTrajectory(double t0, double dt, std::vector<Vec6> control)
    : t0_(t0), dt_(dt), control_(std::move(control)) {
  if (!(dt_ > 0.0)) throw std::invalid_argument("SplineTrajectory: knot spacing must be positive");
  if (control_.empty()) throw std::invalid_argument("SplineTrajectory: no control points");
}

const Vec6& SplineTrajectory::at(long i) const {
  const long n = static_cast<long>(control_.size());
  return control_[static_cast<std::size_t>(std::clamp(i, 0L, n - 1))];
}

void SplineTrajectory::channels(double t, Vec6& value, Vec6& d1, Vec6& d2) const {
  const double s = (t - t0_) / dt_;
  const double s_max = static_cast<double>(control_.size() - 1);
  if (s <= 0.0 || s >= s_max) {
    // Clamped ends: the trajectory builder starts and ends at rest (repeated control
    // points), so the curve is constant before the first and after the last knot.
    const long i = s <= 0.0 ? 0 : static_cast<long>(control_.size() - 1);
    value = (at(i - 1) + 4.0 * at(i) + at(i + 1)) / 6.0;
    d1.setZero();
    d2.setZero();
    return;
  }
  const long i = static_cast<long>(std::floor(s));
  const double u = s - static_cast<double>(i);
  const double u2 = u * u, u3 = u2 * u, mu = 1.0 - u;
  const Vec6& p0 = at(i - 1);
  const Vec6& p1 = at(i);
  const Vec6& p2 = at(i + 1);
  const Vec6& p3 = at(i + 2);
  value = (mu * mu * mu * p0 + (3.0 * u3 - 6.0 * u2 + 4.0) * p1 + (-3.0 * u3 + 3.0 * u2 + 3.0 * u + 1.0) * p2 + u3 * p3) / 6.0;
  d1 = (-0.5 * mu * mu * p0 + (1.5 * u2 - 2.0 * u) * p1 + (-1.5 * u2 + u + 0.5) * p2 + 0.5 * u2 * p3) / dt_;
  d2 = (mu * p0 + (3.0 * u - 2.0) * p1 + (1.0 - 3.0 * u) * p2 + u * p3) / (dt_ * dt_);
}

Mat3 SplineTrajectory::eulerToRotation(double yaw, double pitch, double roll) {
  const double cy = std::cos(yaw), sy = std::sin(yaw);
  const double cp = std::cos(pitch), sp = std::sin(pitch);
  const double cr = std::cos(roll), sr = std::sin(roll);
  Mat3 R;
  R << cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,  //
      sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,   //
      -sp, cp * sr, cp * cr;
  return R;
}

Vec3 SplineTrajectory::eulerRatesToBodyRate(double pitch, double roll, double yaw_dot, double pitch_dot,
                                            double roll_dot) {
  const double cp = std::cos(pitch), sp = std::sin(pitch);
  const double cr = std::cos(roll), sr = std::sin(roll);
  return Vec3(roll_dot - yaw_dot * sp, pitch_dot * cr + yaw_dot * cp * sr, -pitch_dot * sr + yaw_dot * cp * cr);
}

Pose SplineTrajectory::pose(double t) const {
  Vec6 v, d1, d2;
  channels(t, v, d1, d2);
  return makePose(eulerToRotation(v[3], v[4], v[5]), v.head<3>());
}

TrajectoryState SplineTrajectory::evaluate(double t) const {
  Vec6 v, d1, d2;
  channels(t, v, d1, d2);
  TrajectoryState s;
  s.t = t;
  s.T_W_B = makePose(eulerToRotation(v[3], v[4], v[5]), v.head<3>());
  s.v_W = d1.head<3>();
  s.a_W = d2.head<3>();
  s.omega_B = eulerRatesToBodyRate(v[4], v[5], d1[3], d1[4], d1[5]);
  return s;
}

}  // namespace lion::sim
