#pragma once
// The paper's Scan-To-Scan baseline (EstimatorMethod::kScanToScan): the GICP chain of
// consecutive scans alone. The IMU, when there is one, only gives the guess and the
// deskew motion (pre-integrated from the chain's previous pose and velocity); without
// IMU the guess is the previous relative motion at constant velocity.
#include "imu_prediction.h"
#include "lion/config/lion_config.h"
#include "lion/estimator/lidar_acceptance.h"
#include "lion/estimator/outputs.h"
#include "lion/estimator/robust_registration.h"
#include "lion/lidar/gicp.h"
#include "lion/lidar/preprocess.h"

namespace lion {

class ScanToScanOdometry {
 public:
  /// Reads lidar.min_range / max_range, preprocess, gicp, lidar_acceptance.min_inliers /
  /// min_inlier_ratio, observability, imu (noise, gravity) and extrinsics.T_B_L.
  explicit ScanToScanOdometry(const LionConfig& config);

  /// The stream has no IMU: constant-velocity guesses from now on.
  void runWithoutImu() { without_imu_ = true; }
  bool withoutImu() const { return without_imu_; }

  /// One scan's result.
  struct Step {
    OdometryOutput odometry;            ///< the body at the scan end; health kWarn when GICP was rejected
    ObservabilityOutput observability;  ///< of the scan (not computed for the first one)
    bool first = false;                 ///< the first scan: the chain starts here
    bool used = false;                  ///< the GICP result extended the chain (else the guess did)
    bool matched = false;               ///< GICP ran (a previous and a current cloud with points)
    RegistrationOutcome outcome = RegistrationOutcome::kFailed;  ///< when matched
  };
  /// Extends the chain by the scan ending at t_end; with IMU the first scan is placed
  /// from `init`, integrating `imu` from init.t.
  Step process(const LidarScan& scan, double t_end, const ImuBuffer& imu, const InitialState& init);

 private:
  struct Prediction {
    LidarMotion motion;                 ///< for deskewing (empty: none)
    Pose guess = Pose::Identity();      ///< T_Lprev_Lcurr
  };
  Prediction predictWithoutImu(double t_end, double dt) const;
  Prediction predictWithImu(double t_end, const ImuBuffer& imu, const InitialState& init);
  /// Aligns `cloud` to the previous scan from `guess` (RobustRegistration: adaptive
  /// threshold, retries, also from no motion) and appends the result (or the guess, when
  /// GICP failed) to the chain.
  RegistrationOutcome extendChain(const PreprocessedCloud& cloud, const Pose& guess, double dt, ObservabilityOutput& obs);

  PreprocessConfig preprocess_;
  RangeLimits range_;
  LidarAcceptance acceptance_;             ///< only its inlier check (enoughInliers)
  ObservabilityConfig observability_;
  ImuNoise imu_noise_;
  Vec3 g_W_;
  Pose T_B_L_;
  Gicp gicp_;
  RobustRegistration registration_;

  bool without_imu_ = false;
  bool started_ = false;                   ///< the first scan was processed
  double prev_t_ = 0.0;                    ///< the previous scan's end time
  PreprocessedCloudPtr prev_cloud_;        ///< target of the next alignment
  Pose T_W_L_chain_ = Pose::Identity();    ///< the chain: the lidar pose at prev_t_
  Pose last_rel_L_ = Pose::Identity();     ///< the previous T_Lprev_Lcurr ...
  double last_rel_dt_ = 0.0;               ///< ... over this time [s]
  Vec3 v_W_ = Vec3::Zero();                ///< body velocity from the last chain step [m/s]
};

}  // namespace lion
