#pragma once
// Private state of lion::Estimator (shared by the estimator_*.cpp files).
#include <deque>
#include <limits>
#include <memory>
#include <optional>

#include "lion/backend/fixed_lag_smoother.h"
#include "lion/estimator/estimator.h"
#include "lion/estimator/imu_buffer.h"
#include "lion/estimator/input_guard.h"
#include "lion/imu/imu_propagator.h"
#include "lion/imu/preintegration.h"
#include "lion/lidar/gicp.h"
#include "lion/lidar/preprocess.h"

namespace lion {

struct Estimator::Impl {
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
  };
  std::deque<PendingScan> pending_scans;  ///< waiting for IMU to cover their end time
  bool no_imu_mode = false;              ///< scan-to-scan on a bag without IMU
  std::deque<WheelSample> wheel;         ///< recent accepted wheel samples (wheel factor, zero-velocity update)
  /// The slip gate's reference (wheel_factor.gate_speed): the last keyframe with a wheel
  /// factor and the forward-speed change the IMU integrated since (IMU prediction minus the
  /// smoothed state it started from, summed over the keyframe intervals).
  struct WheelGateReference {
    double t = 0.0;                      ///< [s]
    double v_wheel = 0.0;                ///< its wheel speed [m/s]
    double imu_dv = 0.0;                 ///< [m/s]
  };
  std::optional<WheelGateReference> wheel_ref;

  // ---- initialization
  bool initialized = false;
  bool moving_start = false;
  double init_time = 0.0;
  NavState init_state;
  ImuBias init_bias;

  // ---- LION back-end and front-end
  std::unique_ptr<FixedLagSmoother> smoother;
  Gicp gicp;
  PreprocessedCloudPtr prev_cloud;       ///< target of the next alignment
  /// Clouds of the latest keyframes (time, cloud), newest last, for the long-baseline
  /// factor (long_baseline.keyframes); cleared when the smoother (re)starts.
  std::deque<std::pair<double, PreprocessedCloudPtr>> keyframe_clouds;
  double prev_kf_time = 0.0;
  bool have_keyframe = false;
  KeyframeEstimate last_kf;              ///< latest smoothed keyframe
  Pose T_B_L;                            ///< current extrinsic estimate
  Vec6 T_B_L_sigma = Vec6::Constant(std::numeric_limits<double>::quiet_NaN());  ///< latest extrinsic sigmas (KeyframeOutput)
  Mat6 last_kf_cov = Mat6::Identity() * 1e-6;

  // ---- scan-to-scan chain
  Pose T_W_L_chain = Pose::Identity();
  Pose last_rel_L = Pose::Identity();    ///< previous T_Lprev_Lcurr
  double last_rel_dt = 0.0;
  Vec3 s2s_v_W = Vec3::Zero();

  // ---- IMU-rate output (propagated from the latest keyframe)
  ImuPropagator propagator;

  // ---- health / stats
  HealthOutput health;
  EstimatorSummary summary;
  double frontend_ms_sum = 0.0, backend_ms_sum = 0.0;
  std::size_t consecutive_lidar_failures = 0;

  // estimator_init.cpp
  void tryInitialize();
  // estimator_scan.cpp
  void processReadyScans(bool flush);
  void processScan(const LidarScan& scan, bool after_gap);
  void processScanToScan(const LidarScan& scan, double t_end);
  /// The mean wheel forward speed over [a, b] times wheel.speed_scale (nullopt: wheel
  /// factor disabled or no samples in the interval).
  std::optional<double> wheelSpeedOver(double a, double b) const;
  /// Forward speed of the wheel frame (wheel.T_B_wheel) for a state [m/s].
  double forwardSpeed(const NavState& x) const;
  /// The slip gate (wheel_factor.gate_speed): false when the wheel speed at t changed,
  /// since the reference, by more than the gate beyond the IMU-integrated change.
  bool wheelGateAccepts(double t, double v_wheel, bool imu_gap) const;
  /// The long-baseline lidar link for the keyframe at t_end (long_baseline.keyframes):
  /// GICP of `cloud` against the keyframe cloud that many keyframes back, from the guess
  /// through the smoothed window and T_Lprev_Lcurr; nullopt when not due, not available or rejected.
  std::optional<LidarLink> longBaselineLink(const PreprocessedCloud& cloud, const Pose& T_Lprev_Lcurr);
  /// A GICP result as a lidar measurement, or the reason it is rejected (inliers, deviation
  /// from the guess, non-finite Hessian; lidar_acceptance.* checks); degeneracy-aware if configured
  /// (*degenerate_removed, if given, set when directions were removed).
  std::optional<LidarMeasurement> lidarMeasurement(const GicpResult& r, const Pose& guess, std::size_t source_size,
                                                   std::string* reject_reason, bool* degenerate_removed) const;
  /// (Re)starts the smoother window at x and resets what refers to the old window (the
  /// slip gate's reference, the keyframe clouds, last_kf).
  void startWindow(const NavState& x, const ImuBias& bias);
  /// True when the robot stood still over [a, b] (zero_velocity.enabled).
  bool standstillWithin(double a, double b) const;
  // estimator_output.cpp
  void emitImuOutput(const ImuSample& s);
  /// Propagates the output from `base` (at base.t) through the IMU already buffered.
  void restartOutput(const NavState& base, const ImuBias& bias, const Mat6& base_cov);
  void updateHealth(double t, const std::string& reason, HealthState state);
};

}  // namespace lion
