#pragma once
/// IMU-rate state propagation: from a (smoothed) NavState, bias and covariance, one output
/// per IMU sample, causal (an output at t_k uses samples up to t_k only).
///
/// Each sample applies one step of the pre-integration scheme (preintegration_step.h: the
/// mid-step rotation quadrature, the same kinematics and noise model as the smoother's IMU
/// factor) to the navigation state in W, with gravity added to the rotated specific force,
/// and propagates the covariance with that step's A and B (the error dynamics of the
/// navigation state in W are those of the deltas with R = R_W_B).
///
/// Covariance convention (9x9, "native"): [dphi, dv, dp] with R_true = R Exp(dphi)
/// (right perturbation, body frame), v_true = v_W + dv, p_true = p_W + dp (both in W).
/// The pose part [dphi, dp] is the tangent of backend/pose_manifold.h. The covariance does
/// not include bias uncertainty (the bias is treated as known).
///
/// Reading held over an interval [t_a, t_b] (options.interpolate = true): the linear
/// interpolation of the two samples around it, evaluated at the interval's midpoint (the
/// mean of consecutive samples when t_a is a sample time): second order with the
/// mid-step-rotation pre-integration. With interpolate = false the sample at t_b is held.
#include <cstdint>
#include <optional>
#include <string>

#include "lion/core/log_limiter.h"
#include "lion/core/types.h"
#include "lion/imu/imu_limits.h"
#include "lion/imu/nav_state.h"
#include "lion/imu/preintegration.h"
#include "lion/imu/preintegration_step.h"

namespace lion {

struct ImuPropagatorOptions {
  ImuNoise noise;
  Vec3 g_W = Vec3(0.0, 0.0, -9.81);  ///< gravity in W [m/s^2]
  bool interpolate = true;           ///< midpoint reading (see above); false: hold the newest sample
  /// Sample intervals longer than this are integrated but reported as kGap [s]: the gap
  /// rule's threshold (ImuGapRule::fromConfig(imu).max_interval).
  double max_dt = 0.05;

  /// "" when valid, else what is wrong.
  std::string validate() const;
};

enum class PropagateStatus : std::uint8_t {
  kOk = 0,
  kGap,             ///< integrated, but across an interval longer than max_dt (best effort)
  kBeforeState,     ///< t <= state time: not integrated, kept as the reading before the next interval
  kInvalid,         ///< non-finite reading or time: ignored
  kNotInitialized,  ///< reset() was never called: ignored
};
const char* toString(PropagateStatus s);

class ImuPropagator {
 public:
  explicit ImuPropagator(const ImuPropagatorOptions& options = {});

  /// Starts from state (time state.t), bias, and a 9x9 native covariance (see above).
  /// sample_before: the IMU sample at or just before state.t, if known (used for the
  /// first interval's reading; otherwise that interval holds its end sample).
  void reset(const NavState& state, const ImuBias& bias, const Mat9& covariance,
             const std::optional<ImuSample>& sample_before = std::nullopt);

  /// Propagates to sample.t. Samples at or before the state time only update the held
  /// reading (so replaying a whole buffer after reset() is correct).
  PropagateStatus propagate(const ImuSample& sample);

  bool initialized() const { return initialized_; }
  const NavState& state() const { return state_; }
  const ImuBias& bias() const { return bias_; }
  /// Native 9x9 covariance [dphi, dv_W, dp_W].
  const Mat9& covariance() const { return cov_; }
  /// Pose covariance in the tangent [dphi; dp_W] (backend PoseManifold).
  Mat6 poseCovariance() const;
  /// Pose covariance for the SE(3) right perturbation T Exp([dphi; rho_B]) (rho_B = R^T dp_W).
  Mat6 poseCovarianceSE3() const;
  /// Bias-corrected angular rate of the latest sample [rad/s].
  const Vec3& omegaB() const { return omega_B_; }
  /// Time since the last reset() [s].
  double horizon() const { return state_.t - start_t_; }

  /// The latest state as an odometry output (covariance: poseCovarianceSE3(), health kOk).
  OdometryOutput output() const;

 private:
  ImuPropagatorOptions options_;
  LogLimiter gap_log_;                 ///< rate limit of the gap warning
  bool initialized_ = false;
  double start_t_ = 0.0;
  ImuBias bias_;
  NavState state_;
  long steps_ = 0;  ///< for the periodic re-orthonormalization of the rotation
  Mat9 cov_ = Mat9::Zero();
  Vec3 omega_B_ = Vec3::Zero();
  std::optional<ImuSample> last_;  ///< newest sample at or before state_.t
};

}  // namespace lion
