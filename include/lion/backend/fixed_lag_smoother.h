#pragma once
/// LION's back-end: a fixed-lag smoother on Ceres over keyframe states {T_W_B, v_W, b_a,
/// b_g} and one lidar-IMU extrinsic T_B_L for the window. Factors: IMU pre-integration
/// between consecutive keyframes, relative lidar pose through T_B_L (between consecutive
/// keyframes, and optionally from an older keyframe of the window: LidarLink), optionally the wheel
/// velocity of a keyframe (wheel_factor.h), the initial-state
/// prior, the extrinsic prior, and the marginalization prior that keeps the information of
/// keyframes older than the window (SmootherConfig::window).
///
/// Usage:
///   FixedLagSmoother s(config.smoother, config.extrinsics, Vec3(0, 0, -9.81));
///   s.initialize(x0, b0);
///   for each keyframe: s.addKeyframe(t, preint_since_previous, lidar_measurement_or_nullopt);
/// Single-threaded by default (SmootherConfig::num_threads); deterministic.
#include <ceres/cost_function.h>
#include <ceres/loss_function.h>

#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lion/backend/lidar_factor.h"
#include "lion/core/log_limiter.h"
#include "lion/backend/linear_prior.h"
#include "lion/backend/pose_manifold.h"
#include "lion/backend/smoother_types.h"
#include "lion/backend/wheel_factor.h"
#include "lion/config/estimator_config.h"
#include "lion/config/sensor_config.h"
#include "lion/imu/preintegration.h"

namespace ceres {
class Covariance;
class Problem;
}  // namespace ceres

namespace lion {

class FixedLagSmoother {
 public:
  /// Throws ConfigError for an invalid config. g_W: gravity in W [m/s^2], e.g. (0, 0, -9.81).
  FixedLagSmoother(const SmootherConfig& config, const ExtrinsicsConfig& extrinsics, const Vec3& g_W);
  ~FixedLagSmoother();
  FixedLagSmoother(const FixedLagSmoother&) = delete;
  FixedLagSmoother& operator=(const FixedLagSmoother&) = delete;

  /// Starts (or restarts) the window with one keyframe at state.t and a prior on it.
  void initialize(const NavState& state, const ImuBias& bias, const StatePriorSigmas& sigmas = {});
  bool initialized() const { return !window_.empty(); }

  /// Adds the keyframe at time t [s] > the previous keyframe's, with the IMU
  /// pre-integrated from the previous keyframe (its linearization bias should be the
  /// previous keyframe's bias estimate) and, optionally, the relative lidar pose
  /// T_Lprev_Lcurr with its information. Solves, then marginalizes states older than the
  /// window. Bad input (not initialized, time not increasing, non-finite values) is
  /// rejected with ok = false and a message; the window is unchanged then.
  /// wheel: optionally, the body velocity the wheels measured at t (a WheelFactor).
  /// links: relative lidar poses from older keyframes of the window to this one (same
  /// factor as `lidar`, between those two keyframes); a link whose t_from is not a
  /// keyframe of the window, or that is not finite, is ignored with a warning (counted in
  /// SmootherResult::links_ignored).
  /// lidar_map: optionally, the keyframe's absolute lidar pose from a map fixed in W
  /// (scan-to-map), a unary factor on T_W_Bj T_B_L (lidar_factor.h).
  SmootherResult addKeyframe(double t, const Preintegration& preint,
                             const std::optional<LidarMeasurement>& lidar = std::nullopt,
                             const std::optional<WheelVelocityMeasurement>& wheel = std::nullopt,
                             const std::vector<LidarLink>& links = {},
                             const std::optional<LidarMapMeasurement>& lidar_map = std::nullopt);

  /// The window's states, oldest first.
  std::vector<KeyframeEstimate> keyframes() const;
  KeyframeEstimate latest() const;
  Pose extrinsic() const;
  const SmootherConfig& config() const { return config_; }

 private:
  mutable LogLimiter input_log_, solve_log_;  ///< rate limits of its warnings (bad measurements; solver, covariance)
  struct Keyframe {
    double t = 0.0;
    double pose[7];        ///< T_W_B: [qx qy qz qw tx ty tz]
    double speed_bias[9];  ///< [v_W, b_a, b_g]
  };
  enum class FactorKind { kImu, kLidar, kWheel, kStatePrior, kExtrinsicPrior, kMarginalization };
  struct Factor {
    FactorKind kind;
    std::unique_ptr<ceres::CostFunction> cost;
    std::vector<double*> blocks;
    std::vector<BlockShape> shapes;
    std::unique_ptr<ceres::LossFunction> loss;  ///< null: plain least squares
  };

