#pragma once
// Private state of lion::Estimator (shared by the estimator_*.cpp files): the input
// buffers, the initialization, LION's keyframe chain with the components its stages use
// (estimator_scan.cpp, docs/modules/estimator.md), and the scan-to-scan baseline.
#include <chrono>
#include <deque>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "imu_prediction.h"
#include "lion/backend/fixed_lag_smoother.h"
#include "lion/core/log_limiter.h"
#include "lion/estimator/estimator.h"
#include "lion/estimator/gyro_lidar_check.h"
#include "lion/estimator/health_episodes.h"
#include "lion/estimator/health_monitor.h"
#include "lion/estimator/imu_buffer.h"
#include "lion/estimator/input_guard.h"
#include "lion/estimator/lidar_acceptance.h"
#include "lion/estimator/long_baseline_links.h"
#include "lion/estimator/robust_registration.h"
#include "lion/estimator/standstill.h"
#include "lion/estimator/time_offset_estimator.h"
#include "lion/estimator/wheel_aiding.h"
#include "lion/imu/imu_propagator.h"
#include "lion/lidar/gicp.h"
#include "lion/lidar/local_map.h"
#include "lion/lidar/preprocess.h"
#include "scan_to_scan.h"

namespace lion {

/// What the stages of one LION keyframe pass on (Estimator::Impl::processScan), in the
/// order the stages fill it.
struct ScanFrame {
  using Clock = std::chrono::steady_clock;
  const LidarScan* scan = nullptr;
  double t_end = 0.0;                     ///< the keyframe time
  double time_offset_applied = 0.0;       ///< by which the scan's stamp was shifted (extrinsics.time_offset or the estimate)
  bool after_gap = false;                 ///< a lidar gap preceded the scan
  Clock::time_point t_start;              ///< for the front-end time
  // predict
  bool imu_gap = false;                   ///< an IMU gap inside [previous keyframe, t_end]
  std::optional<Preintegration> pre;      ///< IMU from the previous keyframe
  NavState predicted;                     ///< IMU prediction at t_end from the previous keyframe
  PoseTrack track;                        ///< body poses over the interval, for deskewing
  // preprocess
  PreprocessedCloudPtr cloud;             ///< deskewed, downsampled, at t_end
  bool have_scan = false;                 ///< cloud has points
  bool have_prev = false;                 ///< the previous keyframe's cloud has points
  Pose guess = Pose::Identity();          ///< T_Lprev_Lcurr from the IMU
  bool map_matched = false;               ///< scan-to-map: GICP against the local map ran
  Pose T_W_L_map = Pose::Identity();      ///< scan-to-map: its result
  std::optional<LidarMapMeasurement> map_measurement;  ///< scan-to-map: the accepted result, for the smoother
  // lidar measurement, observability
  bool standstill = false;                ///< zero-velocity update instead of GICP
  LidarCheck lidar;                       ///< the lidar measurement or why there is none
  ObservabilityOutput obs;
  // wheel aiding, long-baseline link
  WheelAid wheel;
  std::vector<LidarLink> links;
  double frontend_ms = 0.0;
  // smoother
  double backend_ms = 0.0;
};

struct Estimator::Impl {
  using Clock = std::chrono::steady_clock;
  Impl(const LionConfig& c, EstimatorMethod m, EstimatorCallbacks cb);

  // ---- configuration
  LionConfig config;
  EstimatorMethod method;
  EstimatorCallbacks callbacks;
  Vec3 g_W;
  ImuNoise imu_noise;

  // ---- input
  StreamGuard imu_guard, lidar_guard, wheel_guard;
  ImuBuffer imu;
  struct PendingScan {
    LidarScan scan;
    bool after_gap = false;              ///< a lidar gap preceded this scan
    double t_end = 0.0;                  ///< scanEndTime(scan), computed once (a pass over the points)
    double time_offset_applied = 0.0;    ///< by which the stamp was shifted (extrinsics.time_offset or the estimate)
  };
  std::deque<PendingScan> pending_scans;  ///< waiting for IMU to cover their end time
  std::deque<WheelSample> wheel;         ///< recent accepted wheel samples (wheel factor, zero-velocity update)

  // ---- initialization
  bool initialized = false;
  bool moving_start = false;
  InitialState init;

  // ---- LION: the keyframe chain and its components
  std::unique_ptr<FixedLagSmoother> smoother;
  Gicp gicp;
  RobustRegistration registration;       ///< adaptive threshold and retries around gicp
  LidarAcceptance lidar_acceptance;
  StandstillDetector standstill;
  WheelAiding wheel_aiding;
  LongBaselineLinks long_baseline;
  PreprocessedCloudPtr prev_cloud;       ///< target of the next alignment (scan-to-scan front-end)
  std::unique_ptr<LocalMap> local_map;   ///< target of the next alignment (scan-to-map front-end)
  double prev_kf_time = 0.0;
  bool have_keyframe = false;
  KeyframeEstimate last_kf;              ///< latest smoothed keyframe
  Mat6 last_kf_cov = Mat6::Identity() * 1e-6;
  Pose T_B_L;                            ///< current extrinsic estimate
  Vec6 T_B_L_sigma = Vec6::Constant(std::numeric_limits<double>::quiet_NaN());  ///< latest extrinsic sigmas (KeyframeOutput)
  /// The lidar-IMU time offset applied to each new scan's stamp: extrinsics.time_offset, or
  /// with estimate_time_offset the estimate once it is known to time_offset_apply_sigma.
  double time_offset = 0.0;
  /// extrinsics.estimate_time_offset: the offset from the registrations' rotations against
  /// the gyroscope (time_offset_estimator.h), fed by every accepted registration.
  TimeOffsetEstimator time_offset_estimator;
  /// The latest registered scan: its times (ScanTimes), its keyframe number, its registered
  /// rotation (scan-to-map: R_W_L in the map; scan-to-scan: relative to the previous scan).
  struct RegisteredScan {
    TimeOffsetEstimator::ScanTimes times;
    std::size_t keyframe = 0;
    Mat3 R_W_L = Mat3::Identity();
  };
  std::optional<RegisteredScan> last_registered;
  std::vector<float> point_dt_scratch;   ///< the scan's point times, for its ScanTimes
  GyroLidarCheck gyro_check;             ///< does the gyroscope turn as the lidar does?
  double accel_scale = 0.0;              ///< readings -> m/s^2 (imu.accel_unit; 0: auto, not decided yet)
  std::size_t consecutive_lidar_failures = 0;
  bool map_restarted_in_failure_streak = false;  ///< scan-to-map: the map restarted since the last accepted scan

