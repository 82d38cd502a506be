#pragma once
/// Inputs and results of the fixed-lag smoother.
#include <string>

#include "lion/core/se3.h"
#include "lion/imu/nav_state.h"

namespace lion {

/// Standard deviations of the prior on the first keyframe (tangent of PoseManifold:
/// rotation right-perturbation, translation in W).
struct StatePriorSigmas {
  double rotation = 0.01;      ///< roll/pitch/yaw [rad]
  double position = 0.001;     ///< [m]
  double velocity = 0.05;      ///< [m/s]
  double acc_bias = 0.1;       ///< [m/s^2]
  double gyro_bias = 0.01;     ///< [rad/s]
};

/// One keyframe state of the window.
struct KeyframeEstimate {
  NavState state;              ///< state.t is the keyframe time [s]
  ImuBias bias;
};

/// What the Ceres solve did.
struct SolverReport {
  int iterations = 0;
  double initial_cost = 0.0;
  double final_cost = 0.0;
  double solve_time_ms = 0.0;  ///< Ceres' total time [ms]
  bool converged = false;      ///< Ceres reported CONVERGENCE (not just max iterations)
  bool usable = false;         ///< the solution was accepted
};

struct SmootherResult {
  bool ok = false;             ///< false: the keyframe was rejected (see message)
  std::string message;
  KeyframeEstimate latest;
  Pose T_B_L = Pose::Identity();
  /// Covariance of the latest pose, tangent [phi; rho] of the right perturbation T Exp(xi)
  /// (as OdometryOutput::covariance); valid only when covariance_valid.
  Mat6 covariance = Mat6::Identity();
  bool covariance_valid = false;
  /// Marginal covariance of the extrinsic T_B_L, tangent [phi; rho] (rotation right
  /// perturbation; rho: translation in B), computed every extrinsics.covariance_interval
  /// while estimate_online; valid only in the calls that computed it.
  Mat6 extrinsic_covariance = Mat6::Identity();
  bool extrinsic_covariance_valid = false;
  SolverReport solver;
  int window_size = 0;         ///< keyframes in the window after this call
  int marginalized = 0;        ///< keyframes marginalized (or dropped) in this call
  int prior_rank = 0;          ///< residual dimension of the marginalization prior
  int links_added = 0;         ///< long-baseline lidar factors (LidarLink) added in this call
  int links_ignored = 0;       ///< ... ignored (older keyframe not in the window, or not finite)
  double total_time_ms = 0.0;  ///< whole addKeyframe: solve, marginalization, covariance [ms]
};

}  // namespace lion
