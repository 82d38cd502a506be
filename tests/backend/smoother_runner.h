#pragma once
// Drives a FixedLagSmoother over the analytic trajectory: 10 Hz keyframes, IMU
// pre-integrated with the latest bias estimate, relative lidar poses through the true T_B_L.
#include <functional>
#include <random>

#include "lion/backend/fixed_lag_smoother.h"
#include "synthetic.h"

namespace lion::test {

struct Scenario {
  ImuSimulator imu;
  Pose T_B_L_true = makePose(expSO3(Vec3(0.02, -0.03, 1.57)), Vec3(0.15, 0.1, 0.25));
  double keyframe_dt = 0.1;         ///< [s]
  double duration = 10.0;           ///< [s]
  ImuBias initial_bias_guess;       ///< bias the smoother starts from
  StatePriorSigmas prior;
  bool lidar_noise = false;
  double lidar_sigma_rot = 1e-3;    ///< [rad] (also the information of the factor)
  double lidar_sigma_trans = 2e-3;  ///< [m]
  std::uint32_t lidar_seed = 7;
  /// > 1: every keyframe also gets a lidar link (LidarLink) from the keyframe this many
  /// keyframes back, same noise as the consecutive factor.
  int link_keyframes = 0;
};

/// Per-keyframe callback: (time, result).
using StepCallback = std::function<void(double, const SmootherResult&)>;

inline void runScenario(Scenario sc, FixedLagSmoother& smoother, const StepCallback& cb = {}) {
  std::mt19937 lidar_rng(sc.lidar_seed);
  std::mt19937 link_rng(sc.lidar_seed + 1000);  // links: their own draws, the consecutive factors' stay the same
  smoother.initialize(sc.imu.traj.state(0.0), sc.initial_bias_guess, sc.prior);
  const int n = static_cast<int>(std::lround(sc.duration / sc.keyframe_dt));
  for (int k = 1; k <= n; ++k) {
    const double t0 = (k - 1) * sc.keyframe_dt, t1 = k * sc.keyframe_dt;
    const Preintegration pre = sc.imu.preintegrate(t0, t1, smoother.latest().bias);
    const LidarMeasurement m = relativeLidar(sc.imu.traj, sc.T_B_L_true, t0, t1, sc.lidar_sigma_rot,
                                             sc.lidar_sigma_trans, sc.lidar_noise ? &lidar_rng : nullptr);
    std::vector<LidarLink> links;
    if (sc.link_keyframes > 1 && k > sc.link_keyframes) {
      const double tf = (k - sc.link_keyframes) * sc.keyframe_dt;
      links.push_back({tf, relativeLidar(sc.imu.traj, sc.T_B_L_true, tf, t1, sc.lidar_sigma_rot, sc.lidar_sigma_trans,
                                         sc.lidar_noise ? &link_rng : nullptr)});
    }
    const SmootherResult r = smoother.addKeyframe(t1, pre, m, std::nullopt, links);
    if (cb) cb(t1, r);
  }
}

inline ExtrinsicsConfig extrinsicsFrom(const Pose& T_B_L, bool online = true) {
  ExtrinsicsConfig e;
  e.T_B_L = PoseConfig::fromPose(T_B_L);
  e.estimate_online = online;
  return e;
}

}  // namespace lion::test