  // ---- the scan-to-scan baseline (EstimatorMethod::kScanToScan only)
  std::unique_ptr<ScanToScanOdometry> scan_to_scan;

  // ---- IMU-rate output (propagated from the latest keyframe)
  ImuPropagator propagator;

  // ---- health / stats
  HealthOutput health;
  HealthMonitor monitor;                 ///< dead reckoning, keyframe starvation, implausible motion
  /// Rate limits of the repeated messages: per health event, and the estimator's own.
  std::vector<LogLimiter> health_log;
  LogLimiter imu_gap_log, no_imu_log, smoother_log, map_log;
  std::optional<double> time_offset_logged;  ///< the applied time offset last logged
  HealthEpisodes episodes;               ///< the scan-level states, logged as stretches
  bool finished = false;                 ///< finish() ran (the stretches are closed)
  EstimatorSummary summary;
  double frontend_ms_sum = 0.0, backend_ms_sum = 0.0;

  // estimator_init.cpp
  void tryInitialize();
  /// imu.accel_unit auto: g or m/s^2 from the magnitude at rest; rescales the buffer.
  void decideAccelUnit();
  // estimator_scan.cpp: the scan queue, LION's first keyframe and its stages in order
  void processReadyScans(bool flush);
  /// LION with a keyframe: the newest scan is more than the bridge lag ahead of the IMU.
  bool imuBehindLidar() const;
  void processScan(const LidarScan& scan, double t_end, bool after_gap, double time_offset_applied);
  void startFirstKeyframe(const LidarScan& scan, double t_end);
  void predict(ScanFrame& f);
  void preprocess(ScanFrame& f) const;
  void measureLidar(ScanFrame& f);
  void observe(ScanFrame& f) const;
  void aidWithWheels(ScanFrame& f);
  void learnWheels(const ScanFrame& f);
  void linkLongBaseline(ScanFrame& f);
  /// The smoother update; false when it diverged or rejected the keyframe (the window
  /// then restarted from the IMU prediction).
  bool smooth(ScanFrame& f);
  void keepForNextScan(const ScanFrame& f);
  void reportHealth(const ScanFrame& f);
  /// The keyframe cloud at its smoothed pose into the local map (scan-to-map; restarted
  /// first when the lidar has been lost for lidar_acceptance.max_consecutive_failures
  /// scans) and out through on_map_cloud.
  void updateMap(const ScanFrame& f);
  void addKeyframeCloud(double t, const PreprocessedCloud& cloud, const Pose& T_W_L);
  void emitKeyframe(const ScanFrame& f);
  /// The time offset of a keyframe output: the estimate and its std, the offset applied.
  void fillTimeOffset(KeyframeOutput& k) const;
  /// (Re)starts the smoother window at x and resets what refers to the old window (the
  /// slip gate's reference, the keyframe clouds, last_kf).
  void startWindow(const NavState& x, const ImuBias& bias);
  /// The keyframe's motion and dead-reckoning checks (HealthMonitor): the health event
  /// they raise, if any (kDeadReckoning, kImplausibleMotion), with its detail.
  bool checkRunHealth(double t, bool lidar_used, const Vec3& v_W);
  /// Health ERROR kDeadReckoning at t, with the limit it crossed.
  void reportDeadReckoning(double t);
  /// The IMU's and the registration's rotation into the gyro check; reports a disagreement.
  void checkGyroAgainstLidar(const ScanFrame& f, const Pose& T_target_L, bool map_target);
  /// An accepted registration's rotation since the previous keyframe's into
  /// time_offset_estimator; applies the estimate once it is known well enough.
  void addRegisteredRotation(const ScanFrame& f, const Pose& T_target_L, bool map_target);
  /// Counts a registration's outcome into the summary.
  void countRegistration(RegistrationOutcome o);
  // estimator_scan_to_scan.cpp
  void processScanToScan(const LidarScan& scan, double t_end);
  // estimator_output.cpp
  void emitImuOutput(const ImuSample& s);
  /// Propagates the output from `base` (at base.t) through the IMU already buffered.
  void restartOutput(const NavState& base, const ImuBias& bias, const Mat6& base_cov);
  // estimator.cpp
  /// Drops points with implausible per-point times, or ignores the times of a scan that
  /// has mostly such (sanitizePointTimes), counted and reported.
  void checkPointTimes(LidarScan& scan);
  /// Sets the health (event with its detail, see healthReason) and reports a change.
  void updateHealth(double t, HealthState state, HealthEvent event, const std::string& detail = {},
                    LidarRejection rejection = LidarRejection::kNone);
};

}  // namespace lion
