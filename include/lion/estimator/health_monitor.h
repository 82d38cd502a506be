#pragma once
/// The run's health beyond single scans: how long the estimate coasts without a lidar
/// factor (dead reckoning on the IMU, or at constant velocity without one), keyframe
/// starvation (lidar scans arrive, no keyframe is made), and implausible motion (a keyframe
/// speed or a velocity change between keyframes no platform reaches). Thresholds in
/// HealthConfig (the `health` section). The totals feed the run summary and its verdict
/// (lion/estimator/run_verdict.h).
#include <cstddef>
#include <string>

#include "lion/config/estimator_config.h"
#include "lion/core/types.h"

namespace lion {

/// Totals of a run (EstimatorSummary::health).
struct HealthTotals {
  double longest_without_lidar = 0.0;      ///< longest stretch without a lidar factor [s]
  double time_without_lidar = 0.0;         ///< all stretches longer than max_dead_reckoning, summed [s]
  std::size_t dead_reckoning_episodes = 0; ///< stretches longer than max_dead_reckoning
  double longest_keyframe_interval = 0.0;  ///< [s]
  std::size_t starvation_episodes = 0;     ///< keyframe intervals longer than max_keyframe_interval with lidar data
  double max_speed = 0.0;                  ///< fastest keyframe [m/s]
  double max_acceleration = 0.0;           ///< largest |dv| / dt between keyframes [m/s^2]
  std::size_t implausible_motion = 0;      ///< keyframes above max_speed or max_acceleration
};

class HealthMonitor {
 public:
  explicit HealthMonitor(const HealthConfig& config);

  /// The estimate starts at t (initialization): the clocks of dead reckoning and keyframes start.
  void start(double t);

  /// A keyframe at t, with or without a lidar factor, at velocity v_W (the first one starts
  /// the monitor when start was not called: scan-to-scan without IMU). Returns "" or what
  /// is implausible about its motion ("speed 73.2 m/s above health.max_speed 60").
  std::string keyframe(double t, bool lidar_used, const Vec3& v_W);

  /// Seconds without a lidar factor at data time t (0 before start).
  double withoutLidar(double t) const { return started_ ? t - last_lidar_t_ : 0.0; }
  bool deadReckoning(double t) const { return withoutLidar(t) > config_.max_dead_reckoning; }
  /// A lidar scan arrived at t: true when the last keyframe is older than max_keyframe_interval.
  bool starving(double t);

  /// Closes the open stretches at the end of the data (t) and returns the totals.
  HealthTotals finish(double t);
  const HealthTotals& totals() const { return totals_; }
  const HealthConfig& config() const { return config_; }

 private:
  void closeLidarStretch(double t);
  HealthConfig config_;
  HealthTotals totals_;
  bool started_ = false;
  double last_lidar_t_ = 0.0;
  double last_kf_t_ = 0.0;
  bool have_kf_velocity_ = false;
  Vec3 last_v_W_ = Vec3::Zero();
  bool starving_ = false;                  ///< the current keyframe interval was counted as starvation
};

}  // namespace lion
