#pragma once
// IMU prediction over a keyframe interval, shared by LION's predict stage and the
// scan-to-scan chain: pre-integration with the body pose track for deskewing.
#include <utility>
#include <vector>

#include "lion/estimator/imu_buffer.h"
#include "lion/imu/preintegration.h"
#include "lion/lidar/deskew.h"

namespace lion {

/// Where the IMU prediction starts after initialization (estimator_init.cpp).
struct InitialState {
  double t = 0.0;   ///< [s]
  NavState state;   ///< at t
  ImuBias bias;     ///< gyro bias from the static data, zero accelerometer bias
};

/// Body poses along an interval, for deskewing: (t, T_W_B) at every IMU piece boundary.
struct PoseTrack {
  std::vector<std::pair<double, Pose>> knots;
  /// Interpolated T_W_B at t (held at the ends; identity when empty).
  Pose at(double t) const;
};

/// Pre-integrates [a, b] from `start` (imu/interval_integration.h) and records in `track`
/// the predicted body pose at every IMU sample time inside, for deskewing.
Preintegration preintegrate(const ImuBuffer& imu, const ImuNoise& noise, const NavState& start, const ImuBias& bias,
                            const Vec3& g_W, double a, double b, PoseTrack& track);

/// True when two consecutive IMU samples bounding part of [a, b] are more than gap apart.
bool imuGapWithin(const ImuBuffer& imu, double a, double b, double gap);

/// The lidar motion T_Lend_L(t) of the track (lidar frame through T_B_L), for deskewing to t_end.
LidarMotion motionFromTrack(const PoseTrack& track, double t_end, const Pose& T_B_L);

}  // namespace lion
