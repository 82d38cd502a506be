#pragma once
/// What the estimator emits besides the IMU-rate odometry (lion/core/types.h).
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "lion/core/types.h"
#include "lion/imu/nav_state.h"

namespace lion {

/// A smoothed keyframe state (one per processed lidar scan).
struct KeyframeOutput {
  double t = 0.0;                       ///< [s], the scan end time
  Pose T_W_B = Pose::Identity();
  Vec3 v_W = Vec3::Zero();
  ImuBias bias;
  Pose T_B_L = Pose::Identity();        ///< current extrinsic estimate
  bool lidar_used = false;              ///< a lidar factor was added for this keyframe
  bool standstill = false;              ///< zero-velocity update instead of scan matching (zero_velocity.enabled)
  /// Standard deviations of T_B_L [rotation rad (right perturbation); translation m, in B]
  /// from the latest extrinsic covariance (extrinsics.covariance_interval); NaN while the
  /// extrinsic is fixed or before the first covariance.
  Vec6 T_B_L_sigma = Vec6::Constant(std::numeric_limits<double>::quiet_NaN());
  /// The lidar-IMU time offset (t_imu = t_lidar_stamp + time_offset) [s]: the latest
  /// estimate with extrinsics.estimate_time_offset (its prior before the first), else the
  /// configured value; its std (NaN while fixed or before the first estimate); the offset
  /// applied to the scans (the estimate once it is known to time_offset_apply_sigma).
  double time_offset = 0.0;
  double time_offset_sigma = std::numeric_limits<double>::quiet_NaN();
  double time_offset_applied = 0.0;
};

/// A LION keyframe's deskewed, downsampled cloud in W, at the keyframe's smoothed pose when
/// it was added (with scan-to-map: as it went into the local map).
struct MapCloudOutput {
  double t = 0.0;
  std::vector<Vec3> points_W;           ///< [m]
};

/// Observability of one scan (paper: kappa(A_tt)).
struct ObservabilityOutput {
  double t = 0.0;
  /// Condition number of the selected A_tt variant, of the front-end's match: the scan's
  /// own points and normals (scan-to-scan) or its correspondences with the local map
  /// (scan-to-map). The degeneracy flag, the wheel factor's only_degenerate and HeRO use it.
  double kappa = 0.0;
  Eigen::Vector3d eigenvalues = Eigen::Vector3d::Zero();   ///< ascending
  Eigen::Matrix3d eigenvectors = Eigen::Matrix3d::Identity();  ///< columns, in the lidar frame
  double kappa_schur = 0.0;             ///< the Schur-complement variant, for comparison
  bool degenerate = false;              ///< kappa above the configured threshold
  /// The selected variant from the scan alone (the paper's kappa; equals kappa with scan-to-scan).
  double kappa_scan = 0.0;
  /// The selected variant from the scan-to-map correspondences; NaN without a map match.
  double kappa_map = std::numeric_limits<double>::quiet_NaN();
  bool wheel_aided = false;             ///< the keyframe got a wheel factor (wheel_factor.enabled)
  bool wheel_slip = false;              ///< its wheel factor was skipped: wheels slipping (wheel_factor.gate_speed)
};

/// Why the estimator's health is what it is (HealthOutput::event).
enum class HealthEvent : std::uint8_t {
  kNone,                     ///< OK
  kWaitingForImu,            ///< not initialized: static IMU data still being collected
  kInitializationFailed,     ///< the static initializer found the data unusable (its message follows)
  kInitializedWhileMoving,   ///< initialized with a best-effort gravity estimate
  kImuSaturated,             ///< an IMU sample at or above imu.accel_saturation / imu.gyro_saturation
  kImuGap,                   ///< the latest IMU interval was a gap
  kEmptyLidarScan,           ///< a lidar scan without points was dropped
  kImuBehindLidar,           ///< a scan was dropped: the IMU data does not reach it
  kLidarRejected,            ///< no lidar factor for this keyframe (HealthOutput::lidar_rejection says why)
  kLidarGap,                 ///< a lidar gap preceded this scan
  kLowObservability,         ///< kappa above observability.kappa_threshold
  kSmootherReinitialized,    ///< divergence or a rejected keyframe: the window restarted
  kScanToScanGicpRejected,   ///< scan-to-scan: the GICP result failed the inlier checks
  kNoImu,                    ///< LION: lidar scans but no IMU data (imu.topic)
  kDeadReckoning,            ///< no lidar factor for longer than health.max_dead_reckoning
  kKeyframeStarvation,       ///< lidar scans arrive but no keyframe for health.max_keyframe_interval
  kImplausibleMotion,        ///< a keyframe above health.max_speed or health.max_acceleration
  kBadPointTimes,            ///< per-point times beyond a few sweep periods: points dropped, or the times ignored
  kImuUnits,                 ///< the IMU's readings are not in the units LION expects (g, deg/s)
};
constexpr std::size_t kNumHealthEvents = static_cast<std::size_t>(HealthEvent::kImuUnits) + 1;
/// The text of an event as logged and written to health.csv ("" for kNone). Events with
/// a detail (kInitializationFailed, kLidarRejected) are followed by ": " and the detail
/// in HealthOutput::reason.
const char* toString(HealthEvent e);

/// HealthOutput::reason for an event: toString(e), followed by ": " and `detail` for the
/// events with a detail (the static initializer's message, describe(LidarRejection, ...),
/// the limit a dead reckoning, starvation or implausible motion crossed).
std::string healthReason(HealthEvent e, const std::string& detail = {});

/// Why a keyframe's lidar measurement was rejected (LION).
enum class LidarRejection : std::uint8_t {
  kNone,
  kTooFewInliers,      ///< lidar_acceptance.min_inliers / min_inlier_ratio
  kFarFromGuess,       ///< lidar_acceptance.max_guess_deviation_*
  kHessianNotFinite,
  kEmptyScan,          ///< no points after preprocessing (or no previous scan)
};
/// The text of a rejection ("too few GICP inliers" etc.; the inlier count is added by
/// describe(LidarRejection, std::size_t)).
const char* toString(LidarRejection r);
/// The rejection as written after "lidar measurement rejected: ", e.g. "too few GICP inliers (12)".
std::string describe(LidarRejection r, std::size_t inliers);

/// Input and estimator health, emitted once per processed scan and on state changes.
struct HealthOutput {
  double t = 0.0;
  HealthState state = HealthState::kInitializing;
  HealthEvent event = HealthEvent::kWaitingForImu;          ///< why (kNone when OK)
  LidarRejection lidar_rejection = LidarRejection::kNone;  ///< with HealthEvent::kLidarRejected: which check failed
  std::string reason;                   ///< the text of event with its detail, for logs and health.csv ("" when OK)
  double imu_rate = 0.0;                ///< [Hz] mean since start
  double lidar_rate = 0.0;
  double wheel_rate = 0.0;
  double imu_max_gap = 0.0;             ///< [s]
  double lidar_max_gap = 0.0;
  std::size_t imu_dropped = 0;          ///< duplicates + out of order + invalid
  std::size_t lidar_dropped = 0;
  std::size_t scans_processed = 0;
  std::size_t scans_without_lidar_factor = 0;
  /// Registrations so far (RobustRegistration): accepted at the first try, after a retry,
  /// rejected after the retries.
  std::size_t gicp_first_try = 0, gicp_recovered = 0, gicp_failed = 0;
  double kappa = 0.0;
  double gicp_ms = 0.0;                 ///< front-end time for this scan [ms]
  double smoother_ms = 0.0;             ///< back-end time for this scan [ms]
};

struct EstimatorCallbacks {
  std::function<void(const OdometryOutput&)> on_odometry;        ///< IMU rate
  std::function<void(const KeyframeOutput&)> on_keyframe;
  std::function<void(const ObservabilityOutput&)> on_observability;
  std::function<void(const HealthOutput&)> on_health;
  /// Each keyframe's cloud in W (lion run --map saves them; LION method only).
  std::function<void(const MapCloudOutput&)> on_map_cloud;
};

}  // namespace lion