  void addFactor(FactorKind kind, std::unique_ptr<ceres::CostFunction> cost, std::vector<double*> blocks,
                 std::unique_ptr<ceres::LossFunction> loss = nullptr);
  BlockShape shapeOf(const double* block) const;
  KeyframeEstimate estimateOf(const Keyframe& kf) const;

  // addKeyframe, step by step.
  /// Why the keyframe at t with this pre-integration must be rejected ("" when it may be
  /// added); warns when the pre-integration does not span the keyframe interval.
  std::string keyframeInputError(double t, const Preintegration& preint) const;
  /// Appends the keyframe at t, initialized by the IMU prediction from the newest one, and
  /// the IMU factor between them; false (window unchanged) when the prediction is not finite.
  bool appendPredictedKeyframe(double t, const Preintegration& preint);
  /// Adds a lidar factor between `from` and `to`; false (and a warning) if not finite/symmetric.
  bool addLidarFactor(const LidarMeasurement& m, Keyframe& from, Keyframe& to, double t);
  /// Long-baseline lidar factors into `cur`; counts them in res.links_added / links_ignored.
  void addLinkFactors(const std::vector<LidarLink>& links, Keyframe& cur, SmootherResult& res);
  /// The robust kernel of the lidar factors (smoother.lidar_robust_kernel; null: none).
  std::unique_ptr<ceres::LossFunction> lidarLoss() const;
  /// The scan-to-map factor on `cur`; false (ignored, warned) when not finite or symmetric.
  bool addLidarMapFactor(const LidarMapMeasurement& m, Keyframe& cur);
  /// The wheel velocity factor on `cur`, unless not finite (warning).
  void addWheelFactor(const WheelVelocityMeasurement& wheel, Keyframe& cur);

  // solve, step by step.
  using StateSnapshot = std::vector<std::vector<double>>;  ///< pose, speed_bias per keyframe, then T_B_L
  /// Solves the window's problem; restores the states when the solution is not usable.
  SmootherResult solve();
  /// Parameter blocks (the extrinsic constant unless estimated online; the oldest pose
  /// constant once a state was dropped without marginalization) and every factor.
  void buildProblem(ceres::Problem& problem);
  StateSnapshot snapshotStates() const;
  void restoreStates(const StateSnapshot& snapshot);
  bool statesFinite() const;
  /// The latest pose's covariance (smoother.compute_covariance) and, when due, the
  /// extrinsic's (extrinsics.covariance_interval), from one ceres::Covariance; only after a
  /// usable solve.
  void computeCovariances(ceres::Problem& problem, SmootherResult& res);
  void readPoseCovariance(const ceres::Covariance& covariance, bool computed, SmootherResult& res) const;
  void readExtrinsicCovariance(const ceres::Covariance& covariance, bool computed, SmootherResult& res) const;

  // Window shrinking: marginalization (or dropping) of the states older than the window.
  /// Removes the oldest keyframes while the window spans config.window; returns how many.
  /// prior_rank: residual dimension of the last marginalization prior made (0: none).
  int shrinkWindow(int& prior_rank);
  /// Indices of the factors on kf's blocks, ascending.
  std::vector<std::size_t> factorsTouching(const Keyframe& kf) const;
  /// Marginalizes the oldest keyframe into a prior on the blocks it was connected to (or
  /// drops it without SmootherConfig::marginalize) and removes it with its factors.
  void removeOldest(int& prior_rank);

  SmootherConfig config_;
  ExtrinsicsConfig extrinsics_config_;
  Vec3 g_W_;
  PoseManifold manifold_;
  std::deque<std::unique_ptr<Keyframe>> window_;
  double T_B_L_[7];
  std::vector<Factor> factors_;
  bool dropped_any_ = false;  ///< SmootherConfig::marginalize == false and a state was dropped
  /// Keyframe time of the last extrinsic covariance attempt (a failed one is retried one
  /// covariance_interval later, not at every keyframe).
  std::optional<double> last_extrinsic_covariance_t_;
};

}  // namespace lion
