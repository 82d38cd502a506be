#pragma once
/// The simulator's ground-truth motion: a uniform cubic B-spline in time over six channels
/// (x, y, z [m], yaw, pitch, roll [rad], Z-Y-X Euler angles, R_W_B = Rz(yaw) Ry(pitch) Rx(roll)).
/// The curve is C2, so velocity, acceleration and angular rate are exact analytic
/// derivatives of the pose: the IMU model samples them, the ground truth samples the pose.
#include <Eigen/Core>
#include <vector>

#include "lion/core/se3.h"

namespace lion::sim {

using Vec6 = Eigen::Matrix<double, 6, 1>;

/// Kinematic state of the IMU body B in the frame of the spline (W).
struct TrajectoryState {
  double t = 0.0;                  ///< [s]
  Pose T_W_B = Pose::Identity();
  Vec3 v_W = Vec3::Zero();         ///< [m/s]
  Vec3 a_W = Vec3::Zero();         ///< [m/s^2] (kinematic, without gravity)
  Vec3 omega_B = Vec3::Zero();     ///< [rad/s] body angular rate
};

class SplineTrajectory {
 public:
  SplineTrajectory() = default;
  /// control[i] = (x, y, z, yaw, pitch, roll); knot i at t0 + i * dt. The curve passes
  /// (c[i-1] + 4 c[i] + c[i+1]) / 6 at knot i; ends are clamped (constant beyond).
  SplineTrajectory(double t0, double dt, std::vector<Vec6> control);

  TrajectoryState evaluate(double t) const;
  /// Pose only (cheaper).
  Pose pose(double t) const;
  /// Channel values and their first and second time derivatives at t.
  void channels(double t, Vec6& value, Vec6& d1, Vec6& d2) const;

  double startTime() const { return t0_; }
  double endTime() const { return t0_ + dt_ * static_cast<double>(control_.empty() ? 0 : control_.size() - 1); }
  double knotSpacing() const { return dt_; }
  bool empty() const { return control_.empty(); }

  /// Z-Y-X Euler angles to a rotation, and body rates from Euler rates.
  static Mat3 eulerToRotation(double yaw, double pitch, double roll);
  static Vec3 eulerRatesToBodyRate(double pitch, double roll, double yaw_dot, double pitch_dot, double roll_dot);

 private:
  const Vec6& at(long i) const;
  double t0_ = 0.0;
  double dt_ = 0.01;
  std::vector<Vec6> control_;
};

}  // namespace lion::sim
