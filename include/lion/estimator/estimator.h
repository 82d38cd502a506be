#pragma once
/// LION: the one entry point. Feed time-ordered sensor data with addImu / addLidar /
/// addWheel; outputs arrive through the callbacks (IMU-rate odometry, smoothed keyframes,
/// observability per scan, health). Used by `lion run`, the simulator stream and the ROS node.
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "lion/config/lion_config.h"
#include "lion/core/types.h"
#include "lion/estimator/health_episodes.h"
#include "lion/estimator/health_monitor.h"
#include "lion/estimator/outputs.h"

namespace lion {

enum class EstimatorMethod : std::uint8_t {
  kLion,        ///< GICP + IMU pre-integration in the fixed-lag smoother (the paper's LION)
  kScanToScan,  ///< the GICP chain alone (the paper's Scan-To-Scan); IMU only for the guess
};

/// Totals over a run.
struct EstimatorSummary {
  std::size_t imu_samples = 0;
  std::size_t scans = 0;
  std::size_t keyframes = 0;
  std::size_t scans_without_lidar_factor = 0;
  std::size_t scans_degenerate = 0;  ///< lidar factors with degenerate directions removed (degeneracy.enabled)
  std::size_t scans_standstill = 0;  ///< keyframes with the zero-velocity update (zero_velocity.enabled)
  std::size_t wheel_factors = 0;     ///< keyframes with a wheel factor (wheel_factor.enabled)
  std::size_t long_baseline_factors = 0;  ///< long-baseline lidar factors (long_baseline.keyframes)
  std::size_t long_baseline_rejected = 0; ///< ... whose GICP failed the checks of the scan-to-scan factor (or the smoother ignored)
  std::size_t wheel_factors_gated = 0;  ///< wheel factors skipped: wheels disagree with the IMU (wheel_factor.gate_speed)
  std::size_t wheel_learned = 0;     ///< keyframes the wheel trust learned from (wheel_factor.learn)
  double wheel_scale = 1.0;          ///< the learned wheel speed scale in use at the end [-]
  double wheel_forward_residual = 0.0;  ///< the learned forward residual std at the end [m/s]
  double wheel_lateral_residual = 0.0;  ///< the learned lateral residual std at the end [m/s]
  std::size_t odometry_outputs = 0;
  std::size_t map_points = 0;        ///< scan-to-map: points in the local map at the end
  std::size_t map_peak_bytes = 0;    ///< scan-to-map: the local map's largest storage
  std::size_t map_resets = 0;        ///< scan-to-map: the map restarted (lidar lost, smoother restart)
  std::size_t smoother_restarts = 0; ///< the window restarted from the IMU prediction (divergence)
  std::size_t lidar_gaps = 0;        ///< lidar intervals the stream's learned period calls gaps
  double lidar_period = 0.0;         ///< the lidar period learned from the stream [s]
  std::size_t scans_dropped_no_imu = 0;  ///< scans dropped: no IMU data reaches them
  bool accel_in_g = false;           ///< imu.accel_unit auto found the readings in g (scaled to m/s^2)
  std::string gyro_problem;          ///< the gyroscope disagrees with the lidar (GyroLidarCheck), "" if not
  std::size_t imu_saturated = 0;     ///< IMU samples at saturation: not integrated (a gap)
  std::size_t imu_bridged_keyframes = 0;  ///< keyframes whose interval had an IMU gap, bridged at constant velocity
  double imu_bridged_seconds = 0.0;  ///< total time bridged [s]
  std::size_t points_bad_time = 0;   ///< points dropped: their time lies outside the scan's plausible span
  std::size_t scans_bad_times = 0;   ///< scans whose per-point times were mostly implausible: used without them
  double max_bad_point_time = 0.0;   ///< the largest |dt| among those [s]
  double point_time_bound = 0.0;     ///< the bound they were judged by [s]
  bool no_imu = false;               ///< LION got 50 lidar scans and, since, no IMU sample (cleared by a late IMU)
  double data_start = 0.0, data_end = 0.0;  ///< first and last input stamp [s]
  /// GICP outcomes (both front-ends): accepted at the first try, accepted after a retry,
  /// rejected after the retries (GicpRetry, lion/estimator/lidar_acceptance.h).
  std::size_t gicp_first_try = 0, gicp_recovered = 0, gicp_failed = 0;
  HealthTotals health;               ///< dead reckoning, starvation, implausible motion (HealthMonitor)
  /// Stretches of the scan-level states (low observability, lidar rejected, ...; HealthEpisodes).
  std::vector<HealthEpisodeTotals> health_episodes;
  double mean_frontend_ms = 0.0;
  double mean_backend_ms = 0.0;
  HealthState final_state = HealthState::kInitializing;
  bool initialized = false;
  bool moving_start = false;        ///< initialization detected motion (best-effort gravity)
  bool init_large_gyro_mean = false;  ///< a static start whose mean rate exceeded init.max_gyro_bias
  bool extrinsic_online = false;    ///< LION estimated T_B_L online (extrinsics.estimate_online)
  Pose T_B_L = Pose::Identity();    ///< the final extrinsic estimate
  /// Its sigmas [rotation rad; translation m] (KeyframeOutput::T_B_L_sigma; NaN: unknown).
  Vec6 T_B_L_sigma = Vec6::Constant(std::numeric_limits<double>::quiet_NaN());
  bool time_offset_online = false;  ///< LION estimated the time offset (extrinsics.estimate_time_offset)
  /// The final time offset (t_imu = t_lidar_stamp + time_offset) [s]: the estimate (its prior
  /// when nothing observed it) with its std (NaN: fixed or no estimate), or the fixed value;
  /// the registration pairs it came from; the offset applied to the last scans.
  double time_offset = 0.0;
  double time_offset_sigma = std::numeric_limits<double>::quiet_NaN();
  std::size_t time_offset_pairs = 0;
  double time_offset_applied = 0.0;
  /// The estimate is known to extrinsics.time_offset_apply_sigma (over 10 s of motion, and
  /// it fits no worse than the prior): observed. It is applied to the scans where it also
  /// departs from the prior by more than 3 sigma (time_offset_applied says what was used).
  bool time_offset_observed = false;
  /// Per lidar axis the estimate its rotations alone give, its std, and whether the axes
  /// disagree (TimeOffsetEstimate: then it is not observed).
  Vec3 time_offset_axes = Vec3::Zero(), time_offset_axes_sigma = Vec3::Zero();
  bool time_offset_axes_disagree = false;
  bool time_offset_worse_fit = false;  ///< the scans deskewed near it fit worse than at the prior
  bool time_offset_departs = false;    ///< more than 3 sigma from the prior
};

class Estimator {
 public:
  /// Validates the config (throws ConfigError).
  Estimator(const LionConfig& config, EstimatorMethod method, EstimatorCallbacks callbacks);
  ~Estimator();
  Estimator(const Estimator&) = delete;
  Estimator& operator=(const Estimator&) = delete;

  void addImu(const ImuSample& imu);
  void addLidar(const LidarScan& scan);
  void addWheel(const WheelSample& wheel);
  /// Processes what is still pending (scans waiting for IMU data) at the end of a stream.
  void finish();

  EstimatorSummary summary() const;
  HealthOutput health() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lion
