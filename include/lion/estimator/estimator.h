#pragma once
/// LION: the one entry point. Feed time-ordered sensor data with addImu / addLidar /
/// addWheel; outputs arrive through the callbacks (IMU-rate odometry, smoothed keyframes,
/// observability per scan, health). Used by `lion run`, the simulator stream and the ROS node.
#include <limits>
#include <memory>
#include <string>

#include "lion/config/lion_config.h"
#include "lion/core/types.h"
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
  std::size_t odometry_outputs = 0;
  std::size_t map_points = 0;        ///< scan-to-map: points in the local map at the end
  std::size_t map_peak_bytes = 0;    ///< scan-to-map: the local map's largest storage
  std::size_t map_resets = 0;        ///< scan-to-map: the map restarted (lidar lost, smoother restart)
  double mean_frontend_ms = 0.0;
  double mean_backend_ms = 0.0;
  HealthState final_state = HealthState::kInitializing;
  bool initialized = false;
  bool moving_start = false;        ///< initialization detected motion (best-effort gravity)
  bool extrinsic_online = false;    ///< LION estimated T_B_L online (extrinsics.estimate_online)
  Pose T_B_L = Pose::Identity();    ///< the final extrinsic estimate
  /// Its sigmas [rotation rad; translation m] (KeyframeOutput::T_B_L_sigma; NaN: unknown).
  Vec6 T_B_L_sigma = Vec6::Constant(std::numeric_limits<double>::quiet_NaN());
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
